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

bool same_atom(const Atom& a, const Atom& b) {
  return a.predicate == b.predicate && std::equal(a.args.begin(), a.args.end(), b.args.begin(), b.args.end(),
                                                  [](const Term& x, const Term& y) { return x.name == y.name; });
}

// The invariant's part for each predicate id (nullptr where the predicate is not in it).
std::vector<const InvariantPart*> parts_by_predicate(const DomainIndex& index, const Invariant& inv) {
  std::vector<const InvariantPart*> out(index.domain().predicates.size(), nullptr);
  for (const InvariantPart& p : inv.parts) out[index.predicate_info(p.predicate)->id] = &p;
  return out;
}

// The first atom seen of each group. Invariants over zero or one parameter (all of the
// paper's domain) use a slot per object; more parameters, a hash map.
class FirstAtoms {
 public:
  FirstAtoms(const Invariant& inv, std::size_t objects) : parameters_(inv.parameters) {
    if (parameters_ <= 1) dense_.assign(parameters_ == 0 ? 1 : objects, nullptr);
  }
  // The earlier atom of `a`'s group, or nullptr (then `a` is recorded as the first).
  const Atom* record(const InvariantPart& part, const ResolvedAtom& a) {
    if (parameters_ <= 1) {
      const Atom*& slot = dense_[parameters_ == 0 ? 0 : a.args[part.order[0]]];
      if (slot != nullptr) return slot;
      slot = a.atom;
      return nullptr;
    }
    absl::InlinedVector<ObjectIndex::Id, 2> key;
    for (std::size_t o : part.order) key.push_back(a.args[o]);
    const auto [it, inserted] = sparse_.emplace(std::move(key), a.atom);
    return inserted ? nullptr : it->second;
  }
  [[nodiscard]] bool seen(ObjectIndex::Id id) const { return dense_[parameters_ == 0 ? 0 : id] != nullptr; }

 private:
  std::size_t parameters_;
  std::vector<const Atom*> dense_;
  absl::flat_hash_map<absl::InlinedVector<ObjectIndex::Id, 2>, const Atom*> sparse_;
};

// Reports every atom that shares a group with an earlier one; returns the groups seen.
FirstAtoms check_at_most_one(const Invariant& inv, const std::vector<const InvariantPart*>& parts,
                             const std::vector<ResolvedAtom>& atoms, std::size_t objects, bool goal,
                             const std::string& file, Diagnostics& diags) {
  FirstAtoms first(inv, objects);
  for (const ResolvedAtom& r : atoms) {
    const InvariantPart* part = parts[r.predicate];
    if (part == nullptr) continue;
    const Atom* other = first.record(*part, r);
    if (other == nullptr || same_atom(*other, *r.atom)) continue;  // a repeated fact is warned about elsewhere
    const Atom* a = r.atom;
    const std::string group = group_text(inv, invariant_arguments(*part, *a));
    Diagnostic* d = goal ? diags.error("pddl.check.invariant", file, a->origin.range,
                                       "the goal asks for both " + to_pddl(*other) + " and " + to_pddl(*a) +
                                           ", but the domain's actions never let more than one of " + group + " hold",
                                       "keep the one that is meant")
                         : diags.error("pddl.check.invariant", file, a->origin.range,
                                       to_pddl(*a) + " contradicts " + to_pddl(*other) +
                                           ": the domain's actions keep at most one of " + group + " true",
                                       "keep the one that is true in the scene");
    if (d != nullptr) d->notes.push_back({file, other->origin.range, "the other one is here"});
  }
  return first;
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
                     const FirstAtoms& init, const std::string& file, Diagnostics& diags) {
  if (!inv.exactly_one || inv.parameters > 1) return;
  if (inv.parameters == 0) {
    if (!init.seen(0)) {
      diags.error(
          "pddl.check.invariant", file, problem.origin.range,
          "none of " + group_text(inv, {}) + " holds in ':init', but the domain's actions keep exactly one true",
          "add the one that is true in the scene");
    }
    return;
  }
  for (ObjectIndex::Id id : candidates(index, objects, inv)) {
    if (init.seen(id)) continue;
    const TypedName& object = objects.declaration(id);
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
                      const std::vector<Invariant>& invariants, const std::vector<ResolvedAtom>& init,
                      const std::vector<ResolvedAtom>& goal, const std::string& file, Diagnostics& diags) {
  for (const Invariant& inv : invariants) {
    if (!describes_objects(inv)) continue;
    const auto parts = parts_by_predicate(domain, inv);
    const FirstAtoms in_init = check_at_most_one(inv, parts, init, objects.size(), false, file, diags);
    check_not_empty(domain, objects, problem, inv, in_init, file, diags);
    (void)check_at_most_one(inv, parts, goal, objects.size(), true, file, diags);
  }
}

}  // namespace nesy::pddl
