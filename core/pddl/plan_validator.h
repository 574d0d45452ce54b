#pragma once

// Applies a plan to a problem, step by step, as VAL does, and says exactly where it breaks:
// the first step whose precondition fails and which literals are false, or which goal
// literals are false at the end. Also the plan's cost (unit, or from :action-costs).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "pddl/diagnostic.h"
#include "pddl/domain_index.h"

namespace nesy::pddl {

struct PlanValidation {
  bool valid = false;
  std::int64_t cost = 0;                     // of the steps that were applied
  bool unit_cost = true;                     // no :action-costs effects in the domain
  std::size_t steps_applied = 0;             // all of them when the plan executes
  std::optional<std::size_t> failed_step;    // 0-based index of the inapplicable step
  std::vector<std::string> failed_literals;  // "(clear b)", "(not (holding a))"
};

// Diagnostics point into the plan file. Expects domain and problem to have checked clean.
[[nodiscard]] PlanValidation validate_plan(const DomainIndex& domain, const Problem& problem, const Plan& plan,
                                           const std::string& plan_file, Diagnostics& diagnostics);

}  // namespace nesy::pddl
