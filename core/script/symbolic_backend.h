#pragma once

// The symbolic tracker: a robot backend that moves blocks in a world::World instead of
// moving arms. A pose is mapped to the table section (or basket) whose place pose is
// below it and, by its height, to a level of the stack there; picking takes the block at
// that level (which must be the top one), placing puts the held block on top of the
// stack. It is what the effect check runs programs against, and what `nesyplan script
// run` uses. Tolerances are in docs/script.md.

#include <string>
#include <vector>

#include "script/robot_backend.h"
#include "world/world.h"

namespace nesy::script {

struct TrackerTolerances {
  double horizontal = 0.025;     // metres from a section's centre (half a block)
  double grasp_vertical = 0.02;  // grasp height vs the block's centre
  double below_top = 0.01;       // a release lower than this under the resting pose collides
  double max_drop = 0.10;        // a release higher than this above the resting pose drops the block
};

class SymbolicBackend : public RobotBackend {
 public:
  explicit SymbolicBackend(world::World world, TrackerTolerances tolerances = {});

  Detection detect_object(const std::string& label) override;
  world::Pose get_grasp_pose(const std::string& label, const Detection& bbox) override;
  void pick_up_object(const world::Pose& pose, const std::string& arm) override;
  void place_object(const world::Pose& pose, const std::string& arm) override;

  [[nodiscard]] const world::World& world() const { return world_; }
  // One line per primitive that changed the world: "pick_up_object: left arm took 'blue' from 'red'".
  [[nodiscard]] const std::vector<std::string>& log() const { return log_; }

 private:
  struct Column {
    std::string table_object;
    const world::Pose* place = nullptr;
    double distance = 0;
  };
  [[nodiscard]] Column column_at(const world::Pose& pose) const;
  [[nodiscard]] std::vector<std::string> arm_ids() const;
  [[nodiscard]] double resting_height(const std::string& table_object) const;  // top of the stack

  world::World world_;
  TrackerTolerances tol_;
  std::vector<std::string> log_;
};

}  // namespace nesy::script
