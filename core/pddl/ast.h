#pragma once

// The PDDL abstract syntax tree: what a domain, a problem and a plan say, with the source
// range of every node. Names are stored lower-cased (PDDL is case-insensitive).
//
// Positions are metadata, not content: `Origin` compares equal to every other Origin, so
// two trees parsed from differently formatted texts compare equal. That is what the
// writer's round trip `parse(write(ast)) == ast` relies on.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pddl/source_range.h"

namespace nesy::pddl {

struct Origin {
  SourceRange range;
  friend bool operator==(const Origin&, const Origin&) { return true; }
};

// A declared name with its type. `types` has one entry, or several for `(either a b)`.
// Untyped declarations get the implicit type "object".
struct TypedName {
  std::string name;
  std::vector<std::string> types;
  Origin origin;       // the name
  Origin type_origin;  // the type after '-' (invalid when implicit)
  friend bool operator==(const TypedName&, const TypedName&) = default;
};

// An argument of an atom: a variable (`?x`, stored with the '?') or an object/constant.
struct Term {
  std::string name;
  bool is_variable = false;
  Origin origin;
  friend bool operator==(const Term&, const Term&) = default;
};

struct Atom {
  std::string predicate;
  std::vector<Term> args;
  Origin origin;
  friend bool operator==(const Atom&, const Atom&) = default;
};

// A precondition or goal. Only the fragment we support is representable: conjunctions of
// atoms, negated atoms and equalities; the parser refuses the rest with a diagnostic.
struct Condition {
  enum class Kind { And, Atom, Not, Equal };
  Kind kind = Kind::And;
  std::vector<Condition> children;  // And: the conjuncts; Not: exactly one (Atom or Equal)
  Atom atom;                        // Atom; Equal uses args[0] and args[1] with predicate "="
  Origin origin;
  friend bool operator==(const Condition&, const Condition&) = default;
};

// A numeric function application, e.g. `(total-cost)` or `(road-length ?from ?to)`.
struct FunctionTerm {
  std::string function;
  std::vector<Term> args;
  Origin origin;
  friend bool operator==(const FunctionTerm&, const FunctionTerm&) = default;
};

// `(increase (total-cost) AMOUNT)` where AMOUNT is a number or a function term.
struct CostIncrease {
  FunctionTerm target;
  std::optional<std::int64_t> constant;
  std::optional<FunctionTerm> function;
  Origin origin;
  friend bool operator==(const CostIncrease&, const CostIncrease&) = default;
};

struct Literal {
  Atom atom;
  bool negated = false;
  Origin origin;
  friend bool operator==(const Literal&, const Literal&) = default;
};

struct Effect {
  std::vector<Literal> literals;
  std::vector<CostIncrease> increases;
  Origin origin;
  friend bool operator==(const Effect&, const Effect&) = default;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
  Origin origin;
  friend bool operator==(const PredicateDecl&, const PredicateDecl&) = default;
};

struct FunctionDecl {
  std::string name;
  std::vector<TypedName> params;
  Origin origin;
  friend bool operator==(const FunctionDecl&, const FunctionDecl&) = default;
};

struct Action {
  std::string name;
  std::vector<TypedName> params;
  Condition precondition;  // an empty And when absent
  Effect effect;
  Origin origin;
  friend bool operator==(const Action&, const Action&) = default;
};

struct Requirement {
  std::string name;  // with the leading ':'
  Origin origin;
  friend bool operator==(const Requirement&, const Requirement&) = default;
};

struct Domain {
  std::string name;
  Origin name_origin;
  std::vector<Requirement> requirements;
  std::vector<TypedName> types;  // each type with its parent(s); "object" when none given
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<Action> actions;
  Origin origin;
  friend bool operator==(const Domain&, const Domain&) = default;

  [[nodiscard]] bool has_requirement(std::string_view requirement) const;
};

// `(= (f args) N)` in :init.
struct FunctionValue {
  FunctionTerm term;
  std::int64_t value = 0;
  Origin origin;
  friend bool operator==(const FunctionValue&, const FunctionValue&) = default;
};

struct Problem {
  std::string name;
  Origin name_origin;
  std::string domain_name;
  Origin domain_name_origin;
  std::vector<Requirement> requirements;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<FunctionValue> init_values;
  Condition goal;
  bool minimize_total_cost = false;  // (:metric minimize (total-cost))
  Origin origin;
  friend bool operator==(const Problem&, const Problem&) = default;
};

struct PlanStep {
  std::string action;
  std::vector<std::string> args;
  Origin origin;
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

struct Plan {
  std::vector<PlanStep> steps;
  std::optional<std::int64_t> declared_cost;  // from a "; cost = N" comment
  friend bool operator==(const Plan&, const Plan&) = default;
};

}  // namespace nesy::pddl
