#include "pddl/invariant_check.h"

#include <absl/container/flat_hash_map.h>

#include <algorithm>

#include "pddl/writer.h"

namespace nesy::pddl {
namespace {

// "(on red *) (on-table red *) (holding red)": the group of one invariant for `args`.
std::string group_text(const Invariant& inv, const std::vector<std::string>& args) {
  std::string out;
  for (const InvariantPart& p : inv.parts) {
    if (!out.empty()) out += ", ";
    out += "(" + p.predicate;
    const std::size_t arity = p.order.size() + (p.counted ? 1 : 0);
    for (std::size_t pos = 0; pos < arity; ++pos) {
      const auto it = std::find(p.order.begin(), p.order.end(), pos);
      out += it == p.order.end() ? " *" : " " + args[static_cast<std::size_t>(it - p.order.begin())];
    }
    out += ")";
  }
  return out;
}

void positive_goals(const Condition& c, bool negated, std::vector<const Atom*>& out) {
  if (c.kind == Condition::Kind::And) {
    for (const Condition& child : c.children) positive_goals(child, negated, out);
  } else if (c.kind == Condition::Kind::Not) {
    positive_goals(c.children.at(0), !negated, out);
  } else if (c.kind == Condition::Kind::Atom && !negated) {
    out.push_back(&c.atom);
  }
}

bool same_atom(const Atom& a, const Atom& b) {
  return a.predicate == b.predicate && std::equal(a.args.begin(), a.args.end(), b.args.begin(), b.args.end(),
                                                  [](const Term& x, const Term& y) { return x.name == y.name; });
}

// Reports every atom that shares a group with an earlier one.
void check_at_most_one(const Invariant& inv, const std::vector<const Atom*>& atoms, bool goal, const std::string& file,
                       Diagnostics& diags) {
  absl::flat_hash_map<std::vector<std::string>, const Atom*> first;
  for (const Atom* a : atoms) {
    const InvariantPart* part = inv.part(a->predicate);
    if (part == nullptr) continue;
    auto args = invariant_arguments(*part, *a);
    const auto [it, inserted] = first.emplace(args, a);
    if (inserted || same_atom(*it->second, *a)) continue;  // a repeated fact is warned about elsewhere
    const std::string group = group_text(inv, args);
    Diagnostic* d = goal ? diags.error("pddl.check.invariant", file, a->origin.range,
                                       "the goal asks for both " + to_pddl(*it->second) + " and " + to_pddl(*a) +
                                           ", but the domain's actions never let more than one of " + group + " hold",
                                       "keep the one that is meant")
                         : diags.error("pddl.check.invariant", file, a->origin.range,
                                       to_pddl(*a) + " contradicts " + to_pddl(*it->second) +
                                           ": the domain's actions keep at most one of " + group + " true",
                                       "keep the one that is true in the scene");
    if (d != nullptr) d->notes.push_back({file, it->second->origin.range, "the other one is here"});
  }
}

// The objects invariant parameter 0 ranges over: those every part accepts there, when
// every part declares a type for it. Untyped domains (IPC blocks) name types with static
// predicates instead, which says nothing here, so they are not checked.
std::vector<ObjectIndex::Id> candidates(const DomainIndex& index, const ObjectIndex& objects, const Invariant& inv) {
  std::vector<std::vector<DomainIndex::TypeId>> wanted;
  for (const InvariantPart& p : inv.parts) {
    const PredicateDecl* decl = index.predicate(p.predicate);
    const TypedName& param = decl->params.at(p.order.at(0));
    if (param.types.empty() || (param.types.size() == 1 && param.types.front() == "object")) return {};
    wanted.push_back(index.types(param.types));
  }
  std::vector<ObjectIndex::Id> out;
  for (ObjectIndex::Id id = 0; id < objects.size(); ++id) {
    const bool fits = std::all_of(wanted.begin(), wanted.end(),
                                  [&](const auto& want) { return index.compatible(objects.types(id), want); });
    if (fits) out.push_back(id);
  }
  return out;
}

// Exactly-one groups that :init leaves empty: a block that is nowhere, an arm that is
// neither empty nor holding. Checked for invariants over zero or one parameter.
void check_not_empty(const DomainIndex& index, const ObjectIndex& objects, const Problem& problem, const Invariant& inv,
                     const std::string& file, Diagnostics& diags) {
  if (!inv.exactly_one || inv.parameters > 1) return;
  absl::flat_hash_map<std::vector<std::string>, int> count;
  for (const Atom& a : problem.init) {
    if (const InvariantPart* part = inv.part(a.predicate)) ++count[invariant_arguments(*part, a)];
  }
  if (inv.parameters == 0) {
    if (count.empty()) {
      diags.error(
          "pddl.check.invariant", file, problem.origin.range,
          "none of " + group_text(inv, {}) + " holds in ':init', but the domain's actions keep exactly one true",
          "add the one that is true in the scene");
    }
    return;
  }
  for (ObjectIndex::Id id : candidates(index, objects, inv)) {
    const TypedName& object = objects.declaration(id);
    if (count.contains(std::vector<std::string>{object.name})) continue;
    diags.error("pddl.check.invariant", file, object.origin.range,
                "none of " + group_text(inv, {object.name}) +
                    " holds in ':init', but the domain's actions keep exactly one of them true",
                "add the one that is true in the scene");
  }
}

// Some invariants are conservation laws rather than properties meant to hold: in the
// paper's domain {(clear *) (clear-table *)} — "at most one free surface in the whole
// cell" — is preserved by every action, yet every real problem starts with several. An
// invariant over no parameters is held to be meant only when it contains a flag (a
// nullary predicate, like `arm-empty` beside `(holding *)`); invariants over objects are
// always meant ("each block in one place", "each section holds one stack base").
bool describes_objects(const Invariant& inv) {
  if (inv.parameters > 0) return true;
  return std::any_of(inv.parts.begin(), inv.parts.end(),
                     [](const InvariantPart& p) { return p.order.empty() && !p.counted; });
}

}  // namespace

void check_invariants(const DomainIndex& domain, const ObjectIndex& objects, const Problem& problem,
                      const std::vector<Invariant>& invariants, const std::string& file, Diagnostics& diags) {
  std::vector<const Atom*> init;
  init.reserve(problem.init.size());
  for (const Atom& a : problem.init) init.push_back(&a);
  std::vector<const Atom*> goal;
  positive_goals(problem.goal, false, goal);
  for (const Invariant& inv : invariants) {
    if (!describes_objects(inv)) continue;
    check_at_most_one(inv, init, false, file, diags);
    check_not_empty(domain, objects, problem, inv, file, diags);
    check_at_most_one(inv, goal, true, file, diags);
  }
}

}  // namespace nesy::pddl
