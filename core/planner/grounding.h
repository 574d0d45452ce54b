#pragma once

// From a checked domain and problem to a Task: relaxed reachability from the initial state
// (only operators whose positive preconditions can ever hold are kept), static predicates
// evaluated and folded away, types and equality compiled into the enumeration.

#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "planner/search_result.h"
#include "planner/task.h"

namespace nesy::planner {

class RunBudget;

struct GroundingLimits {
  // Grounding stops (as a limit, not a crash) when its tables would exceed this.
  std::size_t max_memory_bytes = std::size_t{2} << 30;
  // The whole run's time, memory and cancel flag (planner::plan passes its own), polled
  // throughout; without one, grounding is bounded by max_memory_bytes alone.
  RunBudget* budget = nullptr;
};

// A goal atom no sequence of actions can make true, even ignoring delete effects, and why.
struct UnreachableGoal {
  std::string atom;                  // "(on-table blue t7)"
  std::vector<std::string> reasons;  // "putdown blue t7 needs (clear-table t7), which never holds"
};

struct GroundingResult {
  std::optional<Task> task;                        // empty on error or limit
  std::vector<UnreachableGoal> unreachable_goals;  // then the task is unsolvable
  LimitKind limit = LimitKind::None;               // which limit stopped it
  std::string error;                               // e.g. a cost function without a value in :init
};

// Expects domain and problem that check clean (pddl::check_problem).
[[nodiscard]] GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem,
                                     const GroundingLimits& limits = {});

}  // namespace nesy::planner
