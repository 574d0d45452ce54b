#pragma once

// Arithmetic on joint vectors that the planner, the approach lines, the goal choice and the
// executor all need: one definition of "between", "how far" and "how far at most".

#include <algorithm>
#include <cmath>

#include "robot/ur_kinematics.h"

namespace nesy::robot {

// The configuration a fraction t of the way from a to b, joint by joint.
inline Joints lerp(const Joints& a, const Joints& b, double t) {
  Joints q;
  for (std::size_t i = 0; i < kUrJoints; ++i) q[i] = a[i] + (b[i] - a[i]) * t;
  return q;
}

inline double squared_distance(const Joints& a, const Joints& b) {
  double s = 0;
  for (std::size_t i = 0; i < kUrJoints; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

// Euclidean joint-space distance, radians.
inline double distance(const Joints& a, const Joints& b) {
  return std::sqrt(squared_distance(a, b));
}

// The largest single-joint difference, radians.
inline double max_abs_difference(const Joints& a, const Joints& b) {
  double m = 0;
  for (std::size_t i = 0; i < kUrJoints; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace nesy::robot
