#pragma once

// The goal in the words an operator types: several phrasings per goal, the first the
// canonical one. Short, lower-case, no trailing full stop, as typed into the goal field.

#include <string>
#include <vector>

#include "world/goal.h"
#include "world/world.h"

namespace nesy::world {

// How a block is named in prose: "red" for a colour block, "X" for a letter block.
[[nodiscard]] std::string spoken_name(const World& world, const std::string& block);

// Phrasings of `goal` for a task of `kind`: pick-and-place (one block into the basket),
// stack (placements bottom to top, the first on a section), rearrange (letter blocks onto
// colour blocks or sections). Deterministic: no randomness, so a scenario's seed alone
// fixes its text.
[[nodiscard]] std::vector<std::string> phrase_goal(const World& world, TaskKind kind, const StructuredGoal& goal);

}  // namespace nesy::world
