#pragma once

// State invariants of a domain, found from its actions alone: sets of predicates of which,
// for each value of the invariant's parameters, at most one atom is true in every state
// reachable from an initial state where at most one is. "Each block is in one place" is
// {(on ?v *) (on-table ?v *) (holding ?v)}: for every block ?v, at most one of its `on`
// atoms (whatever stands in the counted '*' position), its `on-table` atoms and its
// `holding` atom.
//
// The method is Helmert's ("Concise finite-domain representations for PDDL planning
// tasks", AIJ 2009, §5): start from one-predicate candidates, prove each by showing that
// every action that adds an atom of the candidate also deletes one for the same
// parameters, and refine unproven candidates with the predicates the offending action
// deletes. The proofs here are syntactic (atoms compared term by term, with the action's
// inequalities and types), which is exact for the STRIPS domains we plan in.
//
// Used by the checker (an initial state with a block in two places is an error, so is a
// goal that asks for two) and by the planner (compact state encoding, mutexes).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "pddl/domain_index.h"

namespace nesy::pddl {

struct InvariantPart {
  std::string predicate;
  // order[i]: the argument position of the predicate that holds invariant parameter i.
  std::vector<std::size_t> order;
  // The one argument position that is counted over (the '*'), if any.
  std::optional<std::size_t> counted;
  friend bool operator==(const InvariantPart&, const InvariantPart&) = default;
};

struct Invariant {
  std::vector<InvariantPart> parts;  // sorted by predicate; each predicate at most once
  std::size_t parameters = 0;
  // No action removes the last atom of a group without adding another, so a group with
  // exactly one true atom initially has exactly one in every reachable state.
  bool exactly_one = false;

  // "{(on ?0 *) (on-table ?0 *) (holding ?0)}"
  [[nodiscard]] std::string text() const;
  // The part for `predicate`, or nullptr.
  [[nodiscard]] const InvariantPart* part(std::string_view predicate) const;
};

struct InvariantOptions {
  std::size_t max_candidates = 5000;  // candidates examined before giving up on the rest
};

// Expects a domain that checks clean. Deterministic: same domain, same invariants, same order.
[[nodiscard]] std::vector<Invariant> find_invariants(const DomainIndex& domain, const InvariantOptions& options = {});

// The invariant parameters of `atom` under `part` (the atom's arguments at part.order).
[[nodiscard]] std::vector<std::string> invariant_arguments(const InvariantPart& part, const Atom& atom);

}  // namespace nesy::pddl
