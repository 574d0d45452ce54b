#include "perception/grasp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "perception/lifting.h"

namespace nesy::perception {

namespace {

// The cell's tool orientation over a section (core/world/cell.cpp kPlaceOrientation).
constexpr world::Quaternion kDown{0.5, -0.5, -0.5, -0.5};
constexpr double kPi = std::numbers::pi;

world::Quaternion multiply(const world::Quaternion& a, const world::Quaternion& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

using Polygon = std::vector<cv::Point2d>;

Polygon rectangle(cv::Point2d centre, double angle, double half_along, double half_across) {
  const cv::Point2d u(std::cos(angle), std::sin(angle));
  const cv::Point2d v(-u.y, u.x);
  return {centre + half_along * u + half_across * v, centre - half_along * u + half_across * v,
          centre - half_along * u - half_across * v, centre + half_along * u - half_across * v};
}

double point_segment(cv::Point2d p, cv::Point2d a, cv::Point2d b) {
  const cv::Point2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.dot(ab)), 0.0, 1.0);
  return cv::norm(p - (a + t * ab));
}

bool inside(cv::Point2d p, const Polygon& poly) {
  bool positive = false, negative = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const cv::Point2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const double cross = (b - a).cross(p - a);
    positive |= cross > 0;
    negative |= cross < 0;
  }
  return !(positive && negative);
}

// Distance between two convex polygons, 0 when they touch or overlap.
double distance(const Polygon& a, const Polygon& b) {
  for (const cv::Point2d& p : a) {
    if (inside(p, b)) return 0;
  }
  for (const cv::Point2d& p : b) {
    if (inside(p, a)) return 0;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const Polygon& from = pass == 0 ? a : b;
    const Polygon& to = pass == 0 ? b : a;
    for (const cv::Point2d& p : from) {
      for (std::size_t i = 0; i < to.size(); ++i)
        best = std::min(best, point_segment(p, to[i], to[(i + 1) % to.size()]));
    }
  }
  // Crossing edges with no vertex inside (two thin rectangles in a cross) also overlap.
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const cv::Point2d p = a[i], r = a[(i + 1) % a.size()] - p, q = b[j], s = b[(j + 1) % b.size()] - q;
      const double d = r.cross(s);
      if (std::abs(d) < 1e-15) continue;
      const double t = (q - p).cross(s) / d, u = (q - p).cross(r) / d;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return 0;
    }
  }
  return best;
}

// |angle| folded into [0, period/2]: how far from the nearest multiple of `period`.
double off_by(double angle, double period) {
  const double a = std::fmod(std::fmod(angle, period) + period, period);
  return std::min(a, period - a);
}

}  // namespace

std::array<double, 7> Grasp::as_array() const {
  return {pose.position.x,    pose.position.y,    pose.position.z,   pose.orientation.x,
          pose.orientation.y, pose.orientation.z, pose.orientation.w};
}

world::Quaternion grasp_orientation(double yaw) {
  return multiply(yaw_quaternion(yaw), kDown);
}

std::optional<Grasp> select_grasp(const Detection& target, const std::vector<Detection>& scene, const GraspOptions& o) {
  if (!target.box3d) return std::nullopt;
  const Box3d& box = *target.box3d;
  const world::Vec3& c = box.pose.position;
  const double block_yaw = yaw_of(box.pose);
  const double finger_low = c.z - o.finger_below, finger_high = c.z + o.finger_above;
  // Neighbours as footprints, only those reaching the fingers' heights (not the block the
  // target stands on: the fingertips end above it).
  std::vector<Polygon> obstacles;
  for (const Detection& d : scene) {
    if (!d.box3d || &d == &target) continue;
    const Box3d& b = *d.box3d;
    if (std::abs(b.pose.position.x - c.x) < 1e-9 && std::abs(b.pose.position.y - c.y) < 1e-9 &&
        std::abs(b.pose.position.z - c.z) < 1e-9) {
      continue;  // the target itself, copied into the scene
    }
    const double low = b.pose.position.z - b.size.z / 2, high = b.pose.position.z + b.size.z / 2;
    if (high <= finger_low || low >= finger_high) continue;
    obstacles.push_back(rectangle({b.pose.position.x, b.pose.position.y}, yaw_of(b.pose), b.size.x / 2, b.size.y / 2));
  }

  std::optional<Grasp> best;
  double best_misalignment = 0;
  const int samples = std::max(1, o.yaw_samples);
  for (int i = 0; i < samples; ++i) {
    const double yaw = -kPi / 3 + i * (2 * kPi / 3) / samples;
    double clearance = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      // Finger 1 points along world −y at yaw 0 (the flange's x is the TCP's −z).
      const double angle = yaw - kPi / 2 + k * 2 * kPi / 3;
      const cv::Point2d centre(c.x + o.finger_radius * std::cos(angle), c.y + o.finger_radius * std::sin(angle));
      const Polygon finger = rectangle(centre, angle, o.finger_depth / 2, o.finger_width / 2);
      for (const Polygon& obstacle : obstacles) clearance = std::min(clearance, distance(finger, obstacle));
    }
    Grasp g;
    g.yaw = yaw;
    g.clearance = clearance;
    g.score = std::isfinite(clearance) ? std::min(1.0, clearance / o.wanted_clearance) : 1.0;
    g.pose.position = c;
    g.pose.orientation = grasp_orientation(yaw);
    // A finger square on a face presses flat; three fingers 120° apart can square only one.
    const double misalignment = off_by(yaw - block_yaw, kPi / 2);
    const bool better = !best || g.score > best->score + 1e-9 ||
                        (std::abs(g.score - best->score) <= 1e-9 &&
                         (misalignment < best_misalignment - 1e-9 ||
                          (std::abs(misalignment - best_misalignment) <= 1e-9 && std::abs(yaw) < std::abs(best->yaw))));
    if (better) {
      best = g;
      best_misalignment = misalignment;
    }
  }
  return best;
}

}  // namespace nesy::perception
