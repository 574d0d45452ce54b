#pragma once

// The `nesyplan` subcommands (README "Command line"). Each registers its options on the CLI11
// app and returns the process exit code when run.

#include <CLI/CLI.hpp>
#include <functional>

namespace nesy::cli {

using Command = std::function<int()>;

// Exit codes shared by the subcommands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitErrors = 1;
inline constexpr int kExitUsage = 2;

Command add_check_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_llm_command(CLI::App& app);
Command add_script_command(CLI::App& app);
Command add_run_command(CLI::App& app);

}  // namespace nesy::cli
