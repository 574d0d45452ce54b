#pragma once

// Heuristic search over a grounded task: A* (optimal with an admissible heuristic; ties
// broken towards lower h) and greedy best-first search, eager or lazy, with preferred
// operators. Every run is bounded by time, memory and expansions, can be cancelled from
// another thread, and reports progress.

#include <atomic>
#include <functional>
#include <string>

#include "planner/search_result.h"
#include "planner/task.h"

namespace nesy::planner {

struct SearchLimits {
  double time_seconds = 0;  // 0: none
  // Bytes: the larger of the planner's own tables (grounding's, then the search's states,
  // nodes and open list) and the growth of the process's resident set since the run
  // began (planner::plan: before grounding), sampled every few milliseconds. 0: no limit.
  std::size_t memory_bytes = 0;
  std::uint64_t expansions = 0;               // 0: none
  const std::atomic<bool>* cancel = nullptr;  // polled; set it from any thread to stop
};

struct SearchProgress {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  Cost f = 0;  // A*: the current f layer; greedy: best h so far
  Cost h = 0;
  double seconds = 0;
};

enum class SearchAlgorithm { AStar, EagerGreedy, LazyGreedy };

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::AStar;
  std::string heuristic = "lmcut";
  bool preferred_operators = true;  // greedy only, with heuristics that give them (ff)
  SearchLimits limits;
  std::function<void(const SearchProgress&)> progress;  // called every 4096 expansions
};

[[nodiscard]] SearchResult search(const Task& task, const SearchOptions& options);
// Under a budget already running (planner::plan's, which started before grounding): its
// clock, resident-set baseline and flag, not new ones; options.limits are not read again.
class RunBudget;
[[nodiscard]] SearchResult search(const Task& task, const SearchOptions& options, RunBudget& budget);

// "astar", "gbfs" (eager), "lazy-gbfs".
[[nodiscard]] std::optional<SearchAlgorithm> parse_algorithm(const std::string& name);
[[nodiscard]] std::string to_string(SearchAlgorithm algorithm);

}  // namespace nesy::planner
