#pragma once

// From a sequential plan to work for two arms: the partial order of its steps (which step
// must stay before which) and a schedule of the steps onto two lanes that respects it.
//
// A single-arm domain orders every step through the arm's own facts (arm-empty,
// holding): each step needs or changes them. Those facts are per arm, so they are left
// out of the ordering; instead, each grasp is kept with its release as one "move" (the
// step that makes (holding x) true and the one that ends it), a move runs on one lane,
// and each lane runs its moves one after another — which is exactly one arm's life.

#include <array>
#include <string>
#include <vector>

#include "planner/task.h"

namespace nesy::planner {

struct DeorderOptions {
  // Predicates whose facts belong to one arm (matched by the fact's predicate name).
  std::vector<std::string> arm_predicates = {"arm-empty", "handempty", "holding"};
};

struct ScheduledStep {
  std::size_t step = 0;  // index into the plan
  int start = 0;         // in step slots: every step takes one slot
  int end = 0;
};

struct TwoArmSchedule {
  // Transitively reduced "must come before" edges between plan steps (arm facts ignored).
  std::vector<std::pair<std::size_t, std::size_t>> order;
  // Moves: groups of steps that stay together on one arm (a grasp and its release).
  std::vector<std::vector<std::size_t>> moves;
  std::array<std::vector<ScheduledStep>, 2> lanes;  // lane 0: left arm, lane 1: right arm
  int makespan = 0;                                 // slots until both lanes are done
};

[[nodiscard]] TwoArmSchedule schedule_two_arms(const Task& task, const std::vector<OperatorId>& plan,
                                               const DeorderOptions& options = {});

}  // namespace nesy::planner
