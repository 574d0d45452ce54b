#pragma once

// An adapter that runs an installed Fast Downward (`fast-downward.py --alias seq-opt-fdss-1`
// or any alias) as a child process in a private temporary folder, and reads its plan back
// as a SearchResult. Fast Downward's exit codes map onto our statuses; a timeout or a
// cancellation kills the driver's whole process tree (translator and search with it).
//
// Fast Downward is optional: when it is not installed the result is an Error that says so.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "planner/search_result.h"

namespace nesy::planner {

struct FastDownwardOptions {
  // fast-downward.py (or a Fast Downward checkout holding it). Empty: `fast-downward.py`,
  // then `fast-downward`, found on PATH. A bare name is also looked up on PATH.
  std::string path;
  std::string alias = "seq-opt-fdss-1";
  // Passed as --overall-time-limit (whole seconds, rounded up). 0: none; portfolio aliases
  // such as seq-opt-fdss-1 then refuse to run (Fast Downward's exit code 36).
  double time_limit_seconds = 0;
  std::size_t memory_limit_bytes = 0;  // passed as --overall-memory-limit (MiB); 0: none
  // If Fast Downward has not ended this long after its own time limit, its process group is
  // killed and the result is a time limit.
  double kill_grace_seconds = 5;
  const std::atomic<bool>* cancel = nullptr;  // polled; set from any thread to kill the run
};

// The executable that `run_fast_downward` would run, or nullopt when there is none.
[[nodiscard]] std::optional<std::string> find_fast_downward(const std::string& path_option = {});

// From checked trees: written out with pddl::write_domain / write_problem.
[[nodiscard]] SearchResult run_fast_downward(const pddl::Domain& domain, const pddl::Problem& problem,
                                             const FastDownwardOptions& options);

// From files: their texts are copied into the private folder, so Fast Downward sees them as
// given.
[[nodiscard]] SearchResult run_fast_downward_files(const std::string& domain_path, const std::string& problem_path,
                                                   const FastDownwardOptions& options);

// Fast Downward's driver exit codes (driver/returncodes.py; fast-downward.org ExitCodes).
namespace fd_exit {
inline constexpr int kSuccess = 0;
inline constexpr int kSearchPlanFoundAndOutOfMemory = 1;
inline constexpr int kSearchPlanFoundAndOutOfTime = 2;
inline constexpr int kSearchPlanFoundAndOutOfMemoryAndTime = 3;
inline constexpr int kTranslateUnsolvable = 10;
inline constexpr int kSearchUnsolvable = 11;
inline constexpr int kSearchUnsolvedIncomplete = 12;
inline constexpr int kTranslateOutOfMemory = 20;
inline constexpr int kTranslateOutOfTime = 21;
inline constexpr int kSearchOutOfMemory = 22;
inline constexpr int kSearchOutOfTime = 23;
inline constexpr int kSearchOutOfMemoryAndTime = 24;
inline constexpr int kTranslateCriticalError = 30;
inline constexpr int kTranslateInputError = 31;
inline constexpr int kSearchCriticalError = 32;
inline constexpr int kSearchInputError = 33;
inline constexpr int kSearchUnsupported = 34;
inline constexpr int kDriverCriticalError = 35;
inline constexpr int kDriverInputError = 36;
inline constexpr int kDriverUnsupported = 37;
}  // namespace fd_exit

// "search-unsolvable", "driver-input-error", ...; "unknown" for codes outside the table.
[[nodiscard]] const char* fd_exit_name(int code);

}  // namespace nesy::planner
