#pragma once

// What a planner run ends with, as a value (OMPL's PlannerStatus idea): solved with a
// plan, proven unsolvable (with the reason the LLM receives), or stopped at a limit.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/task.h"

namespace nesy::planner {

enum class SearchStatus { Solved, Unsolvable, Limit, Error };

// "solved", "unsolvable", "limit", "error": the JSON status of `nesyplan plan`.
[[nodiscard]] const char* to_string(SearchStatus status);

enum class LimitKind { None, Time, Memory, Expansions, Cancelled };
[[nodiscard]] const char* to_string(LimitKind limit);

struct SearchStatistics {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t evaluated = 0;
  std::uint64_t reopened = 0;
  double search_seconds = 0;          // wall clock
  double search_cpu_seconds = 0;      // CPU time of the searching thread
  std::size_t peak_memory_bytes = 0;  // the search's own data structures, measured
  // Growth of the process's resident set during the run, sampled (what the memory limit
  // also watches: allocator overhead and fragmentation included). Through planner::plan
  // the run begins before grounding, so a run stopped while grounding reports it too.
  std::size_t peak_resident_growth_bytes = 0;
  std::size_t state_variables = 0;  // of the compact encoding
  std::size_t state_bits = 0;       // bits per stored state (facts: one each, unpacked)
  std::optional<Cost> initial_h;
};

struct SearchResult {
  SearchStatus status = SearchStatus::Error;
  std::vector<std::string> plan;  // operator names, in order
  std::vector<OperatorId> operators;
  Cost cost = 0;
  LimitKind limit = LimitKind::None;
  // Unsolvable or error: why, in words an operator and an LLM can act on.
  std::string explanation;
  std::string planner;  // "astar(lmcut)", "fast-downward --alias seq-opt-fdss-1", ...
  SearchStatistics stats;

  explicit operator bool() const { return status == SearchStatus::Solved; }
};

// The result as `nesyplan plan --json` prints it (README "Command line"): status, plan, cost,
// the statistics (times in seconds, memory in bytes), planner; initial_h when the heuristic
// was evaluated, limit when one stopped the search, explanation when there is one. Here, not
// in the CLI, so that every front end that reports a search writes the same object.
[[nodiscard]] nlohmann::json to_json(const SearchResult& result);

}  // namespace nesy::planner
