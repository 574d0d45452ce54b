#pragma once

// How the pipeline runs: the replanning policy's limits, the planner, the checks, the
// camera and the executor. Everything here may be saved with a session (no secrets).

#include <map>
#include <optional>
#include <string>

#include "exec/simulated_executor.h"
#include "exec/ur_dispatcher.h"
#include "pipeline/scene_perception.h"
#include "planner/planner_registry.h"
#include "session/replan_limits.h"

namespace nesy::pipeline {

struct PipelineSettings {
  session::ReplanLimits replanning;
  std::string planner = "astar";
  planner::PlannerOptions planner_options{{"heuristic", "lmcut"}};
  double planner_time_limit = 60;
  double planner_memory_mb = 2048;
  bool perception_check = true;   // :init against the atoms the camera supports
  bool goal_check = true;         // :goal against the scene catalogue's task, when the goal is one
  bool closed_loop = true;        // look after every primitive while executing
  int max_execution_replans = 4;  // replans from an observed state during one execution
  CameraSettings camera;
  exec::ExecutorSettings executor;
  // The real cell: each arm's UR controller (arm id → endpoint). Set, Dispatch sends the
  // approved dry run's trajectories there (exec::UrDispatcher); unset, it runs on the
  // simulated cell.
  struct UrCell {
    std::map<std::string, exec::UrEndpoint> arms;
    exec::UrDispatchSettings dispatch;
  };
  std::optional<UrCell> ur_cell;
  double llm_timeout_seconds = 120;
  int llm_max_tokens = 2048;
  // A reply cut at the token limit is asked again with twice the limit, up to this; cut at
  // the ceiling, the loop ends with llm.truncated and tells the operator.
  int llm_max_tokens_ceiling = 16384;
};

}  // namespace nesy::pipeline
