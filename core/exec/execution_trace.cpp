#include "exec/execution_trace.h"

#include <algorithm>

namespace nesy::exec {

double ExecutionTrace::duration() const {
  double end = 0;
  for (const TimedSegment& s : segments) end = std::max(end, s.end());
  for (const GripperEvent& g : gripper) end = std::max(end, g.time);
  return end;
}

robot::Joints ExecutionTrace::joints_at(const std::string& arm, double t, const robot::Joints& initial) const {
  robot::Joints q = initial;
  for (const TimedSegment& s : segments) {
    if (s.arm != arm || s.start > t) continue;
    q = s.trajectory.sample(t - s.start).position;
  }
  return q;
}

}  // namespace nesy::exec
