#pragma once

// Closed-loop execution (issue 8): the robot program drives the simulated cell through
// this backend, which after every pick and place looks at the cell again and compares
// what the camera sees with the atoms the plan predicts after that step. On disagreement
// (a block slipped, someone moved one) it stops the program with `exec.fault` and keeps
// what it saw, so the pipeline can replan from the observed state.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exec/simulated_executor.h"
#include "pddl/ast.h"
#include "pipeline/scene_perception.h"
#include "script/robot_backend.h"

namespace nesy::pipeline {

inline constexpr const char* kExecFault = "exec.fault";
// Perceived atoms at least this confident can stop execution (top faces score ~0.9 and up).
inline constexpr double kConfident = 0.8;

// What the cell looked like when it stopped agreeing with the plan.
struct Deviation {
  int step = 0;                            // plan steps done (1-based count of picks and places)
  std::vector<std::string> disagreements;  // "expected (on-table red t1), perceived (on-table red t3)"
  ScenePerception seen;
};

class WatchedExecution final : public script::RobotBackend {
 public:
  // Called after each pick or place with the number of steps done and the cell as it is;
  // it may change the world (a test moving a block) and return true to say it did.
  using Disturbance = std::function<bool(int step, world::World& world)>;
  // kind: "primitive", "perception", "fault", "note"; `step`: plan steps done so far.
  using Log = std::function<void(const std::string& kind, int step, const std::string& text)>;

  // `predicted[k]` is the state after k + 1 plan steps (script::apply_plan's atoms).
  WatchedExecution(exec::SimulatedExecutor& executor, std::vector<std::vector<pddl::Atom>> predicted,
                   const CameraSettings& camera, bool look, const std::atomic<bool>* cancel, Disturbance disturbance,
                   Log log);

  script::Detection detect_object(const std::string& label) override;
  world::Pose get_grasp_pose(const std::string& label, const script::Detection& bbox) override;
  void pick_up_object(const world::Pose& pose, const std::string& arm) override;
  void place_object(const world::Pose& pose, const std::string& arm) override;
  void at_line(int line) override { executor_.at_line(line); }

  [[nodiscard]] int steps_done() const { return steps_; }
  [[nodiscard]] const std::optional<Deviation>& deviation() const { return deviation_; }

 private:
  void check_cancel() const;
  void after_step();

  exec::SimulatedExecutor& executor_;
  std::vector<std::vector<pddl::Atom>> predicted_;
  CameraSettings camera_;
  bool look_;
  const std::atomic<bool>* cancel_;
  Disturbance disturbance_;
  Log log_;
  int steps_ = 0;
  std::optional<Deviation> deviation_;
};

// The states a plan predicts after each of its steps; empty with `error` set when a step
// does not apply.
[[nodiscard]] std::vector<std::vector<pddl::Atom>> predicted_states(const pddl::Domain& domain,
                                                                    const std::vector<pddl::Atom>& init,
                                                                    const pddl::Plan& plan, std::string& error);

}  // namespace nesy::pipeline
