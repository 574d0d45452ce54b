#pragma once

// What a detector returns for an open-vocabulary query ("blue block", "green block X",
// "basket"), and the one interface every detector implements.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "perception/frame.h"
#include "world/geometry.h"

namespace nesy::perception {

struct Box2d {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // pixels, max exclusive
  [[nodiscard]] double area() const { return (x_max - x_min) * (y_max - y_min); }
  friend bool operator==(const Box2d&, const Box2d&) = default;
};

// An oriented box standing on the table plane (yaw about the world's vertical only).
struct Box3d {
  world::Pose pose;  // centre; orientation = yaw about world z
  world::Vec3 size;  // metres, in the box's own axes
};

struct Detection {
  std::string label;           // the query it answers, or the detector's own label
  double score = 0;            // 0…1
  Box2d box;                   // in the frame's colour image
  cv::Mat mask;                // CV_8UC1, frame-sized, 255 inside; may be empty (box only)
  std::optional<Box3d> box3d;  // from depth + mask (lifting.h); nullopt without depth
  std::string colour;          // what the detector read: "blue"; "" when unknown
  std::string letter;          // "X", or "" for none / unread
};

class Detector {
 public:
  virtual ~Detector() = default;
  // Everything in the frame the query describes, best first; empty when nothing is seen —
  // never a guess. Throws std::runtime_error for a frame the detector cannot use (with
  // check_frame's message) or a transport failure (HTTP detector).
  virtual std::vector<Detection> detect(const Frame& frame, const std::string& query) = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

// Intersection over union of two masks (CV_8UC1, same size; non-zero = inside).
[[nodiscard]] double mask_iou(const cv::Mat& a, const cv::Mat& b);
// Intersection over union of two boxes; 0 when they do not overlap or both are empty.
[[nodiscard]] double box_iou(const Box2d& a, const Box2d& b);

}  // namespace nesy::perception
