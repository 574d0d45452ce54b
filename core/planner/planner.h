#pragma once

// The planner as the rest of NeSyPlan uses it: a checked domain and problem in, a
// SearchResult out. Grounds, reports relaxed-unreachable goals as a proof of
// unsolvability (with what is missing for each), then searches.

#include <nlohmann/json_fwd.hpp>
#include <optional>

#include "pddl/ast.h"
#include "planner/deorder.h"
#include "planner/grounding.h"
#include "planner/h2_mutexes.h"
#include "planner/search.h"

namespace nesy::planner {

struct PlanResult {
  SearchResult search;
  GroundingStats grounding;  // after h^2 pruning
  H2Pruning h2;
  // The plan on two arms (when solved, for plans of at most kMaxScheduledSteps steps).
  std::optional<TwoArmSchedule> schedule;
  static constexpr std::size_t kMaxScheduledSteps = 400;
  double total_seconds = 0;
};

[[nodiscard]] PlanResult plan(const pddl::Domain& domain, const pddl::Problem& problem, const SearchOptions& options);

// The search result's JSON (to_json(SearchResult)) plus the run's: total_time_s, the two-arm
// schedule when there is one ({lanes of {step, action, start, end}, makespan}) and, with
// `grounding`, the grounding's sizes and time. Fast Downward grounds on its own, so a run
// through it leaves `grounding` out rather than print zeros.
[[nodiscard]] nlohmann::json to_json(const PlanResult& result, bool grounding);

// The explanation for unreachable goals, as the LLM receives it.
[[nodiscard]] std::string explain(const std::vector<UnreachableGoal>& goals);

}  // namespace nesy::planner
