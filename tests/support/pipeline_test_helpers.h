#pragma once

// Pipelines on the shipped scenes for the pipeline suites: the robot model loaded once,
// the simulated LLM with chosen fault rates, the paper's three demonstration goals, and a
// problem whose search runs long.

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "llm/simulated_backend.h"
#include "pipeline/pipeline.h"
#include "robot/robot_model.h"
#include "support/pddl_test_helpers.h"
#include "world/scene_file.h"

namespace nesy::test {

inline std::shared_ptr<const robot::RobotModel> shared_robot_model() {
  static const auto model =
      std::make_shared<const robot::RobotModel>(robot::load_robot_model(robot::default_robot_model_path()));
  return model;
}

inline world::Scene shipped_scene(const std::string& name) {
  world::SceneLoad load = world::load_scene(resource_path("scenes/" + name + ".scene.json"));
  if (!load.ok()) throw std::runtime_error(load.error);
  return *load.scene;
}

// The paper's demonstrations, word for word.
inline const char* const kClosestIntoBasket = "Move the closest block into the basket";
inline const char* const kStackRedGreenBlue =
    "Stack the blocks in a new order at the right side of the table. Red at the bottom, green in the middle, and blue "
    "at the top.";
inline const char* const kAlphabetical =
    "Rearrange the blocks in alphabetic order from left to right, based on the letters on the top.";

inline std::shared_ptr<llm::Backend> simulated_llm(bool faults, std::uint64_t seed = 1) {
  llm::SimulatedConfig config;
  config.seed = seed;
  if (!faults) config.rates = llm::FaultRates();
  return std::make_shared<llm::SimulatedBackend>(config);
}

inline pipeline::PipelineInput pipeline_input(const std::string& scene, const std::string& goal,
                                              std::shared_ptr<llm::Backend> llm) {
  pipeline::PipelineInput in;
  in.scene = shipped_scene(scene);
  in.goal = goal;
  in.llm = std::move(llm);
  in.robot = shared_robot_model();
  return in;
}

// Twelve blocks in two towers of six on t1 and t2, with only t3 free, to be rebuilt as one
// interleaved tower on t1: A* with LM-cut does not finish this in seconds (the GUI's
// STOP and Cancel tests cancel it).
inline std::string twelve_block_problem() {
  std::ostringstream p;
  p << "(define (problem twelve)\n  (:domain blocksworld)\n  (:objects";
  for (int i = 1; i <= 12; ++i) p << " b" << i;
  p << " - block t1 t2 t3 - table)\n  (:init\n    (arm-empty)\n";
  const auto tower = [&p](const std::vector<int>& blocks, const char* table) {
    p << "    (on-table b" << blocks.front() << " " << table << ")\n";
    for (std::size_t i = 1; i < blocks.size(); ++i) p << "    (on b" << blocks[i] << " b" << blocks[i - 1] << ")\n";
    p << "    (clear b" << blocks.back() << ")\n";
  };
  tower({1, 2, 3, 4, 5, 6}, "t1");
  tower({7, 8, 9, 10, 11, 12}, "t2");
  p << "    (clear-table t3)\n  )\n  (:goal (and\n";
  const std::vector<int> goal = {7, 1, 8, 2, 9, 3, 10, 4, 11, 5, 12, 6};
  p << "    (on-table b" << goal.front() << " t1)\n";
  for (std::size_t i = 1; i < goal.size(); ++i) p << "    (on b" << goal[i] << " b" << goal[i - 1] << ")\n";
  p << "  ))\n)\n";
  return p.str();
}

}  // namespace nesy::test
