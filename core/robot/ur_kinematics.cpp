#include "robot/ur_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace nesy::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// acos/asin arguments this far beyond ±1 are rounding of a boundary pose, not unreachable;
// clamping them moves the tool by ~1e-11 m.
constexpr double kClampTolerance = 1e-10;
// Below this |sin q5| the wrist axes 4 and 6 coincide and q6 is free.
constexpr double kWristSingular = 1e-12;
// Two solutions closer than this (per joint, modulo 2π) are the same one.
constexpr double kSameSolution = 1e-9;

// UR alphas are ±π/2 or 0: their sines and cosines are exact, not cos(π/2) ≈ 6e-17.
constexpr std::array<double, 6> kSinAlpha{1, 0, 0, 1, -1, 0};
constexpr std::array<double, 6> kCosAlpha{0, 1, 1, 0, 0, 1};

Eigen::Isometry3d dh_transform(double theta, double d, double a, std::size_t i) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double ca = kCosAlpha[i], sa = kSinAlpha[i];
  Eigen::Isometry3d t;
  t.matrix() << c, -s * ca, s * sa, a * c,  //
      s, c * ca, -c * sa, a * s,            //
      0, sa, ca, d,                         //
      0, 0, 0, 1;
  return t;
}

double wrap_pi(double x) {
  x = std::remainder(x, kTwoPi);  // [-π, π]
  return x;
}

// x moved by a multiple of 2π into [lo, hi], the representative nearest `target`; nullopt if none.
// The distance is convex in the multiple k, so clamping the unconstrained best k is optimal.
std::optional<double> representative_near(double x, double target, double lo, double hi) {
  const double k_lo = std::ceil((lo - x) / kTwoPi), k_hi = std::floor((hi - x) / kTwoPi);
  if (!(k_lo <= k_hi)) return std::nullopt;
  const double k = std::clamp(std::round((target - x) / kTwoPi), k_lo, k_hi);
  return std::clamp(x + k * kTwoPi, lo, hi);  // clamp: rounding of x + 2πk at a bound
}

// Clamps a cosine that rounding pushed just past ±1; nullopt if it is truly out of range.
std::optional<double> clamp_unit(double c) {
  if (!std::isfinite(c) || std::abs(c) > 1.0 + kClampTolerance) return std::nullopt;
  return std::clamp(c, -1.0, 1.0);
}

bool same_solution(const Joints& a, const Joints& b) {
  for (std::size_t i = 0; i < kUrJoints; ++i)
    if (std::abs(wrap_pi(a[i] - b[i])) > kSameSolution) return false;
  return true;
}

}  // namespace

bool JointLimits::contains(const Joints& q) const {
  for (std::size_t i = 0; i < kUrJoints; ++i)
    if (!(q[i] >= lower[i] && q[i] <= upper[i])) return false;
  return true;
}

JointLimits ur5e_limits() {
  JointLimits l;
  l.lower.fill(-kTwoPi);
  l.upper.fill(kTwoPi);
  return l;
}

UrKinematics::UrKinematics(const Eigen::Isometry3d& flange_to_tool, const UrDh& dh, const JointLimits& limits)
    : dh_(dh), limits_(limits), tool_(flange_to_tool), tool_inverse_(flange_to_tool.inverse(Eigen::Isometry)) {}

std::array<Eigen::Isometry3d, 7> UrKinematics::link_frames(const Joints& q) const {
  const std::array<double, 6> d{dh_.d1, 0, 0, dh_.d4, dh_.d5, dh_.d6};
  const std::array<double, 6> a{0, dh_.a2, dh_.a3, 0, 0, 0};
  std::array<Eigen::Isometry3d, 7> frames;
  frames[0] = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < kUrJoints; ++i) frames[i + 1] = frames[i] * dh_transform(q[i], d[i], a[i], i);
  return frames;
}

Eigen::Isometry3d UrKinematics::flange_pose(const Joints& q) const {
  return link_frames(q)[6];
}

Eigen::Isometry3d UrKinematics::tool_pose(const Joints& q) const {
  return flange_pose(q) * tool_;
}

IkSolutions UrKinematics::inverse(const Eigen::Isometry3d& base_to_tool) const {
  return inverse_flange(base_to_tool * tool_inverse_);
}

