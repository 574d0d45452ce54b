#pragma once

// The effect check (docs/pipeline.md stage 8, symbolic part): run the program against the
// symbolic tracker from the scene's world, and compare where it leaves each block with
// the plan's predicted final state. A difference is `code.effect-mismatch`, naming the
// block, where the program left it and the atom the plan expects:
//   program leaves blue on t2; plan expects (on blue green)

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pddl/ast.h"
#include "script/budgets.h"
#include "script/error.h"
#include "world/world.h"

namespace nesy::script {

inline constexpr const char* kEffectMismatchCode = "code.effect-mismatch";

struct EffectCheck {
  std::optional<ScriptError> error;     // the program failed before its end
  std::string plan_error;               // the plan does not apply to the scene's world
  std::vector<std::string> mismatches;  // one per block, in the world's block order
  std::string output;                   // what the program printed
  std::vector<std::string> log;         // the tracker's moves
  [[nodiscard]] bool ok() const { return !error && plan_error.empty() && mismatches.empty(); }
  // "code.effect-mismatch: program leaves ...; plan expects ..." (one line per mismatch).
  [[nodiscard]] std::string mismatch_text() const;
};

[[nodiscard]] EffectCheck check_effect(std::string_view program, const world::World& initial,
                                       const pddl::Domain& domain, const pddl::Plan& plan, const Budgets& budgets = {});

}  // namespace nesy::script
