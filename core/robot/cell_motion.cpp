#include "robot/cell_motion.h"

#include "robot/joint_math.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace nesy::robot {

namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// The target turned about the vertical through it (the tool's x axis points down in the
// cell's poses, but turning in the world frame does not depend on that).
Eigen::Isometry3d turned(const Eigen::Isometry3d& target, double angle) {
  Eigen::Isometry3d t = target;
  t.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix() * target.linear();
  return t;
}

Eigen::Isometry3d raised(const Eigen::Isometry3d& target, double height) {
  Eigen::Isometry3d t = target;
  t.translation().z() += height;
  return t;
}

// The gripper pointing down as over the table sections: tool x = world -z (docs/robot.md).
Eigen::Matrix3d gripper_down() {
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitZ();
  r.col(1) = -Eigen::Vector3d::UnitX();
  r.col(2) = Eigen::Vector3d::UnitY();
  return r;
}

}  // namespace

const char* to_string(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::Transit:
      return "transit";
    case SegmentKind::Approach:
      return "approach";
    case SegmentKind::Retreat:
      return "retreat";
  }
  return "?";
}

std::string describe_position(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", p.x(), p.y(), p.z());
}

CellMotionPlanner::CellMotionPlanner(CollisionWorld& world, const CellMotionSettings& settings)
    : world_(world), settings_(settings), joints_(world_, settings_.motion) {
  for (int arm = 0; arm < world_.arm_count(); ++arm) park_.push_back(find_park(arm));
}

Joints CellMotionPlanner::find_park(int arm) {
  // Away from the other arms, above the arm's own end of the table.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int i = 0; i < world_.arm_count(); ++i) centre += world_.mount(i).translation();
  centre /= world_.arm_count();
  const Eigen::Isometry3d& mount = world_.mount(arm);
  Eigen::Vector3d outward = mount.translation() - centre;
  outward.z() = 0;
  outward = outward.norm() > 1e-9 ? outward.normalized() : Eigen::Vector3d::UnitY();
  const Joints saved = world_.joints(arm);
  // A familiar UR "ready" posture to stay near: upper arm up, forearm forward, wrist down.
  const Joints ready{0, -std::numbers::pi / 2, std::numbers::pi / 2, -std::numbers::pi / 2, -std::numbers::pi / 2, 0};
  const UrKinematics& kin = world_.kinematics(arm);
  for (double out : {0.25, 0.35, 0.15}) {
    for (double up : {0.45, 0.35, 0.55}) {
      Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
      tcp.linear() = gripper_down();
      tcp.translation() = mount.translation() + out * outward + Eigen::Vector3d(0, 0, up);
      const auto q = kin.nearest_inverse(mount.inverse() * tcp, ready, kUnitWeights,
                                         [&](const Joints& c) { return !world_.arm_collision_at(arm, c); });
      if (q) {
        world_.set_joints(arm, saved);
        return *q;
      }
    }
  }
  world_.set_joints(arm, saved);
  return ready;  // the robot model is unlike a UR5e on a table; motions will report it
}

