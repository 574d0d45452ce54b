#pragma once

// The one bridge between core/world's plain serialisable poses (x, y, z + quaternion in
// ROS order x, y, z, w) and the Eigen transforms core/robot computes with.

#include <Eigen/Geometry>

#include "world/geometry.h"

namespace nesy::robot {

inline Eigen::Vector3d to_eigen(const world::Vec3& v) {
  return {v.x, v.y, v.z};
}

inline world::Vec3 to_vec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

// A zero or non-finite quaternion cannot come from a checked scene file; it is normalised
// here so that a slightly denormalised one (seven printed digits) still gives a rotation.
inline Eigen::Isometry3d to_eigen(const world::Pose& p) {
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  q.normalize();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.toRotationMatrix();
  t.translation() = to_eigen(p.position);
  return t;
}

inline world::Pose to_pose(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  const Eigen::Vector3d x = t.translation();
  return world::Pose{{x.x(), x.y(), x.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

}  // namespace nesy::robot
