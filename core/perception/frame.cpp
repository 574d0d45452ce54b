#include "perception/frame.h"

#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "perception/detection.h"

namespace nesy::perception {

namespace {

std::string size_of(const cv::Mat& m) {
  return std::to_string(m.cols) + "×" + std::to_string(m.rows);
}

// OpenCV's own type names ("8UC3", "32FC1") are what a user sees in cv::Mat dumps.
std::string type_of(const cv::Mat& m) {
  return cv::typeToString(m.type());
}

std::string problem(const Frame& frame, const std::string& what) {
  const std::string source = frame.source.empty() ? "frame (unnamed source)" : "frame '" + frame.source + "'";
  return source + ": " + what;
}

}  // namespace

std::optional<std::string> check_frame(const Frame& frame, bool need_depth) {
  const cv::Mat& c = frame.colour;
  if (c.empty()) return problem(frame, "no colour image");
  if (c.type() != CV_8UC3) {
    return problem(frame, "colour image is " + type_of(c) + ", expected 8-bit three-channel BGR (CV_8UC3)");
  }
  if (c.cols < 2 || c.rows < 2) return problem(frame, "colour image is " + size_of(c) + ", smaller than 2×2");
  if (frame.intrinsics.width != c.cols || frame.intrinsics.height != c.rows) {
    return problem(frame, "intrinsics are for " + std::to_string(frame.intrinsics.width) + "×" +
                              std::to_string(frame.intrinsics.height) + " but the colour image is " + size_of(c));
  }
  // reshape(1) views the three channels as one plane without copying.
  if (cv::countNonZero(c.reshape(1)) == 0) return problem(frame, "colour image is all black");
  if (!need_depth) return std::nullopt;

  const cv::Mat& d = frame.depth;
  if (d.empty()) return problem(frame, "no depth image (this step needs depth)");
  if (d.size() != c.size()) return problem(frame, "depth is " + size_of(d) + " but colour is " + size_of(c));
  if (d.type() != CV_32FC1) {
    return problem(frame, "depth image is " + type_of(d) + ", expected 32-bit float metres (CV_32FC1)");
  }
  // Valid = positive and finite; NaN compares false, so it drops out of both tests.
  const cv::Mat valid = (d > 0) & (d < std::numeric_limits<float>::infinity());
  if (cv::countNonZero(valid) == 0) return problem(frame, "depth has no valid reading (all zero or invalid)");
  return std::nullopt;
}

double box_iou(const Box2d& a, const Box2d& b) {
  const cv::Rect2d ra(a.x_min, a.y_min, a.x_max - a.x_min, a.y_max - a.y_min);
  const cv::Rect2d rb(b.x_min, b.y_min, b.x_max - b.x_min, b.y_max - b.y_min);
  const double inter = (ra & rb).area();
  const double united = ra.area() + rb.area() - inter;
  return united > 0 ? inter / united : 0;
}

double mask_iou(const cv::Mat& a, const cv::Mat& b) {
  // A detection may come without a mask (box only): it overlaps nothing.
  if (a.empty() || b.empty()) return 0;
  if (a.type() != CV_8UC1 || b.type() != CV_8UC1) {
    throw std::invalid_argument("mask_iou: masks must be CV_8UC1, got " + type_of(a) + " and " + type_of(b));
  }
  if (a.size() != b.size()) {
    throw std::invalid_argument("mask_iou: masks differ in size: " + size_of(a) + " and " + size_of(b));
  }
  const cv::Mat in_a = a != 0;
  const cv::Mat in_b = b != 0;
  const int united = cv::countNonZero(in_a | in_b);
  // Two empty masks agree on nothing being there, but score 0: an IoU rewards found pixels.
  if (united == 0) return 0;
  return static_cast<double>(cv::countNonZero(in_a & in_b)) / united;
}

}  // namespace nesy::perception