CellMotionPlanner::Goals CellMotionPlanner::goals(int arm, const Eigen::Isometry3d& target, std::size_t limit) {
  const UrKinematics& kin = world_.kinematics(arm);
  const Joints current = world_.joints(arm);
  const Eigen::Isometry3d to_base = world_.mount(arm).inverse();
  struct Candidate {
    Joints at;
    Eigen::Isometry3d pose;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (int quarter = 0; quarter < 4; ++quarter) {
    const Eigen::Isometry3d pose = turned(target, quarter * std::numbers::pi / 2);
    for (const Joints& solution : kin.inverse(to_base * pose)) {
      const std::optional<Joints> near = choose_nearest(std::span<const Joints>(&solution, 1), current, kin.limits());
      if (!near) continue;
      candidates.push_back({*near, pose, squared_distance(*near, current)});
      // The nearest joint values are not always reachable: with the gripper on, the arm
      // collides with itself wherever q5 = ±π (the tool folds back onto the forearm), so a
      // goal whose q5 lies across that wall from the current one cannot be reached by any
      // motion, however near. Each joint's other turn (±2π, within the limits) is the same
      // pose and a candidate too.
      for (std::size_t i = 0; i < kUrJoints; ++i) {
        for (const double turn : {-2 * std::numbers::pi, 2 * std::numbers::pi}) {
          Joints q = *near;
          q[i] += turn;
          if (q[i] < kin.limits().lower[i] || q[i] > kin.limits().upper[i]) continue;
          candidates.push_back({q, pose, squared_distance(q, current)});
        }
      }
    }
  }
  Goals out;
  if (candidates.empty()) {
    const double reach = (to_base * target).translation().norm();
    out.failure = {kMotionIk, fmt::format("no configuration of the {} arm reaches {} ({:.3f} m from its base)",
                                          world_.arm_name(arm), describe_position(target), reach)};
    return out;
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  // What to report if nothing works: the nearest candidate's problem, unless some candidate
  // collides at the gripper itself — that is about the target (inside the table, in a
  // block), not about one way of getting there.
  std::optional<std::string> first_problem, tool_problem;
  // Goals that differ only in the last joint (the quarter turns of the cube) share the
  // arm's whole posture: a transit that cannot reach one cannot reach the others, so only
  // the nearest of them becomes a goal.
  auto same_posture = [](const Joints& a, const Joints& b) {
    for (std::size_t i = 0; i + 1 < kUrJoints; ++i)
      if (std::abs(a[i] - b[i]) > 1e-6) return false;
    return true;
  };
  for (const Candidate& c : candidates) {
    if (out.goals.size() >= limit) break;
    if (std::any_of(out.goals.begin(), out.goals.end(), [&](const ArmGoal& g) { return same_posture(g.at, c.at); })) {
      continue;
    }
    if (auto contact = world_.arm_collision_at(arm, c.at)) {
      const std::string what = fmt::format("at the target {}", describe(*contact));
      if (!first_problem) first_problem = what;
      if (contact->at_tool && !tool_problem) tool_problem = what;
      continue;
    }
    for (double height : settings_.approach_heights) {
      const auto line = cartesian_line(kin, c.at, to_base * raised(c.pose, height), settings_.cartesian);
      if (!line) {
        if (!first_problem) first_problem = fmt::format("the straight line {:.2f} m up cannot be followed", height);
        continue;
      }
      std::vector<Joints> approach(line->rbegin(), line->rend());
      if (auto contact = joints_.check_path(arm, approach)) {
        if (!first_problem) first_problem = fmt::format("the approach from above: {}", describe(*contact));
        continue;
      }
      out.goals.push_back(ArmGoal{c.at, approach.front(), std::move(approach)});
      break;
    }
  }
  world_.set_joints(arm, current);
  if (out.goals.empty()) {
    out.failure = {
        kMotionCollision,
        fmt::format("every configuration of the {} arm that reaches {} collides; nearest: {}", world_.arm_name(arm),
                    describe_position(target), tool_problem.value_or(first_problem.value_or("?")))};
  }
  return out;
}

MotionOutcome CellMotionPlanner::reach(int arm, const Eigen::Isometry3d& target, const std::string& label) {
  MotionOutcome outcome;
  const auto began = Clock::now();
  Goals g = goals(arm, target, static_cast<std::size_t>(settings_.goal_attempts));
  if (g.goals.empty()) {
    outcome.failure = g.failure;
    return outcome;
  }
  const double goal_ms = elapsed_ms(began);
  const Joints start = world_.joints(arm);
  const std::string& holding = world_.attached(arm);
  // First every goal by a direct motion (straight or through the park pose), which is
  // cheap, then by sampling: the nearest goal may be one no motion reaches (across the
  // wrist's wall), and its sampling timeout should not be paid when another goal is a
  // straight move away.
  std::vector<bool> tried_direct(g.goals.size(), false);
  for (std::size_t attempt = 0; attempt < 2 * g.goals.size(); ++attempt) {
    const int pass = attempt < g.goals.size() ? 0 : 1;
    const std::size_t k = attempt % g.goals.size();
    ArmGoal& goal = g.goals[k];
    if (pass == 1 && !tried_direct[k]) continue;
    MotionResult transit = joints_.plan(arm, start, goal.above, {park_.at(arm)}, /*sample=*/pass == 1);
    if (!transit) {
      // Only a timeout is worth sampling for; a collision at the start or goal stays one.
      if (pass == 0) tried_direct[k] = transit.failure.code == kMotionTimeout;
      outcome.failure = transit.failure;
      continue;
    }
    // Finding the goals (IK, approach line, their checks) is part of the transit's planning.
    outcome.segments.push_back(MotionSegment{arm, SegmentKind::Transit, "above " + label, holding,
                                             std::move(transit.plan->waypoints), transit.plan->planning_ms + goal_ms,
                                             transit.plan->direct});
    outcome.segments.push_back(MotionSegment{arm, SegmentKind::Approach, label, holding, goal.approach, 0, true});
    outcome.failure.reset();
    world_.set_joints(arm, goal.at);
    outcome.goal = std::move(goal);
    return outcome;
  }
  return outcome;
}

MotionOutcome CellMotionPlanner::retreat(int arm, const ArmGoal& goal, const std::string& label) {
  MotionOutcome outcome;
  const auto began = Clock::now();
  std::vector<Joints> back(goal.approach.rbegin(), goal.approach.rend());
  // The gripper's load changed at the target: the way back is checked with it.
  if (auto contact = joints_.check_path(arm, back)) {
    outcome.failure = {kMotionCollision, fmt::format("the {} arm cannot retreat from {}: {}", world_.arm_name(arm),
                                                     label, describe(*contact))};
    return outcome;
  }
  outcome.segments.push_back(MotionSegment{arm, SegmentKind::Retreat, "up from " + label, world_.attached(arm),
                                           std::move(back), elapsed_ms(began), true});
  world_.set_joints(arm, goal.above);
  outcome.goal = goal;
  return outcome;
}

MotionOutcome CellMotionPlanner::move_to(int arm, const Joints& q, const std::string& label) {
  MotionOutcome outcome;
  MotionResult transit = joints_.plan(arm, world_.joints(arm), q, {park_.at(arm)});
  if (!transit) {
    outcome.failure = transit.failure;
    return outcome;
  }
  outcome.segments.push_back(MotionSegment{arm, SegmentKind::Transit, label, world_.attached(arm),
                                           std::move(transit.plan->waypoints), transit.plan->planning_ms,
                                           transit.plan->direct});
  world_.set_joints(arm, q);
  return outcome;
}

}  // namespace nesy::robot
