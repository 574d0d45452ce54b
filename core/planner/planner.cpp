#include "planner/planner.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <utility>

#include "planner/h2_mutexes.h"
#include "planner/run_budget.h"

namespace nesy::planner {

std::string explain(const std::vector<UnreachableGoal>& goals) {
  std::string out = goals.size() == 1 ? "no plan exists: this goal can never be made true:"
                                      : "no plan exists: these goals can never be made true:";
  for (const UnreachableGoal& g : goals) {
    out += "\n  " + g.atom;
    for (const std::string& r : g.reasons) out += "\n    - " + r;
  }
  return out;
}

PlanResult plan(const pddl::Domain& domain, const pddl::Problem& problem, const SearchOptions& options) {
  // One budget from here to the end of the search: grounding, h^2, the heuristic and the
  // search all spend the same time and memory, and all stop on the same cancel flag.
  RunBudget budget(options.limits);
  PlanResult result;
  GroundingLimits limits;
  if (options.limits.memory_bytes != 0) limits.max_memory_bytes = options.limits.memory_bytes;
  limits.budget = &budget;
  GroundingResult g = ground(domain, problem, limits);
  const std::string name = to_string(options.algorithm) + "(" + options.heuristic + ")";
  const auto finish = [&] {
    (void)budget.check();
    result.search.stats.peak_resident_growth_bytes =
        std::max(result.search.stats.peak_resident_growth_bytes, budget.peak_resident_growth());
    result.total_seconds = budget.elapsed_seconds();
    if (result.search.planner.empty()) result.search.planner = name;
    return result;
  };
  if (!g.task) {
    result.search.status = g.limit != LimitKind::None ? SearchStatus::Limit : SearchStatus::Error;
    result.search.limit = g.limit;
    result.search.explanation = g.error;
    return finish();
  }
  if (!g.unreachable_goals.empty()) {
    result.search.status = SearchStatus::Unsolvable;
    result.search.explanation = explain(g.unreachable_goals);
    return finish();
  }
  // h^2 may use a tenth of the time limit (and at most a second).
  const double h2_budget = options.limits.time_seconds > 0 ? std::min(1.0, 0.1 * options.limits.time_seconds) : 1.0;
  const H2Pruning h2 = prune_with_h2(*g.task, 3000, h2_budget, &budget);
  result.grounding = g.task->stats;
  result.h2 = h2;
  if (!h2.unreachable_goals.empty()) {
    result.search.status = SearchStatus::Unsolvable;
    result.search.explanation = "no plan exists: ";
    for (std::size_t i = 0; i < h2.unreachable_goals.size(); ++i) {
      result.search.explanation += (i > 0 ? "; " : "") + h2.unreachable_goals[i];
    }
    return finish();
  }
  result.search = search(*g.task, options, budget);
  if (result.search && result.search.operators.size() <= PlanResult::kMaxScheduledSteps) {
    result.schedule = schedule_two_arms(*g.task, result.search.operators);
  }
  return finish();
}

nlohmann::json to_json(const PlanResult& result, bool grounding) {
  nlohmann::json j = to_json(result.search);
  j["total_time_s"] = result.total_seconds;
  if (grounding) {
    j["grounding"] = {{"facts", result.grounding.facts},
                      {"operators", result.grounding.operators},
                      {"static_facts", result.grounding.static_facts},
                      {"invariant_groups", result.grounding.groups},
                      {"seconds", result.grounding.seconds}};
  }
  if (result.schedule) {
    // The plan on two arms: lanes of {step, action, start, end} in step slots.
    nlohmann::json lanes = nlohmann::json::array();
    for (const auto& lane : result.schedule->lanes) {
      nlohmann::json steps = nlohmann::json::array();
      for (const ScheduledStep& step : lane) {
        steps.push_back({{"step", step.step},
                         {"action", result.search.plan.at(step.step)},
                         {"start", step.start},
                         {"end", step.end}});
      }
      lanes.push_back(std::move(steps));
    }
    j["two_arm"] = {{"lanes", lanes}, {"makespan", result.schedule->makespan}};
  }
  return j;
}

}  // namespace nesy::planner
