#pragma once
// Forward and analytic inverse kinematics of a Universal Robots arm (UR5e by default).
//
// Frames follow UR's published DH convention: T_i = Rz(q_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i),
// with the base frame of the UR controller (z up through joint 1). Joint 1..6 = shoulder pan,
// shoulder lift, elbow, wrist 1, wrist 2, wrist 3. Lengths in metres, angles in radians.

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>

namespace nesy::robot {

inline constexpr std::size_t kUrJoints = 6;
using Joints = std::array<double, kUrJoints>;

// The six non-zero DH lengths of a UR arm; the alphas are the same for every UR model.
struct UrDh {
  double d1, a2, a3, d4, d5, d6;
};

// UR5e, from Universal Robots' published DH table.
inline constexpr UrDh kUr5eDh{0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996};

struct JointLimits {
  Joints lower;
  Joints upper;
  bool contains(const Joints& q) const;
};

// UR5e: every joint ±2π (the controller's range, docs/decisions.md "Robot").
JointLimits ur5e_limits();

// Up to 8 IK solutions; a fixed-capacity list so a solve never allocates.
struct IkSolutions {
  std::array<Joints, 8> q{};
  std::size_t count = 0;

  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
  const Joints& operator[](std::size_t i) const { return q[i]; }
  const Joints* begin() const { return q.data(); }
  const Joints* end() const { return q.data() + count; }
  std::span<const Joints> view() const { return {q.data(), count}; }
};

using JointWeights = Joints;
inline constexpr JointWeights kUnitWeights{1, 1, 1, 1, 1, 1};
using ValidityPredicate = std::function<bool(const Joints&)>;

class UrKinematics {
 public:
  // flange_to_tool: the tool centre point in the flange frame (identity = the flange itself).
  explicit UrKinematics(const Eigen::Isometry3d& flange_to_tool = Eigen::Isometry3d::Identity(),
                        const UrDh& dh = kUr5eDh, const JointLimits& limits = ur5e_limits());

  const UrDh& dh() const { return dh_; }
  const JointLimits& limits() const { return limits_; }
  const Eigen::Isometry3d& tool_offset() const { return tool_; }

  // Base → frame i for i = 0..6: [0] is the base itself (identity), [6] is the flange.
  std::array<Eigen::Isometry3d, 7> link_frames(const Joints& q) const;
  Eigen::Isometry3d flange_pose(const Joints& q) const;
  // Base → tool centre point = flange_pose(q) * tool_offset().
  Eigen::Isometry3d tool_pose(const Joints& q) const;

  // Every distinct joint vector (up to 8: shoulder left/right × wrist up/down × elbow up/down)
  // whose tool pose is base_to_tool, each joint brought into the limits by adding a multiple
  // of 2π (the one nearest 0). Unreachable, non-finite or out-of-limit poses give fewer or none.
  // At the wrist singularity (q5 = 0 or π) q6 is set to 0 and q4 absorbs the rest.
  IkSolutions inverse(const Eigen::Isometry3d& base_to_tool) const;

  // The IK solution nearest `current` that `valid` accepts (if given), or nullopt.
  std::optional<Joints> nearest_inverse(const Eigen::Isometry3d& base_to_tool, const Joints& current,
                                        const JointWeights& weights = kUnitWeights,
                                        const ValidityPredicate& valid = {}) const;

 private:
  IkSolutions inverse_flange(const Eigen::Isometry3d& base_to_flange) const;

  UrDh dh_;
  JointLimits limits_;
  Eigen::Isometry3d tool_;
  Eigen::Isometry3d tool_inverse_;
};

// Among `solutions`, the one nearest `current` by weighted squared joint distance, each joint
// first moved by multiples of 2π to its in-limits representative nearest `current` (the arm's
// geometry repeats every 2π, its cables do not). Candidates are tried nearest first; the first
// one `valid` accepts (all, if `valid` is empty) is returned, already moved.
std::optional<Joints> choose_nearest(std::span<const Joints> solutions, const Joints& current,
                                     const JointLimits& limits, const JointWeights& weights = kUnitWeights,
                                     const ValidityPredicate& valid = {});

}  // namespace nesy::robot
