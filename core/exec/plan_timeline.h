#pragma once

// Which arm does each plan step, and when: read from the dry run, not guessed. The planner's
// two-arm schedule knows only the plan's partial order (it ignores which arm can reach what);
// the arm that moves is chosen when the program runs (by its `arm=` argument or by reach),
// so only a dry run can say it. The operator window's timeline draws exactly this.

#include <cstddef>
#include <string>
#include <vector>

#include "exec/execution_trace.h"
#include "pddl/ast.h"

namespace nesy::exec {

struct TimelineStep {
  std::size_t plan_step = 0;  // index into the plan
  int trace_step = -1;        // index into the dry run's primitive steps
  std::string arm;            // the arm whose gripper took (pick) or let go of (place) the block
  double start = 0;           // seconds since the program began
  double end = 0;
};

// Plan step k is the dry run's k-th pick_up_object or place_object (each blocks-world action
// is one of them). Its arm: the arm whose gripper event completes it — closing for a pick,
// opening for a place (in a hand-over, the arm that puts the block down); an arm that only
// moved, else the last segment's arm. Steps beyond what the dry run reached are left out.
[[nodiscard]] std::vector<TimelineStep> executed_timeline(const pddl::Plan& plan, const ExecutionTrace& trace);

// The dry run's step of plan step `plan_step` (what the 3D view shows for a timeline click),
// -1 when the dry run did not reach it.
[[nodiscard]] int trace_step_of(const std::vector<TimelineStep>& timeline, int plan_step);
// The plan step a playback at trace step `trace_step` is in: the one whose pick or place is
// running, or the last one done before it; -1 before the first.
[[nodiscard]] int plan_step_at(const std::vector<TimelineStep>& timeline, int trace_step);

}  // namespace nesy::exec
