#include "exec/dispatch_steps.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace nesy::exec {

std::vector<DispatchStep> dispatch_steps(const ExecutionTrace& trace) {
  std::vector<DispatchStep> steps;
  for (std::size_t i = 0; i < trace.segments.size(); ++i)
    steps.push_back({DispatchStep::Kind::Segment, i, trace.segments[i].arm, trace.segments[i].start});
  for (std::size_t i = 0; i < trace.gripper.size(); ++i)
    steps.push_back({DispatchStep::Kind::Gripper, i, trace.gripper[i].arm, trace.gripper[i].time});
  std::stable_sort(steps.begin(), steps.end(), [](const DispatchStep& a, const DispatchStep& b) {
    if (a.time != b.time) return a.time < b.time;
    return a.kind == DispatchStep::Kind::Segment && b.kind == DispatchStep::Kind::Gripper;
  });
  return steps;
}

PlanCheck check_plan(const ExecutionTrace& trace, const std::vector<DispatchStep>& steps,
                     const std::vector<std::string>& arms, double joint_limit, const WorkspaceCheck& workspace) {
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const DispatchStep& step = steps[s];
    const int at = static_cast<int>(s);
    if (std::find(arms.begin(), arms.end(), step.arm) == arms.end())
      return {at, fmt::format("no controller is configured for the arm '{}'", step.arm)};
    if (step.kind != DispatchStep::Kind::Segment) continue;
    const robot::MotionSegment& motion = trace.segments[step.index].motion;
    if (motion.waypoints.empty()) return {at, fmt::format("segment {} has no waypoints", step.index)};
    for (std::size_t w = 0; w < motion.waypoints.size(); ++w) {
      const robot::Joints& q = motion.waypoints[w];
      for (std::size_t j = 0; j < q.size(); ++j)
        if (!std::isfinite(q[j]) || std::abs(q[j]) > joint_limit)
          return {at, fmt::format("segment {} waypoint {}: joint {} is {:.4f} rad, beyond the limit ±{:.4f}",
                                  step.index, w, j + 1, q[j], joint_limit)};
      if (workspace)
        if (auto why = workspace(step.arm, q))
          return {at, fmt::format("segment {} waypoint {} is outside the workspace: {}", step.index, w, *why)};
    }
  }
  return {};
}

std::vector<StartPose> start_poses(const ExecutionTrace& trace) {
  // The earliest segment of each arm (the trace lists them in time order already; this does
  // not rely on it).
  std::vector<StartPose> out;
  std::vector<double> at;
  for (const TimedSegment& s : trace.segments) {
    if (s.motion.waypoints.empty()) continue;
    const auto it = std::find_if(out.begin(), out.end(), [&](const StartPose& p) { return p.arm == s.arm; });
    if (it == out.end()) {
      out.push_back({s.arm, s.motion.waypoints.front()});
      at.push_back(s.start);
    } else if (const auto i = static_cast<std::size_t>(it - out.begin()); s.start < at[i]) {
      it->q = s.motion.waypoints.front();
      at[i] = s.start;
    }
  }
  return out;
}

}  // namespace nesy::exec
