#pragma once

// Pipelines on the shipped scenes for the pipeline suites: the robot model loaded once,
// the simulated LLM with chosen fault rates, and the paper's three demonstration goals.

#include <memory>
#include <string>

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

}  // namespace nesy::test
