#pragma once

// The cell's collision model (FCL): the two arms' links and grippers from the robot model,
// the table, the basket's walls, the camera and every block, with a held block attached to
// its gripper. One arm is checked at a time against everything else — the motion planner
// moves one arm while the other stands still — and the first contact found is named
// ("left_forearm_link touches block 'red'"), so a failure can say what blocked.
//
// Pairs that may touch: a part and its neighbours in the chain, the gripper and the block
// it holds, the base and shoulder and the table they stand on, and part pairs of one arm
// that collide in every one of 1,000 seeded configurations (geometry that overlaps at a
// joint housing by construction). docs/robot.md lists them for the shipped model.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/robot_model.h"
#include "robot/ur_kinematics.h"
#include "world/world.h"

namespace nesy::robot {

// The rigid parts of an arm, in chain order: base, six links, the gripper (everything fixed
// to the flange), the block it holds.
enum class ArmPart : int { Base = 0, Link1, Link2, Link3, Link4, Link5, Link6, Tool, Held };
inline constexpr int kArmParts = 9;

struct Contact {
  std::string first;     // a body of the arm that was checked
  std::string second;    // what it touches
  bool at_tool = false;  // `first` is the gripper or the block it holds
  friend bool operator==(const Contact&, const Contact&) = default;
};

// Block collision boxes are this much smaller per side than the block, so that a block
// resting on the table or on another block (faces touching exactly) is not a collision.
inline constexpr double kBlockContactMargin = 0.001;

class CollisionWorld {
 public:
  // Arms are the model's, mounted where the cell says (matched by name; a cell arm the
  // model lacks is an error, a model arm the cell lacks keeps its URDF mount).
  CollisionWorld(const RobotModel& model, const world::Cell& cell);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  [[nodiscard]] int arm_count() const { return static_cast<int>(arms_.size()); }
  [[nodiscard]] int arm_index(std::string_view name) const;  // -1 when unknown
  [[nodiscard]] const std::string& arm_name(int arm) const;
  [[nodiscard]] const UrKinematics& kinematics(int arm) const;
  [[nodiscard]] const Eigen::Isometry3d& mount(int arm) const;
  [[nodiscard]] const ArmModel& arm_model(int arm) const;

  // Replaces the obstacles with the world's: table, basket, camera and every block that is
  // not held; a held block is attached to its arm's gripper at the tool centre point.
  void set_world(const world::World& world);

  // An obstacle the world model has no name for (an unknown object seen by the camera, a
  // test probe): a box, world pose, until the next set_world.
  void add_box(std::string name, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose);

  void set_joints(int arm, const Joints& q);
  [[nodiscard]] const Joints& joints(int arm) const;
  // World pose of the arm's tool centre point at its current joints.
  [[nodiscard]] Eigen::Isometry3d tcp_pose(int arm) const;

  // The block becomes part of the arm (it moves with the tool centre point) and stops
  // being an obstacle; detach puts it back as an obstacle where it is now.
  void attach(int arm, const std::string& block, const Eigen::Isometry3d& tcp_to_block, double size);
  void detach(int arm);
  [[nodiscard]] const std::string& attached(int arm) const;                  // "" when the gripper is empty
  [[nodiscard]] const Eigen::Isometry3d& attached_transform(int arm) const;  // tool centre point → held block

  // The first contact of the arm's bodies with anything they may not touch, or nullopt.
  [[nodiscard]] std::optional<Contact> arm_collision(int arm) const;
  // set_joints + arm_collision: what the motion planner's validity checker calls.
  [[nodiscard]] std::optional<Contact> arm_collision_at(int arm, const Joints& q);
  // The smallest distance from the arm's bodies (and its held block) to anything outside the
  // arm they may not touch — table, basket, camera, blocks, the other arm — (0 when in
  // contact), and the pair that realises it. How close the arm is to its own links is not
  // a clearance an operator asks about.
  struct Clearance {
    double distance = 0;
    Contact between;
  };
  [[nodiscard]] Clearance clearance(int arm) const;

  // For each joint, an upper bound on the distance from its axis to any point the joint
  // moves (links beyond it, gripper, held block): a joint step of dq moves no point more
  // than radius × |dq|. The motion checker spaces its states with it.
  [[nodiscard]] Joints sweep_radii(int arm) const;

  // Pairs of bodies the checker ignores, by name (for documentation and tests).
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> allowed_pairs(int arm) const;

  struct Body;  // an FCL object with its name and owner (collision_world.cpp)

 private:
  struct ArmState;
  void build_arm_bodies(ArmState& arm, const ArmModel& model, int index);
  void update_arm(ArmState& arm);
  void learn_always_colliding_pairs(ArmState& arm);
  [[nodiscard]] bool may_touch(const Body& a, const Body& b) const;

  std::vector<std::unique_ptr<ArmState>> arms_;
  std::vector<std::unique_ptr<Body>> obstacles_;  // table, basket, camera, free blocks
};

}  // namespace nesy::robot
