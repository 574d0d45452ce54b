#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace nesy::cli {

// Registers `bench replan` under `bench`; the command returns -1 when not selected.
std::function<int()> add_bench_replan_command(CLI::App& bench);

}  // namespace nesy::cli
