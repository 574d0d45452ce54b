#pragma once

// The cell- and plan-dependent values of the prompt templates (docs/llm-prompts.md), in
// one wording, so that every caller fills {{sections}}, {{section_poses}}, {{arms}} and
// {{plan}} alike.

#include <string>

#include "pddl/ast.h"
#include "world/cell.h"

namespace nesy::llm {

// "t1 (back left), t2 (back centre), …, t6 (front right)"
[[nodiscard]] std::string sections_value(const world::Cell& cell);
// One line per section and the basket: "t1 (back left): -0.400, -0.300, 0.790, 0.5, -0.5, -0.5, -0.5"
[[nodiscard]] std::string section_poses_value(const world::Cell& cell);
// "left (base at -0.513, 0.175), right (base at -0.513, -1.225)"
[[nodiscard]] std::string arms_value(const world::Cell& cell);
// One step per line: "(unstack blue red)"
[[nodiscard]] std::string plan_value(const pddl::Plan& plan);

}  // namespace nesy::llm
