#pragma once

// The states a plan predicts: its steps applied, STRIPS-style, to a list of :init atoms
// with the domain's action schemas. The effect check compares a program's end state with
// the last of them.

#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"

namespace nesy::script {

struct PlanStates {
  std::optional<std::vector<pddl::Atom>> final_state;  // sorted by text
  std::string error;  // "step 3 (stack red green): precondition (clear green) is false"
  [[nodiscard]] bool ok() const { return final_state.has_value(); }
};

[[nodiscard]] PlanStates apply_plan(const pddl::Domain& domain, const std::vector<pddl::Atom>& init,
                                    const pddl::Plan& plan);

// "(on a b)"
[[nodiscard]] std::string atom_text(const pddl::Atom& atom);

}  // namespace nesy::script
