#pragma once
// Time parameterisation of a joint-space path under per-joint velocity and acceleration limits.
//
// A motion planner checks the straight joint-space segments between its waypoints for
// collisions, so the timed trajectory must stay on exactly those segments: no blends that cut
// corners. Each maximal run of consecutive segments that continue in the same direction is
// traversed with one synchronised trapezoidal (triangular, when short) speed profile along the
// path, stopping only where the path turns. Joint values in radians, times in seconds.

#include <cstddef>
#include <span>
#include <vector>

#include "robot/ur_kinematics.h"

namespace nesy::robot {

struct JointDynamicsLimits {
  Joints max_velocity;      // rad/s, > 0
  Joints max_acceleration;  // rad/s², > 0
};

// UR5e: π rad/s on every joint (datasheet 180°/s); 4 rad/s² on base, shoulder and elbow and
// 6 rad/s² on the wrists, a conservative choice (docs/robot.md "Time parameterisation"): UR
// publishes no acceleration limit, the arm is torque-limited. A parameter, not a law.
JointDynamicsLimits ur5e_dynamics_limits() noexcept;

struct TrajectoryPoint {
  double time = 0;
  Joints position{};
  Joints velocity{};
  Joints acceleration{};
};

class Trajectory {
 public:
  Trajectory() = default;  // empty: duration 0, no knots; sample() gives a zero point

  double duration() const { return knots_.empty() ? 0.0 : knots_.back().time; }
  // Clamps t to [0, duration]. Position and velocity are continuous in t; acceleration is
  // piecewise constant (it jumps at the knots).
  TrajectoryPoint sample(double t) const;
  // Every distinct waypoint and every change of profile phase, in time order. Between two
  // knots the motion is one straight segment at constant acceleration, and sample() evaluates
  // exactly that; at a waypoint knot the position is the waypoint itself, bit for bit.
  const std::vector<TrajectoryPoint>& knots() const { return knots_; }
  // The time at which path[i] is reached, one per input waypoint (duplicates share a time).
  const std::vector<double>& waypoint_times() const { return waypoint_times_; }

 private:
  friend Trajectory time_parameterise(std::span<const Joints>, const JointDynamicsLimits&, double, double);

  // One knot interval: straight segment from→to, with the segment fraction
  // λ(τ) = (offset + speed·τ + ½·accel·τ²) / length for τ = t - knots_[i].time.
  struct Piece {
    Joints from{}, to{};
    double length = 0;  // path length of the segment
    double offset = 0;  // path coordinate at the knot, relative to `from`
    double speed = 0;   // path speed at the knot
    double accel = 0;   // path acceleration throughout
  };
  TrajectoryPoint evaluate(std::size_t piece, double t) const;

  std::vector<TrajectoryPoint> knots_;
  std::vector<Piece> pieces_;  // pieces_[i] runs from knots_[i] to knots_[i + 1]
  std::vector<double> waypoint_times_;
};

// Times a joint-space path from a motion planner (consecutive waypoints may be far apart;
// consecutive duplicates are skipped). The result passes through every waypoint, stays on the
// straight segments between them, starts and ends at rest, and keeps every joint within
// max_velocity × velocity_scale and max_acceleration × acceleration_scale. A path of one
// distinct point gives a zero-duration trajectory. Throws std::invalid_argument for an empty
// path, non-finite values, non-positive or non-finite limits, or a scale outside (0, 1].
Trajectory time_parameterise(std::span<const Joints> path, const JointDynamicsLimits& limits,
                             double velocity_scale = 1.0, double acceleration_scale = 1.0);

}  // namespace nesy::robot
