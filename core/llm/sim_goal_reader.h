#pragma once

// The simulated LLM's reading of the operator's goal (docs/llm-simulator.md, "The goal
// language"). A goal is parsed against the scene's world — its blocks' colours and letters,
// the sections' names and real positions, the basket — into a structured goal for the
// three task families: a block into the basket, a tower bottom to top, letter blocks onto
// colour blocks or sections. There is no list of sentences: any wording made of the words
// it reads, in the constructions it reads, gives the goal those words describe. What it
// cannot read it says, naming the words, rather than guess: a wrong goal planned and
// executed is worse than a refusal.
//
// It lives with the simulator because it stands in for a model's understanding; a real
// model reads the goal itself.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/goal.h"
#include "world/world.h"

namespace nesy::llm {

struct GoalReading {
  std::optional<world::StructuredGoal> goal;
  // When there is no goal: one line saying which part it could not read, e.g. "'purple'
  // is not a block in this scene (its blocks: red, green and blue)".
  std::string problem;
  // Slips read through (llm/sim_goal_typos.h), for the reply to say: "'gren' as 'green'".
  std::vector<std::string> corrections;
  [[nodiscard]] bool ok() const { return goal.has_value(); }
};

// The goal's placements come in a fixed order: a block's support before the block (a
// tower bottom to top), otherwise in the order the text names them, and for an order
// along the table from left to right. Every reading passes world::check_goal; a goal it
// refuses (a block placed twice, on itself) is a problem, not a reading.
[[nodiscard]] GoalReading read_goal(const world::World& world, std::string_view text);

}  // namespace nesy::llm
