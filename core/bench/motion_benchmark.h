#pragma once

// The motion benchmark of issue 6 (`nesyplan bench motion`): seeded problems of a domain,
// each solved by the symbolic planner, translated deterministically into a robot program
// and executed in the simulated executor, which plans every pick and place with real
// motions. Reports how many picks and places were planned, why the others failed, their
// planning times, path lengths, the re-check of every returned path at a fine spacing, and
// whether each execution ended in the plan's final state and its goal.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "exec/simulated_executor.h"
#include "pddl/ast.h"
#include "robot/robot_model.h"
#include "world/goal.h"
#include "world/scenario.h"

namespace nesy::exec {

struct MotionBenchmarkOptions {
  world::TaskKind kind = world::TaskKind::Stack;
  int problems = 30;
  std::uint64_t seed = 1;  // problem i uses seed + i
  world::ScenarioOptions scenario;
  ExecutorSettings executor = [] {
    ExecutorSettings s;
    s.verify_step = 0.001;  // every returned path re-checked at 1 mm
    return s;
  }();
};

struct MotionBenchmarkProblem {
  std::uint64_t seed = 0;
  std::size_t blocks = 0;
  std::size_t plan_steps = 0;  // picks and places the plan asks for
  std::size_t planned = 0;     // those the executor planned and ran
  std::size_t hand_overs = 0;
  bool goal_reached = false;       // every goal atom holds in the executed world
  bool final_state_exact = false;  // the executed world's atoms = the plan's predicted final state
  std::string failure;             // the program's error, if it stopped
};

struct MotionBenchmarkResult {
  std::size_t segments = 0;  // picks and places asked for
  std::size_t planned = 0;
  std::map<std::string, std::size_t> failures;  // by code
  std::vector<double> planning_ms;              // per planned pick or place
  double median_ms = 0, p95_ms = 0, max_ms = 0;
  double mean_joint_path_rad = 0;  // per pick or place: every joint motion it made
  double mean_tcp_path_m = 0;      // the same, as tool-centre-point travel
  std::size_t motions = 0;         // transits, approaches and retreats
  std::size_t direct_transits = 0, sampled_transits = 0;
  std::size_t verified = 0, verification_failures = 0;
  std::size_t hand_overs = 0;
  std::size_t goals_reached = 0, final_states_exact = 0;
  double simulated_seconds = 0;  // the executed programs' trajectory time, summed
  std::vector<MotionBenchmarkProblem> problems;
};

// `domain` is resources/domains/blocksworld.pddl. Throws std::runtime_error when a generated
// problem does not solve (a generator or planner bug, not a motion result).
MotionBenchmarkResult run_motion_benchmark(const robot::RobotModel& model, const pddl::Domain& domain,
                                           const MotionBenchmarkOptions& options);

}  // namespace nesy::exec
