#pragma once

// The canonical PDDL printer. Output is lower-case, indented two spaces per level, one
// declaration or fact per line, and reads back to an equal tree: parse(write(x)) == x.

#include <string>

#include "pddl/ast.h"

namespace nesy::pddl {

[[nodiscard]] std::string write_domain(const Domain& domain);
[[nodiscard]] std::string write_problem(const Problem& problem);
// IPC plan format, with the "; cost = N (unit cost|general cost)" line Fast Downward writes.
[[nodiscard]] std::string write_plan(const Plan& plan, std::int64_t cost, bool unit_cost);

// One-line forms, for messages: "(on a b)", "(and (clear ?x) (not (holding ?x)))".
[[nodiscard]] std::string to_pddl(const Atom& atom);
[[nodiscard]] std::string to_pddl(const Condition& condition);
[[nodiscard]] std::string to_pddl(const Literal& literal);
[[nodiscard]] std::string to_pddl(const PlanStep& step);

}  // namespace nesy::pddl
