#pragma once

// What the pipeline hands the simulated backend beside the prompt (chat.h's Request::
// simulation). The simulator answers from this ground truth and never reads the prompt's
// prose: it is a stand-in that injects known faults, not a language model. Real backends
// ignore it; it never reaches a wire, a cassette or a session file.

#include <string>
#include <vector>

#include "pddl/ast.h"
#include "world/goal.h"
#include "world/world.h"

namespace nesy::llm {

struct SimulationContext {
  // The cell as it really is (describe, formulate, fix-problem, translate).
  world::World world;
  // What the simulator understands: the scene's or the generated scenario's tasks, each
  // with its phrasings and structured goal.
  std::vector<world::Task> tasks;
  // The operator's goal as typed (formulate, fix-problem); matched against the phrasings.
  std::string goal_text;
  std::string domain_name = "blocksworld";
  std::string problem_name = "task";
  // The plan to translate (translate, fix-program).
  pddl::Plan plan;
  // fix-problem, fix-program: Response::injected_fault of the answer being fixed ("" when
  // the simulator did not break it, e.g. after an operator's edit).
  std::string previous_fault;
};

}  // namespace nesy::llm
