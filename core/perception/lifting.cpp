#include "perception/lifting.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "perception/camera_geometry.h"

namespace nesy::perception {

namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

double planar_distance(const world::Vec3& a, const world::Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// 1 inside [0, limit/2], falling linearly to 0 at `limit`: a score for how far a measured
// offset is from textbook geometry.
double fit_of(double offset, double limit) {
  const double o = std::abs(offset);
  if (o <= limit / 2) return 1;
  return std::clamp(2 * (limit - o) / limit, 0.0, 1.0);
}

}  // namespace

cv::Mat world_points(const Frame& frame) {
  const CameraGeometry camera(frame.intrinsics, frame.camera_pose);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cv::Mat out(frame.depth.size(), CV_32FC3, cv::Scalar(nan, nan, nan));
  for (int r = 0; r < frame.depth.rows; ++r) {
    const float* d = frame.depth.ptr<float>(r);
    cv::Vec3f* o = out.ptr<cv::Vec3f>(r);
    for (int c = 0; c < frame.depth.cols; ++c) {
      if (!(d[c] > 0) || !std::isfinite(d[c])) continue;
      const world::Vec3 p = camera.deproject(cv::Point2d(c, r), d[c]);
      o[c] = cv::Vec3f(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
    }
  }
  return out;
}

std::vector<world::Vec3> mask_points(const Frame& frame, const cv::Mat& mask) {
  std::vector<world::Vec3> out;
  if (mask.empty() || frame.depth.empty()) return out;
  const CameraGeometry camera(frame.intrinsics, frame.camera_pose);
  std::vector<cv::Point> pixels;
  cv::findNonZero(mask, pixels);
  out.reserve(pixels.size());
  for (const cv::Point& px : pixels) {
    const float d = frame.depth.at<float>(px);
    if (!(d > 0) || !std::isfinite(d)) continue;
    out.push_back(camera.deproject(cv::Point2d(px.x, px.y), d));
  }
  return out;
}

double yaw_of(const world::Pose& pose) {
  const world::Quaternion& q = pose.orientation;
  return std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

world::Quaternion yaw_quaternion(double yaw) {
  return {0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
}

std::optional<Box3d> box_from_top_face(const std::vector<world::Vec3>& points, double pixel_metres, double height) {
  if (points.size() < 5) return std::nullopt;
  std::vector<cv::Point2f> xy;
  std::vector<double> z;
  xy.reserve(points.size());
  z.reserve(points.size());
  for (const world::Vec3& p : points) {
    xy.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    z.push_back(p.z);
  }
  const cv::RotatedRect rect = cv::minAreaRect(xy);
  double w = rect.size.width + pixel_metres;
  double l = rect.size.height + pixel_metres;
  // OpenCV's angle is that of the `width` side; fold to [−45°, 45°) and swap the sides to match.
  double yaw = rect.angle * std::numbers::pi / 180;
  while (yaw >= std::numbers::pi / 4) {
    yaw -= std::numbers::pi / 2;
    std::swap(w, l);
  }
  while (yaw < -std::numbers::pi / 4) {
    yaw += std::numbers::pi / 2;
    std::swap(w, l);
  }
  const double top = median(z);
  const double h = height > 0 ? height : (w + l) / 2;
  Box3d box;
  box.pose.position = {rect.center.x, rect.center.y, top - h / 2};
  box.pose.orientation = yaw_quaternion(yaw);
  box.size = {w, l, h};
  return box;
}

std::optional<Box3d> lift_top_face(const Frame& frame, const cv::Mat& mask, double height) {
  const std::vector<world::Vec3> points = mask_points(frame, mask);
  if (points.empty()) return std::nullopt;
  // One pixel at the face: its depth (the median reading under the mask) over the focal length.
  std::vector<double> depths;
  std::vector<cv::Point> pixels;
  cv::findNonZero(mask, pixels);
  for (const cv::Point& px : pixels) {
    const float d = frame.depth.at<float>(px);
    if (d > 0 && std::isfinite(d)) depths.push_back(d);
  }
  const double pixel = median(depths) / std::max(1.0, (frame.intrinsics.fx + frame.intrinsics.fy) / 2);
  return box_from_top_face(points, pixel, height);
}

double section_pitch(const world::Cell& cell) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cell.sections.size(); ++i) {
    for (std::size_t j = i + 1; j < cell.sections.size(); ++j) {
      best = std::min(best, planar_distance(cell.sections[i].pose.position, cell.sections[j].pose.position));
    }
  }
  return std::isfinite(best) ? best : 0.225;  // one section: the paper's pitch
}

std::optional<TablePlace> table_place(const world::Cell& cell, const world::Vec3& point) {
  std::optional<TablePlace> best;
  for (const std::string& id : cell.table_objects()) {
    const world::Pose* pose = cell.place_pose(id);
    const double d = planar_distance(pose->position, point);
    if (!best || d < best->distance) best = TablePlace{id, d};
  }
  if (best && best->distance > section_pitch(cell) / 2) return std::nullopt;
  return best;
}

std::vector<Support3d> infer_supports(const std::vector<Box3d>& boxes, const world::Cell& cell, double block_size) {
  std::vector<Support3d> out(boxes.size());
  const double tolerance = block_size / 3;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const world::Vec3& c = boxes[i].pose.position;
    Support3d& s = out[i];
    const double bottom = c.z - boxes[i].size.z / 2;
    const std::optional<TablePlace> place = table_place(cell, c);
    if (place) s.table_object = place->table_object;
    if (std::abs(bottom - cell.table_height) <= tolerance) {
      if (!place) continue;  // on the table but off every section: Unknown
      s.kind = Support3d::Kind::Table;
      s.fit = std::min(fit_of(bottom - cell.table_height, tolerance), fit_of(place->distance, section_pitch(cell) / 2));
      continue;
    }
    // The best box below: in the same column, one block lower.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      if (j == i) continue;
      const world::Vec3& b = boxes[j].pose.position;
      const double lateral = planar_distance(b, c);
      const double vertical = (c.z - b.z) - block_size;
      if (lateral > block_size / 2 || std::abs(vertical) > tolerance) continue;
      const double cost = lateral / (block_size / 2) + std::abs(vertical) / tolerance;
      if (cost < best) {
        best = cost;
        s.kind = Support3d::Kind::Block;
        s.below = static_cast<int>(j);
        s.fit = std::min(fit_of(lateral, block_size / 2), fit_of(vertical, tolerance));
      }
    }
  }
  return out;
}

}  // namespace nesy::perception
