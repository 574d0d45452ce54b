#pragma once

// Pinhole geometry of a frame: world point ↔ pixel + depth, for the renderer, 2D→3D lifting
// and tests. Conventions (the ones Frame states): the pose is world ← optical frame with the
// quaternion in ROS order (x, y, z, w); optical z looks along the view, x to the image's
// right, y down; depth is the distance along optical z (what a RealSense reports), not
// along the ray; pixel centres sit at integer coordinates, so the pixel holding a point is
// its projection rounded.

#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "world/cell.h"
#include "world/geometry.h"

namespace nesy::perception {

struct PixelDepth {
  cv::Point2d pixel;  // continuous image coordinates
  double depth = 0;   // metres along the optical axis, > 0
};

class CameraGeometry {
 public:
  // A non-unit quaternion is normalised (scene files round); a zero one means identity.
  CameraGeometry(const world::CameraIntrinsics& intrinsics, const world::Pose& camera_pose);

  [[nodiscard]] const world::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  [[nodiscard]] const world::Vec3& centre() const { return centre_; }

  [[nodiscard]] world::Vec3 to_optical(const world::Vec3& world_point) const;
  [[nodiscard]] world::Vec3 to_world(const world::Vec3& optical_point) const;
  // A world direction expressed in the optical frame (no translation), and back.
  [[nodiscard]] world::Vec3 direction_to_optical(const world::Vec3& world_direction) const;
  [[nodiscard]] world::Vec3 direction_to_world(const world::Vec3& optical_direction) const;

  // nullopt for a point on or behind the camera plane (depth ≤ 0); a point outside the image
  // still projects (callers clip).
  [[nodiscard]] std::optional<PixelDepth> project(const world::Vec3& world_point) const;
  // The world point seen at `pixel` `depth` metres along the optical axis.
  [[nodiscard]] world::Vec3 deproject(cv::Point2d pixel, double depth) const;
  // The pixel holding a point (its projection rounded); nullopt behind the camera or
  // outside the image.
  [[nodiscard]] std::optional<cv::Point> pixel_of(const world::Vec3& world_point) const;

 private:
  world::CameraIntrinsics intrinsics_;
  world::Vec3 centre_;
  std::array<double, 9> r_{};  // world ← optical rotation, row-major
};

// Intrinsics for the same lens at another output size (a 1280×720 camera rendered at
// 640×360): focal lengths and principal point scale with the image, per axis.
[[nodiscard]] world::CameraIntrinsics scaled_intrinsics(const world::CameraIntrinsics& intrinsics, int width,
                                                        int height);

}  // namespace nesy::perception
