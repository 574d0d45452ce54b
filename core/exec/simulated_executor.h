#pragma once

// The simulated executor (README "Layout" core/exec): the robot-program API against a
// simulated cell. Each primitive is checked symbolically first (the tracker of
// script/symbolic_backend.h: is there a block at that pose, is it clear, does the place
// pose fit the stack), then planned as real motions of one arm — OMPL transits and straight
// approaches checked with FCL against the table, the basket, the blocks and the other arm —
// and timed. The world changes only when the motions exist.
//
// Arm choice: the program's `arm=` when given; otherwise the free arm that reaches the block,
// the nearer one first. A held block whose place the holding arm cannot reach is handed over:
// put down where both arms reach (a free section of the shared middle column first, else the
// top of a stack there), picked up by the other arm, and placed by it. Before an arm moves,
// the other one goes to its park pose clear of the table. Failures are PrimitiveErrors with
// the motion.* code (motion.ik, motion.collision, motion.timeout) and what blocked.

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exec/execution_trace.h"
#include "robot/cell_motion.h"
#include "robot/collision_world.h"
#include "robot/robot_model.h"
#include "robot/trajectory.h"
#include "script/robot_backend.h"
#include "script/symbolic_backend.h"
#include "world/world.h"

namespace nesy::exec {

struct ExecutorSettings {
  robot::CellMotionSettings motion;
  robot::JointDynamicsLimits dynamics = robot::ur5e_dynamics_limits();
  double velocity_scale = 0.5;  // a cell's usual speed, not the arm's maximum
  double acceleration_scale = 0.5;
  double gripper_seconds = 0.5;  // closing or opening
  script::TrackerTolerances tolerances;
  // When > 0, every planned segment is checked again at this spacing (metres any point
  // moves) before it runs; the motion benchmark uses 0.001.
  double verify_step = 0;
};

class SimulatedExecutor : public script::RobotBackend {
 public:
  // `start`: where arms stand when the program begins, by arm id (the real arms after a
  // dispatch that stopped part-way); the others at their park pose. Throws
  // std::invalid_argument for an arm the cell does not have or a non-finite joint.
  SimulatedExecutor(world::World world, const robot::RobotModel& model, const ExecutorSettings& settings = {},
                    const std::map<std::string, robot::Joints>& start = {});
  ~SimulatedExecutor() override;

  script::Detection detect_object(const std::string& label) override;
  world::Pose get_grasp_pose(const std::string& label, const script::Detection& bbox) override;
  void pick_up_object(const world::Pose& pose, const std::string& arm) override;
  void place_object(const world::Pose& pose, const std::string& arm) override;
  void at_line(int line) override { line_ = line; }

  [[nodiscard]] const world::World& world() const { return tracker_.world(); }
  // The cell changed outside the robot's control (someone moved a block; a block slipped):
  // the tracker and the collision world take `changed`. What the grippers hold must stay
  // held as it is; throws std::invalid_argument otherwise or for an inconsistent world.
  void disturb(const world::World& changed);
  [[nodiscard]] const ExecutionTrace& trace() const { return trace_; }
  [[nodiscard]] const robot::Joints& initial_joints(const std::string& arm) const;
  [[nodiscard]] robot::Joints joints(const std::string& arm) const;
  // Segments re-checked at verify_step, and those that failed it (should stay 0).
  [[nodiscard]] std::size_t verified_segments() const { return verified_; }
  [[nodiscard]] std::size_t verification_failures() const { return verification_failures_; }
  [[nodiscard]] robot::CollisionWorld& collision_world() { return *collision_; }

 private:
  int line_ = 0;  // the calling line of the next primitive
  int arm_named(const std::string& name, const char* primitive) const;
  void begin_step(const char* primitive);
  void end_step(const std::optional<script::PrimitiveError>& failure);
  void pick(const world::Pose& pose, const std::string& requested_arm);
  void place(const world::Pose& pose, const std::string& requested_arm, bool may_hand_over);
  bool hand_over(int from, int to, const world::Pose& target, std::string& why);
  // Goals for `arm` with every other arm at its park pose (where they will be when it moves).
  robot::CellMotionPlanner::Goals goals_with_others_parked(int arm, const Eigen::Isometry3d& target);
  void park_others(int arm);
  void run(robot::MotionOutcome& outcome);  // verify, time and append its segments
  void gripper(int arm, bool close, const std::string& block);
  void sync_obstacles();

  script::SymbolicBackend tracker_;
  ExecutorSettings settings_;
  std::unique_ptr<robot::CollisionWorld> collision_;
  std::unique_ptr<robot::CellMotionPlanner> motion_;
  std::vector<robot::Joints> initial_;
  ExecutionTrace trace_;
  double clock_ = 0;
  std::size_t verified_ = 0, verification_failures_ = 0;
  std::chrono::steady_clock::time_point step_began_;
  double verify_ms_ = 0;  // spent re-checking in the current step (not planning)
};

}  // namespace nesy::exec
