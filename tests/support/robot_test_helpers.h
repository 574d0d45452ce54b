#pragma once

// The shipped dual-UR5e model and small worlds on the default cell, for the robot and
// executor suites.

#include <string>
#include <utility>
#include <vector>

#include "robot/robot_model.h"
#include "world/cell.h"
#include "world/world.h"

namespace nesy::test {

// Loaded once per test process.
inline const robot::RobotModel& shipped_robot_model() {
  static const robot::RobotModel m = robot::load_robot_model(robot::default_robot_model_path());
  return m;
}

// A plain colour block named after its colour.
inline world::Block colour_block(std::string id, world::Support on) {
  world::Block b;
  b.id = id;
  b.colour = std::move(id);
  b.on = std::move(on);
  return b;
}

inline world::World default_cell_with(std::vector<world::Block> blocks) {
  world::World w;
  w.cell = world::default_cell();
  w.blocks = std::move(blocks);
  return w;
}

}  // namespace nesy::test
