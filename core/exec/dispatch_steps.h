#pragma once

// The order a dry run's trace is dispatched in, and the checks on the plan itself that the
// safety gate makes before anything is sent (issue 10). Pure: no sockets.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exec/execution_trace.h"

namespace nesy::exec {

struct DispatchStep {
  enum class Kind { Segment, Gripper };
  Kind kind = Kind::Segment;
  std::size_t index = 0;  // into trace.segments or trace.gripper
  std::string arm;
  double time = 0;  // the trace's: a segment's start, a gripper event's time
};

// Every segment and gripper event on the trace's one timeline, in time order. Ties keep a
// segment before a gripper event (a zero-length segment then the grasp where it ends), and
// each list's own order otherwise (the trace records them in the order they happened).
[[nodiscard]] std::vector<DispatchStep> dispatch_steps(const ExecutionTrace& trace);

// An arm's workspace, re-checked before sending: the reason a configuration is outside it,
// or nullopt. Empty: no check.
using WorkspaceCheck = std::function<std::optional<std::string>(const std::string& arm, const robot::Joints& q)>;

struct PlanCheck {
  int step = -1;  // the first offending step, -1 when the plan passed
  std::string reason;
  [[nodiscard]] bool ok() const { return step < 0; }
};

// Each step's arm is one of `arms`; every segment has waypoints, each finite and within
// ±joint_limit rad on every joint, and inside the workspace.
[[nodiscard]] PlanCheck check_plan(const ExecutionTrace& trace, const std::vector<DispatchStep>& steps,
                                   const std::vector<std::string>& arms, double joint_limit,
                                   const WorkspaceCheck& workspace);

// Where each arm's first segment starts (its first waypoint), by arm; arms without a segment
// are absent.
struct StartPose {
  std::string arm;
  robot::Joints q{};
};
[[nodiscard]] std::vector<StartPose> start_poses(const ExecutionTrace& trace);

}  // namespace nesy::exec
