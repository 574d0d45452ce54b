#include "perception/camera_geometry.h"

#include <cmath>

namespace nesy::perception {

CameraGeometry::CameraGeometry(const world::CameraIntrinsics& intrinsics, const world::Pose& camera_pose)
    : intrinsics_(intrinsics), centre_(camera_pose.position) {
  world::Quaternion q = camera_pose.orientation;
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (n < 1e-12) {
    q = {};
  } else {
    q = {q.x / n, q.y / n, q.z / n, q.w / n};
  }
  // The rotation matrix of a unit quaternion (Hamilton convention, as ROS and Eigen use).
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  r_ = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
        2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
        2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

world::Vec3 CameraGeometry::direction_to_optical(const world::Vec3& d) const {
  // Rᵀ·d: optical ← world.
  return {r_[0] * d.x + r_[3] * d.y + r_[6] * d.z, r_[1] * d.x + r_[4] * d.y + r_[7] * d.z,
          r_[2] * d.x + r_[5] * d.y + r_[8] * d.z};
}

world::Vec3 CameraGeometry::direction_to_world(const world::Vec3& d) const {
  return {r_[0] * d.x + r_[1] * d.y + r_[2] * d.z, r_[3] * d.x + r_[4] * d.y + r_[5] * d.z,
          r_[6] * d.x + r_[7] * d.y + r_[8] * d.z};
}

world::Vec3 CameraGeometry::to_optical(const world::Vec3& p) const {
  return direction_to_optical({p.x - centre_.x, p.y - centre_.y, p.z - centre_.z});
}

world::Vec3 CameraGeometry::to_world(const world::Vec3& p) const {
  const world::Vec3 d = direction_to_world(p);
  return {d.x + centre_.x, d.y + centre_.y, d.z + centre_.z};
}

std::optional<PixelDepth> CameraGeometry::project(const world::Vec3& world_point) const {
  const world::Vec3 o = to_optical(world_point);
  if (!(o.z > 0)) return std::nullopt;
  return PixelDepth{{intrinsics_.fx * o.x / o.z + intrinsics_.cx, intrinsics_.fy * o.y / o.z + intrinsics_.cy}, o.z};
}

world::Vec3 CameraGeometry::deproject(cv::Point2d pixel, double depth) const {
  return to_world({(pixel.x - intrinsics_.cx) / intrinsics_.fx * depth,
                   (pixel.y - intrinsics_.cy) / intrinsics_.fy * depth, depth});
}

std::optional<cv::Point> CameraGeometry::pixel_of(const world::Vec3& world_point) const {
  const std::optional<PixelDepth> p = project(world_point);
  if (!p) return std::nullopt;
  const cv::Point px(static_cast<int>(std::lround(p->pixel.x)), static_cast<int>(std::lround(p->pixel.y)));
  if (px.x < 0 || px.y < 0 || px.x >= intrinsics_.width || px.y >= intrinsics_.height) return std::nullopt;
  return px;
}

world::CameraIntrinsics scaled_intrinsics(const world::CameraIntrinsics& in, int width, int height) {
  if (in.width <= 0 || in.height <= 0 || width <= 0 || height <= 0) return in;
  const double sx = static_cast<double>(width) / in.width;
  const double sy = static_cast<double>(height) / in.height;
  // cx·s, as ROS image_proc's resize does: the convention the rest of a pipeline expects.
  return {width, height, in.fx * sx, in.fy * sy, in.cx * sx, in.cy * sy};
}

}  // namespace nesy::perception
