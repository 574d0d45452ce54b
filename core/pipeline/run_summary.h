#pragma once

// The short texts a stage leaves in its attempt's artifact and the approval shows: the
// plan on two arms, what a dry-run did, what the operator is asked to approve.

#include <string>
#include <vector>

#include "exec/execution_trace.h"
#include "pddl/ast.h"
#include "planner/deorder.h"

namespace nesy::pipeline {

// "; left arm: (unstack blue red) (putdown blue t1)\n; right arm: …\n"
[[nodiscard]] std::string describe_lanes(const planner::TwoArmSchedule& schedule, const std::vector<std::string>& plan);

// "16 primitives, 41 motions (2 sampled), 1 hand-over, 52.3 s of simulated motion"
[[nodiscard]] std::string dry_run_summary(const exec::ExecutionTrace& trace);

// What approval covers: plan length, program length, the dry-run, which arm does what.
[[nodiscard]] std::string approval_summary(const pddl::Plan& plan, const std::string& program,
                                           const exec::ExecutionTrace& trace);

}  // namespace nesy::pipeline
