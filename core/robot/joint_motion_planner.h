#pragma once

// Joint-space motion planning for one arm of the cell with OMPL (RRTConnect by default).
// States are checked with the FCL collision world; a motion between two states is checked
// at states spaced so that no point of the arm, its gripper or the block it holds moves more
// than `max_step` between two checks (joint steps weighted by CollisionWorld::sweep_radii),
// so a 5 cm block cannot slip between two checked states. A direct motion is tried before
// the sampling planner; planner paths are shortcut-simplified and re-checked.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "robot/collision_world.h"
#include "robot/motion_failure.h"
#include "robot/ur_kinematics.h"

namespace nesy::robot {

struct MotionSettings {
  std::string planner = "RRTConnect";  // any name of planner_names()
  double timeout_s = 1.0;              // for the sampling planner
  double simplify_s = 0.05;            // shortcutting budget
  double max_step = 0.01;              // metres any point may move between two checked states
  // OMPL's process-wide seed, set once by the first planner made with a non-zero seed
  // (OMPL allows it only before its first random number): reproducible benchmarks.
  unsigned long seed = 0;
};

// The OMPL geometric planners a setting may name.
std::vector<std::string> planner_names();

struct MotionPlan {
  std::vector<Joints> waypoints;  // start … goal; straight joint-space segments between them
  bool direct = false;            // straight, or straight through a `via` pose: no sampling needed
  double planning_ms = 0;
  std::size_t states_checked = 0;
  [[nodiscard]] double length() const;  // joint-space length, radians (Euclidean over the 6 joints)
};

struct MotionResult {
  std::optional<MotionPlan> plan;
  MotionFailure failure;  // when !plan
  explicit operator bool() const { return plan.has_value(); }
};

class JointMotionPlanner {
 public:
  explicit JointMotionPlanner(CollisionWorld& world, const MotionSettings& settings = {});

  // Plans the arm from `start` to `goal` with everything else as the world stands. The
  // arm is left at `start`. Before sampling, the direct motion and then the two-leg
  // motions through each `via` configuration (a park pose: far from everything) are tried.
  // Failures: motion.collision (start or goal in contact, naming the contact),
  // motion.timeout (no path in time, naming what blocks the direct motion).
  // start and goal are taken by value: a caller's reference into the collision world (its
  // joints()) would change under the planner as it checks states.
  // With `sample` false only the direct and via motions are tried; their failure is then a
  // motion.timeout that took no time (the caller may retry with sampling).
  MotionResult plan(int arm, Joints start, Joints goal, const std::vector<Joints>& via = {}, bool sample = true);

  // The first contact on the straight joint-space motion a → b (a included), checked at
  // the spacing above (or `max_step` when given), or nullopt when free. Leaves the arm at a.
  std::optional<Contact> check_motion(int arm, Joints a, Joints b, double max_step = 0);
  std::optional<Contact> check_path(int arm, const std::vector<Joints>& path, double max_step = 0);

  // How many states a motion a → b is checked at with the given spacing.
  [[nodiscard]] std::size_t motion_steps(int arm, const Joints& a, const Joints& b, double max_step) const;

  [[nodiscard]] const MotionSettings& settings() const { return settings_; }
  [[nodiscard]] CollisionWorld& world() { return world_; }
  [[nodiscard]] std::size_t states_checked() const { return states_checked_; }

 private:
  std::optional<Contact> check_state(int arm, const Joints& q);

  CollisionWorld& world_;
  MotionSettings settings_;
  std::size_t states_checked_ = 0;
};

[[nodiscard]] std::string describe(const Contact& c);  // "left_forearm_link touches block 'red'"
[[nodiscard]] std::string describe(const Joints& q);   // "(0.12, -1.57, …)" in radians

}  // namespace nesy::robot
