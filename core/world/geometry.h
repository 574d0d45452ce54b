#pragma once

// Plain geometry values for the cell: positions in metres in the world frame (z up) and
// unit quaternions in ROS order (x, y, z, w). No maths here; core/robot brings Eigen.

namespace nesy::world {

struct Vec3 {
  double x = 0;
  double y = 0;
  double z = 0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

struct Quaternion {
  double x = 0;
  double y = 0;
  double z = 0;
  double w = 1;
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};

struct Pose {
  Vec3 position;
  Quaternion orientation;
  friend bool operator==(const Pose&, const Pose&) = default;
};

}  // namespace nesy::world
