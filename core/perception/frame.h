#pragma once

// One camera frame as perception sees it (README "Layout" core/perception): colour, depth in
// metres, the intrinsics and the camera pose it was taken with. Every frame source fills
// one; every detector reads one.

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "world/cell.h"
#include "world/geometry.h"

namespace nesy::perception {

struct Frame {
  cv::Mat colour;  // CV_8UC3, BGR (OpenCV's order), intrinsics.width × intrinsics.height
  cv::Mat depth;   // CV_32FC1, metres along the optical axis, 0 = no reading; empty when the source has none
  world::CameraIntrinsics intrinsics;
  world::Pose camera_pose;  // world ← optical frame (z along the view)
  double timestamp = 0;     // seconds since the source started
  bool simulated = false;   // rendered, not seen
  std::string source;       // "simulated", "video:/dev/video0", "images:frames/0001.png", …
};

// Why a frame cannot be used, or nullopt: empty colour, not 8-bit three-channel, smaller
// than 2×2, all black, intrinsics that disagree with the image size, and — when depth is
// needed — no depth, depth of another size than colour, not 32-bit float, or no valid
// reading anywhere. One line, naming the frame's source.
[[nodiscard]] std::optional<std::string> check_frame(const Frame& frame, bool need_depth);

}  // namespace nesy::perception
