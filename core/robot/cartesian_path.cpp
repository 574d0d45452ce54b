#include "robot/cartesian_path.h"

#include "robot/joint_math.h"

#include <algorithm>
#include <cmath>

namespace nesy::robot {

namespace {

Joints midpoint(const Joints& a, const Joints& b) {
  return lerp(a, b, 0.5);
}

// How far the pose is from the wanted one: position error plus a 5 cm lever on the angle
// (a tool rotated by 0.02 rad moves a grasped cube's corner about 1 mm).
double pose_error(const Eigen::Isometry3d& actual, const Eigen::Isometry3d& wanted) {
  const double angle = Eigen::AngleAxisd(actual.linear().transpose() * wanted.linear()).angle();
  return (actual.translation() - wanted.translation()).norm() + 0.05 * angle;
}

struct Follower {
  const UrKinematics& kin;
  const CartesianSettings& settings;
  std::vector<Joints>& out;

  // Appends the waypoints after qa up to and including qb.
  bool follow(const Joints& qa, const Eigen::Isometry3d& pa, const Joints& qb, const Eigen::Isometry3d& pb, int depth) {
    const Eigen::Isometry3d pm = interpolate(pa, pb, 0.5);
    const Joints straight = midpoint(qa, qb);
    if (pose_error(kin.tool_pose(straight), pm) <= settings.tolerance &&
        max_abs_difference(qa, qb) <= settings.max_joint_jump) {
      out.push_back(qb);
      return true;
    }
    if (depth >= settings.max_depth) return false;
    const std::optional<Joints> qm = kin.nearest_inverse(pm, straight);
    if (!qm || max_abs_difference(qa, *qm) > settings.max_joint_jump ||
        max_abs_difference(*qm, qb) > settings.max_joint_jump)
      return false;
    return follow(qa, pa, *qm, pm, depth + 1) && follow(*qm, pm, qb, pb, depth + 1);
  }
};

}  // namespace

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(t, qb).toRotationMatrix();
  out.translation() = a.translation() + t * (b.translation() - a.translation());
  return out;
}

std::optional<std::vector<Joints>> cartesian_line(const UrKinematics& kinematics, const Joints& q_from,
                                                  const Eigen::Isometry3d& to, const CartesianSettings& settings) {
  const Eigen::Isometry3d from = kinematics.tool_pose(q_from);
  const std::optional<Joints> q_to = kinematics.nearest_inverse(to, q_from);
  if (!q_to) return std::nullopt;
  std::vector<Joints> out{q_from};
  Follower f{kinematics, settings, out};
  // Split once up front so that even a line whose middle happens to lie on the straight
  // joint motion is checked at its quarter points.
  const Eigen::Isometry3d mid_pose = interpolate(from, to, 0.5);
  const std::optional<Joints> q_mid = kinematics.nearest_inverse(mid_pose, midpoint(q_from, *q_to));
  if (!q_mid) return std::nullopt;
  if (!f.follow(q_from, from, *q_mid, mid_pose, 1) || !f.follow(*q_mid, mid_pose, *q_to, to, 1)) return std::nullopt;
  return out;
}

}  // namespace nesy::robot
