#pragma once

// The simulated LLM's scene description: what a careful model would say looking at the
// camera image, written from the ground-truth world.

#include <string>

#include "world/world.h"

namespace nesy::llm {

// One line per block, bottom of each stack first, sections in cell order; then the empty
// sections and the basket. "- The red block is on the green block."
[[nodiscard]] std::string describe_scene(const world::World& world);

}  // namespace nesy::llm
