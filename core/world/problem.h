#pragma once

// The PDDL problem of a world state and a structured goal: what a perfect LLM would write
// for the formulate stage, and the expected answer that benchmarks compare against.

#include <string>

#include "pddl/ast.h"
#include "world/goal.h"
#include "world/world.h"

namespace nesy::world {

struct ProblemOptions {
  std::string name = "task";
  std::string domain_name = "blocksworld";
};

// Objects: the blocks (type block), then t1 … t6 and the basket (type table); :init from
// to_atoms; :goal from goal_condition. Expects a consistent world and goal.
[[nodiscard]] pddl::Problem make_problem(const World& world, const StructuredGoal& goal,
                                         const ProblemOptions& options = {});
// make_problem through core/pddl's writer (which reads back to the same tree).
[[nodiscard]] std::string problem_pddl(const World& world, const StructuredGoal& goal,
                                       const ProblemOptions& options = {});

}  // namespace nesy::world
