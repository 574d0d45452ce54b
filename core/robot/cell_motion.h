#pragma once

// The motions a pick or a place needs, for one arm of the cell: a planned transit to a
// pose above the target, a straight approach down to it and, after the gripper closes or
// opens, the straight retreat back up. Targets are tool-centre-point poses in the world
// frame (the paper's seven-number poses); a cube looks the same turned by a quarter turn
// about the vertical, so the four quarter-turn variants of a target are all candidates and
// the one nearest the arm's current joints wins.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "robot/cartesian_path.h"
#include "robot/collision_world.h"
#include "robot/joint_motion_planner.h"

namespace nesy::robot {

enum class SegmentKind { Transit, Approach, Retreat };
const char* to_string(SegmentKind kind);

// One arm's motion between two stops: straight joint-space moves between the waypoints.
struct MotionSegment {
  int arm = 0;
  SegmentKind kind = SegmentKind::Transit;
  std::string label;    // "above 'red' on t1"
  std::string holding;  // the block in the gripper during the motion, "" when empty
  std::vector<Joints> waypoints;
  double planning_ms = 0;
  bool direct = false;  // transit without sampling
};

// A way for the arm to stand at a target: the configuration there, the one above it and
// the straight line between them (above first).
struct ArmGoal {
  Joints at{};
  Joints above{};
  std::vector<Joints> approach;
};

struct CellMotionSettings {
  MotionSettings motion;
  CartesianSettings cartesian;
  // How far above the target the straight approach starts; the second is tried when the
  // first is out of reach (a target high on a stack near the edge of the workspace).
  std::array<double, 2> approach_heights{0.10, 0.06};
  int goal_attempts = 3;  // goals to try a transit to before giving up
};

struct MotionOutcome {
  std::vector<MotionSegment> segments;
  std::optional<MotionFailure> failure;
  ArmGoal goal;
  explicit operator bool() const { return !failure; }
};

class CellMotionPlanner {
 public:
  explicit CellMotionPlanner(CollisionWorld& world, const CellMotionSettings& settings = {});

  [[nodiscard]] CollisionWorld& world() { return world_; }
  [[nodiscard]] JointMotionPlanner& joint_planner() { return joints_; }
  [[nodiscard]] const CellMotionSettings& settings() const { return settings_; }

  // Where the arm waits while the other one works: above its own end of the table, gripper
  // down, clear of every section. Found at construction and checked collision-free.
  [[nodiscard]] const Joints& park(int arm) const { return park_.at(arm); }

  // Collision-free goals for the target, nearest the arm's current joints first (at most
  // `limit`). On none: motion.ik when no configuration reaches it at all, motion.collision
  // naming what the nearest one touches.
  struct Goals {
    std::vector<ArmGoal> goals;
    MotionFailure failure;
  };
  Goals goals(int arm, const Eigen::Isometry3d& target, std::size_t limit = 3);

  // Transit to above the target and approach it: the arm ends at the target (its joints in
  // the collision world set there). `label` names the target in segments and failures.
  MotionOutcome reach(int arm, const Eigen::Isometry3d& target, const std::string& label);
  // Back up the approach line of `goal` with whatever the gripper now holds.
  MotionOutcome retreat(int arm, const ArmGoal& goal, const std::string& label);
  // A transit to a joint configuration (parking).
  MotionOutcome move_to(int arm, const Joints& q, const std::string& label);

 private:
  Joints find_park(int arm);

  CollisionWorld& world_;
  CellMotionSettings settings_;
  JointMotionPlanner joints_;
  std::vector<Joints> park_;
};

// "(−0.400, −0.300, 0.790)": a target's position for messages.
std::string describe_position(const Eigen::Isometry3d& pose);

}  // namespace nesy::robot
