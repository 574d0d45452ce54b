#pragma once

// A problem against its domain's state invariants (pddl/invariants.h): an initial state
// that puts a block in two places, a block that is nowhere, a goal that asks for a block
// on two things. Each is a `pddl.check.invariant` error located at the atoms (or the
// object) involved — the most common semantic slip of an LLM writing a problem.

#include <string>
#include <vector>

#include "pddl/ast.h"
#include "pddl/diagnostic.h"
#include "pddl/domain_index.h"
#include "pddl/invariants.h"
#include "pddl/object_index.h"

namespace nesy::pddl {

// Expects a problem whose names, arities and types check clean.
void check_invariants(const DomainIndex& domain, const ObjectIndex& objects, const Problem& problem,
                      const std::vector<Invariant>& invariants, const std::string& file, Diagnostics& diagnostics);

}  // namespace nesy::pddl
