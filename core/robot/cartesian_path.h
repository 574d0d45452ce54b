#pragma once

// Straight-line tool motions (approach and retreat above grasp and place poses) as joint
// waypoints. The line is followed by IK: between two waypoints the arm moves straight in
// joint space, and a segment is split at its middle while the tool centre point there
// strays more than `tolerance` from the line, so the tool never leaves a thin tube around it.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "robot/ur_kinematics.h"

namespace nesy::robot {

struct CartesianSettings {
  double tolerance = 0.001;     // metres off the straight line, checked at segment middles
  double max_joint_jump = 0.5;  // radians any joint may turn between two waypoints (a branch flip)
  int max_depth = 12;           // halvings before the line is declared unfollowable (singular)
};

// Joint waypoints from q_from (whose tool pose is `from`, base frame) to a configuration
// whose tool pose is `to`, the tool moving along the straight line and turning by slerp.
// nullopt when some point of the line has no IK solution near the previous one (out of
// reach, a singularity or a branch change on the way).
std::optional<std::vector<Joints>> cartesian_line(const UrKinematics& kinematics, const Joints& q_from,
                                                  const Eigen::Isometry3d& to, const CartesianSettings& settings = {});

// The pose a fraction t of the way from a to b (position linear, orientation slerp).
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t);

}  // namespace nesy::robot
