#pragma once

// Grasp selection for the cell's three-finger gripper (docs/robot.md): top-down grasps at
// sampled yaws about the object's centre, each scored by how far its fingers stay from the
// neighbouring detections' boxes. The result is what the robot program's
// rw.get_grasp_pose returns: (x, y, z, qx, qy, qz, qw), the tool pose with the cell's
// section orientation convention — tool x pointing down, (0.5, −0.5, −0.5, −0.5) at yaw 0.

#include <array>
#include <vector>

#include "perception/detection.h"
#include "world/geometry.h"

namespace nesy::perception {

struct GraspOptions {
  double finger_radius = 0.048;    // finger centres from the tool axis (URDF collision boxes)
  double finger_width = 0.022;     // tangential
  double finger_depth = 0.012;     // radial
  double finger_below = 0.004;     // fingertips below the TCP
  double finger_above = 0.055;     // finger tops above the TCP
  double wanted_clearance = 0.02;  // beyond this, more room does not make a grasp better
  int yaw_samples = 24;            // over the gripper's 120° symmetry
};

struct Grasp {
  world::Pose pose;      // the TCP: the object's centre, gripper pointing down
  double yaw = 0;        // radians about world z, relative to the cell's convention
  double clearance = 0;  // metres from the nearest finger to the nearest neighbour's box (inf: none near)
  double score = 0;      // 0…1
  [[nodiscard]] std::array<double, 7> as_array() const;  // x y z qx qy qz qw
};

// The tool orientation of a top-down grasp at `yaw` about world z: Rz(yaw) · (0.5, −0.5, −0.5, −0.5).
[[nodiscard]] world::Quaternion grasp_orientation(double yaw);

// The best grasp of `target` (which needs a box3d) among `scene`'s other detections (the
// target itself, found by identity of its box, is skipped). Ties go to fingers square on
// the block's faces, then to the smallest yaw. nullopt without a box3d.
[[nodiscard]] std::optional<Grasp> select_grasp(const Detection& target, const std::vector<Detection>& scene,
                                                const GraspOptions& options = {});

}  // namespace nesy::perception