// The closed form of Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10
// Arms" (2013), derived for this DH table. Joints 2, 3, 4 share one axis direction z1 =
// (sin q1, -cos q1, 0); everything else follows from projecting onto it.
IkSolutions UrKinematics::inverse_flange(const Eigen::Isometry3d& t) const {
  IkSolutions out;
  if (!t.matrix().allFinite()) return out;
  const Eigen::Vector3d p = t.translation();
  const Eigen::Matrix3d r = t.linear();
  const Eigen::Vector3d wrist = p - dh_.d6 * r.col(2);  // origin of frame 5

  // Shoulder: the wrist centre lies d4 along z1 from the base, so sin(q1 - psi) = d4 / radius.
  const double radius = std::hypot(wrist.x(), wrist.y());
  const auto shoulder_cos = clamp_unit(radius > 0 ? dh_.d4 / radius : 2.0);
  if (!shoulder_cos) return out;
  const double psi = std::atan2(wrist.y(), wrist.x());
  const double phi = std::acos(*shoulder_cos);

  for (const double q1 : {psi + kPi / 2 + phi, psi + kPi / 2 - phi}) {
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    // Wrist 2: z1 seen in the flange frame is (cos q6 sin q5, -sin q6 sin q5, cos q5). Taking
    // q5 = atan2(|sin q5|, cos q5) from all three components, not acos of the last, keeps it
    // exact near q5 = 0 or π, where acos loses half the digits (~1e-8 rad, ~1e-9 m at the TCP).
    // The flange position adds nothing: the wrist centre already lies d4 along z1 (q1 above).
    const double x_on_z1 = r(0, 0) * s1 - r(1, 0) * c1;
    const double y_on_z1 = r(0, 1) * s1 - r(1, 1) * c1;
    const double z_on_z1 = r(0, 2) * s1 - r(1, 2) * c1;
    const double wrist_angle = std::atan2(std::hypot(x_on_z1, y_on_z1), z_on_z1);
    const Eigen::Isometry3d t1_inv = dh_transform(q1, dh_.d1, 0, 0).inverse(Eigen::Isometry);

    for (const double q5 : {wrist_angle, -wrist_angle}) {
      const double s5 = std::sin(q5);
      const double sign = s5 > 0 ? 1.0 : -1.0;
      const double q6 = std::abs(s5) < kWristSingular ? 0.0 : std::atan2(-y_on_z1 * sign, x_on_z1 * sign);
      // Frame 4 in frame 1: a planar two-link problem (a2, a3) plus the summed angle q2+q3+q4.
      const Eigen::Isometry3d t14 = t1_inv * t * dh_transform(q6, dh_.d6, 0, 5).inverse(Eigen::Isometry) *
                                    dh_transform(q5, dh_.d5, 0, 4).inverse(Eigen::Isometry);
      const double px = t14.translation().x(), py = t14.translation().y();
      const auto c3 = clamp_unit((px * px + py * py - dh_.a2 * dh_.a2 - dh_.a3 * dh_.a3) / (2 * dh_.a2 * dh_.a3));
      if (!c3) continue;
      const double q234 = std::atan2(t14(1, 0), t14(0, 0));

      for (const double q3 : {std::acos(*c3), -std::acos(*c3)}) {
        const double q2 = std::atan2(py, px) - std::atan2(dh_.a3 * std::sin(q3), dh_.a2 + dh_.a3 * std::cos(q3));
        const Joints raw{q1, q2, q3, q234 - q2 - q3, q5, q6};
        Joints q;
        bool in_limits = true;
        for (std::size_t i = 0; i < kUrJoints && in_limits; ++i) {
          const auto v = representative_near(wrap_pi(raw[i]), 0.0, limits_.lower[i], limits_.upper[i]);
          in_limits = v.has_value();
          if (v) q[i] = *v;
        }
        if (!in_limits) continue;
        if (std::any_of(out.begin(), out.end(), [&](const Joints& o) { return same_solution(o, q); })) continue;
        out.q[out.count++] = q;
      }
    }
  }
  return out;
}

std::optional<Joints> UrKinematics::nearest_inverse(const Eigen::Isometry3d& base_to_tool, const Joints& current,
                                                    const JointWeights& weights, const ValidityPredicate& valid) const {
  const IkSolutions all = inverse(base_to_tool);
  return choose_nearest(all.view(), current, limits_, weights, valid);
}

std::optional<Joints> choose_nearest(std::span<const Joints> solutions, const Joints& current,
                                     const JointLimits& limits, const JointWeights& weights,
                                     const ValidityPredicate& valid) {
  struct Candidate {
    Joints q;
    double distance;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(solutions.size());
  for (const Joints& s : solutions) {
    Candidate c{{}, 0.0};
    bool ok = true;
    for (std::size_t i = 0; i < kUrJoints && ok; ++i) {
      const auto v = representative_near(s[i], current[i], limits.lower[i], limits.upper[i]);
      ok = v.has_value();
      if (!v) break;
      c.q[i] = *v;
      const double d = *v - current[i];
      c.distance += weights[i] * d * d;
    }
    if (ok) candidates.push_back(c);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  for (const Candidate& c : candidates)
    if (!valid || valid(c.q)) return c.q;
  return std::nullopt;
}

}  // namespace nesy::robot
