#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "commands.h"

namespace nesy::cli {

// Registers `bench planner` under `bench`; the command returns -1 when not selected.
std::function<int()> add_bench_planner_command(CLI::App& bench);

}  // namespace nesy::cli
