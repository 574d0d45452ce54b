#pragma once

// Seeded problems for the paper's three benchmark domains (30 per domain in the paper):
// an initial arrangement on the default cell, the structured goal, the goal in several
// phrasings and the PDDL a correct formulation must contain. The same (kind, seed) gives
// the same scenario on every platform (world/seeded_random.h).

#include <cstdint>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "world/goal.h"
#include "world/scene_file.h"

namespace nesy::world {

struct ScenarioOptions {
  int min_blocks = 3;  // pick-and-place and stack; rearrange always has 3 colour + 3 letter blocks
  int max_blocks = 5;
  int max_initial_height = 3;  // towers in the initial arrangement
};

struct Scenario {
  Scene scene;                            // the world and its one task
  std::vector<pddl::Atom> expected_goal;  // goal_atoms(task().goal)
  std::string problem_pddl;               // problem_pddl(world, goal): checks clean, solvable
  [[nodiscard]] const Task& task() const { return scene.tasks.front(); }
};

// Pick-and-place: one block (possibly under others) into the basket. Stack: all blocks in
// a random order as one tower on a random section. Rearrange: colour blocks red, green,
// blue on t4 t5 t6 in a random order with letter blocks X Y Z on them; the goal moves the
// letters to another assignment, one of them sometimes onto a free section.
[[nodiscard]] Scenario generate_scenario(TaskKind kind, std::uint64_t seed, const ScenarioOptions& options = {});

}  // namespace nesy::world
