#pragma once

// One call that does what `nesyplan check` and the GUI's live check do: parse the domain
// (and problem), and check them when they parsed cleanly. Semantic checks are skipped
// after syntax errors so the LLM is not sent a cascade of follow-on errors.

#include <optional>

#include "pddl/ast.h"
#include "pddl/diagnostic.h"
#include "pddl/source_text.h"

namespace nesy::pddl {

struct Analysis {
  std::optional<Domain> domain;
  std::optional<Problem> problem;
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return domain && !diagnostics.has_errors(); }
};

[[nodiscard]] Analysis analyze(const SourceText& domain, const SourceText* problem = nullptr);

}  // namespace nesy::pddl
