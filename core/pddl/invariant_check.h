#pragma once

// A problem against its domain's state invariants (pddl/invariants.h): an initial state
// that puts a block in two places, a block that is nowhere, a goal that asks for a block
// on two things. Each is a `pddl.check.invariant` error located at the atoms (or the
// object) involved — the most common semantic slip of an LLM writing a problem.

#include <absl/container/inlined_vector.h>

#include <cstdint>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "pddl/diagnostic.h"
#include "pddl/domain_index.h"
#include "pddl/invariants.h"
#include "pddl/object_index.h"

namespace nesy::pddl {

// An atom whose predicate and arguments the checker has already resolved to ids: the
// invariants group 10^5 of them (a 5 MB problem) without looking up a name again.
struct ResolvedAtom {
  const Atom* atom = nullptr;
  std::uint32_t predicate = 0;  // DomainIndex::PredicateInfo::id
  absl::InlinedVector<ObjectIndex::Id, 3> args;
};

// Expects atoms whose names, arities and types check clean.
void check_invariants(const DomainIndex& domain, const ObjectIndex& objects, const Problem& problem,
                      const std::vector<Invariant>& invariants, const std::vector<ResolvedAtom>& init,
                      const std::vector<ResolvedAtom>& goal, const std::string& file, Diagnostics& diagnostics);

}  // namespace nesy::pddl
