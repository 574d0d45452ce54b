#pragma once

// The planners NeSyPlan can run, by name, with their documented options (Fast Downward's
// "components registered by name" idea): the built-in engines and the Fast Downward
// adapter. The CLI (`nesyplan plan --list-planners`) and the GUI's settings dialog list
// them from here, and run_planner() runs any of them from a name and an options map.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "planner/planner.h"
#include "planner/search_result.h"

namespace nesy::planner {

struct PlannerOption {
  std::string name;           // "heuristic"
  std::string default_value;  // "lmcut"; empty: none
  std::string doc;
  std::vector<std::string> choices;  // empty: free text
};

struct PlannerInfo {
  std::string name;  // "astar", "gbfs", "lazy-gbfs", "fast-downward"
  std::string doc;
  bool built_in = true;
  std::vector<PlannerOption> options;

  [[nodiscard]] const PlannerOption* option(const std::string& option_name) const;
};

// Option name → value, as text ("heuristic" → "ff", "preferred-operators" → "false").
using PlannerOptions = std::map<std::string, std::string>;

// Every planner, built-in engines first.
[[nodiscard]] const std::vector<PlannerInfo>& planners();
[[nodiscard]] const PlannerInfo* find_planner(const std::string& name);
[[nodiscard]] std::vector<std::string> planner_names();

// The registry as text: one block per planner, its options with defaults and docs.
[[nodiscard]] std::string describe_planners();

// Runs the named planner on a checked domain and problem. `options` may omit any option
// (its default applies); an unknown planner, option or choice gives an Error result.
// Limits apply to every planner (Fast Downward gets time and memory; cancellation kills it).
// For the built-in engines `details`, if given, receives planner::plan's full result.
// `progress` is called every 4096 expansions by the built-in engines (the GUI's progress bar).
[[nodiscard]] SearchResult run_planner(const std::string& name, const pddl::Domain& domain,
                                       const pddl::Problem& problem, const PlannerOptions& options,
                                       const SearchLimits& limits, PlanResult* details = nullptr,
                                       const std::function<void(const SearchProgress&)>& progress = {});

}  // namespace nesy::planner
