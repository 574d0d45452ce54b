#pragma once

// The simulated LLM's robot programs: each plan step becomes the rw primitives of the
// translation template (resources/prompts/translate.txt), one pick and one place per move,
// with the arm nearer to the block; one program fault put in where asked.

#include <optional>
#include <string>

#include "llm/fault.h"
#include "llm/sim_problem.h"
#include "pddl/ast.h"
#include "world/seeded_random.h"
#include "world/world.h"

namespace nesy::llm {

struct SimulatedProgram {
  std::optional<SimulatedText> program;
  std::string error;  // when there is no program: a step the simulator cannot translate
};

// `fault` must be a program-stage kind.
[[nodiscard]] SimulatedProgram simulated_program(const world::World& world, const pddl::Plan& plan,
                                                 std::optional<FaultKind> fault, world::SeededRandom& random);

}  // namespace nesy::llm
