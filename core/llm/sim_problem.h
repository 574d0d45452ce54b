#pragma once

// The simulated LLM's problem files: exactly what world::make_problem writes for the world
// and goal, with one fault put in where asked (llm/fault.h).

#include <optional>
#include <string>

#include "llm/fault.h"
#include "world/goal.h"
#include "world/problem.h"
#include "world/seeded_random.h"
#include "world/world.h"

namespace nesy::llm {

struct SimulatedText {
  std::string text;
  std::optional<FaultKind> fault;  // the fault in `text`; nullopt when none could be put in
};

// `fault` must be a problem-stage kind. A kind that does not apply (a swap with one block)
// leaves the text clean and says so.
[[nodiscard]] SimulatedText simulated_problem(const world::World& world, const world::StructuredGoal& goal,
                                              const world::ProblemOptions& options, std::optional<FaultKind> fault,
                                              world::SeededRandom& random);

}  // namespace nesy::llm
