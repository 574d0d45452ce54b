#pragma once

// What the simulated executor did, for the 3D view to play back and for the pipeline to
// compare with the plan: every arm motion as a timed trajectory on one clock (the arms
// move one at a time), the gripper closing and opening, and the world after each primitive.
// Everything in it is simulated.

#include <optional>
#include <string>
#include <vector>

#include "robot/cell_motion.h"
#include "robot/trajectory.h"
#include "world/world.h"

namespace nesy::exec {

struct TimedSegment {
  robot::MotionSegment motion;
  std::string arm;   // "left"
  double start = 0;  // seconds since the program began
  robot::Trajectory trajectory;
  [[nodiscard]] double end() const { return start + trajectory.duration(); }
};

struct GripperEvent {
  std::string arm;
  double time = 0;
  bool closed = false;  // true: the gripper took `block`; false: it let go of it
  std::string block;
};

// One call of a primitive by the program.
struct PrimitiveStep {
  std::string primitive;         // "pick_up_object"
  int line = 0;                  // the program line that called it (0 when not told)
  std::vector<std::string> log;  // what happened, in order ("left arm took 'red' from 't1'", "hand-over …")
  std::optional<std::string> failure_code;  // motion.* or code.primitive when it failed
  std::string failure;
  std::size_t first_segment = 0, end_segment = 0;  // its motions: segments[first, end)
  world::World world_after;
  double end_time = 0;
  double planning_ms = 0;  // wall time spent planning its motions (not the optional re-check)
};

struct ExecutionTrace {
  std::vector<TimedSegment> segments;
  std::vector<GripperEvent> gripper;
  std::vector<PrimitiveStep> steps;
  [[nodiscard]] double duration() const;
  // Where the arm is at time t: its trajectory inside a segment, else where its last
  // segment before t ended (or `initial` before its first one).
  [[nodiscard]] robot::Joints joints_at(const std::string& arm, double t, const robot::Joints& initial) const;
};

}  // namespace nesy::exec
