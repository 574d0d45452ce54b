#pragma once

// The deterministic plan → program translator (docs/pipeline.md stage 6): the program the
// LLM should have written, in the style of the paper's Fig. 5 and 7, with the same rw API.
// Each pick is detect_object + get_grasp_pose + pick_up_object (a fresh detection, since
// blocks move); each place copies the target section's predefined pose and raises it by
// the height of the stack there, computed from the blocks' sizes. Used for "symbolic
// translation", as the fallback after the LLM's attempts, and as the effect check's
// reference.

#include <string>

#include "pddl/ast.h"
#include "world/world.h"

namespace nesy::script {

struct Translation {
  std::string program;  // empty on error
  std::string error;    // "step 2 (stack red green): 'red' is not held"
  [[nodiscard]] bool ok() const { return error.empty(); }
};

// For plans of the blocks-world domain (pickup, putdown, stack, unstack) from `initial`.
[[nodiscard]] Translation translate_plan(const world::World& initial, const pddl::Plan& plan);

}  // namespace nesy::script
