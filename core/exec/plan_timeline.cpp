#include "exec/plan_timeline.h"

#include <algorithm>

namespace nesy::exec {

namespace {

bool is_pick_or_place(const std::string& primitive) {
  return primitive == "pick_up_object" || primitive == "place_object";
}

}  // namespace

std::vector<TimelineStep> executed_timeline(const pddl::Plan& plan, const ExecutionTrace& trace) {
  std::vector<TimelineStep> out;
  double previous_end = 0;  // a primitive starts where the one before it ended
  for (std::size_t i = 0; i < trace.steps.size() && out.size() < plan.steps.size(); ++i) {
    const PrimitiveStep& step = trace.steps[i];
    const double start = previous_end;
    const double end = std::max(start, step.end_time);
    previous_end = std::max(previous_end, step.end_time);
    if (!is_pick_or_place(step.primitive) || step.failure_code) continue;
    TimelineStep t;
    t.plan_step = out.size();
    t.trace_step = static_cast<int>(i);
    t.start = start;
    t.end = end;
    const bool closing = step.primitive == "pick_up_object";
    for (const GripperEvent& g : trace.gripper)
      if (g.closed == closing && g.time >= start - 1e-9 && g.time <= end + 1e-9) t.arm = g.arm;  // the last one
    if (t.arm.empty() && step.end_segment > step.first_segment && step.end_segment <= trace.segments.size())
      t.arm = trace.segments[step.end_segment - 1].arm;
    out.push_back(std::move(t));
  }
  return out;
}

int trace_step_of(const std::vector<TimelineStep>& timeline, int plan_step) {
  return plan_step >= 0 && plan_step < static_cast<int>(timeline.size())
             ? timeline[static_cast<std::size_t>(plan_step)].trace_step
             : -1;
}

int plan_step_at(const std::vector<TimelineStep>& timeline, int trace_step) {
  int step = -1;
  for (std::size_t k = 0; k < timeline.size() && timeline[k].trace_step <= trace_step; ++k)
    step = static_cast<int>(timeline[k].plan_step);
  return step;
}

}  // namespace nesy::exec
