#include "pddl/invariants.h"

#include <absl/container/flat_hash_set.h>

#include <algorithm>
#include <deque>
#include <map>

namespace nesy::pddl {
namespace {

// An action reduced to what the proofs look at. Terms are compared by name: parameters
// keep their '?', constants are plain names, so the two never collide.
struct ActionFacts {
  const Action* action = nullptr;
  std::vector<const Atom*> pre;  // positive precondition atoms
  std::vector<std::pair<std::string, std::string>> not_equal;
  std::vector<const Atom*> add, del;
  std::map<std::string, std::vector<DomainIndex::TypeId>> parameter_types;
};

void collect(const Condition& c, bool negated, ActionFacts& out) {
  switch (c.kind) {
    case Condition::Kind::And:
      for (const Condition& child : c.children) collect(child, negated, out);
      return;
    case Condition::Kind::Not:
      collect(c.children.at(0), !negated, out);
      return;
    case Condition::Kind::Equal:
      if (negated) out.not_equal.emplace_back(c.atom.args[0].name, c.atom.args[1].name);
      return;
    case Condition::Kind::Atom:
      if (!negated) out.pre.push_back(&c.atom);
      return;
  }
}

ActionFacts action_facts(const DomainIndex& index, const Action& a) {
  ActionFacts f;
  f.action = &a;
  collect(a.precondition, false, f);
  for (const Literal& l : a.effect.literals) (l.negated ? f.del : f.add).push_back(&l.atom);
  for (const TypedName& p : a.params) f.parameter_types[p.name] = index.types(p.types);
  return f;
}

bool same_atom(const Atom& a, const Atom& b) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (a.args[i].name != b.args[i].name) return false;
  }
  return true;
}

bool in_precondition(const ActionFacts& f, const Atom& atom) {
  return std::any_of(f.pre.begin(), f.pre.end(), [&](const Atom* p) { return same_atom(*p, atom); });
}

// The most general way to make pairs of terms equal: union-find over term names, failing
// when two constants, two parameters declared different, or two parameters of disjoint
// types would have to be one object.
class Unifier {
 public:
  Unifier(const DomainIndex& index, const ActionFacts& f) : index_(index), facts_(f) {}

  bool unify(const std::string& a, const std::string& b) {
    const std::string ra = find(a);
    const std::string rb = find(b);
    if (ra == rb) return true;
    if (!is_variable(ra) && !is_variable(rb)) return false;  // two different constants
    // Keep a constant as the representative so substitution grounds what it can.
    if (is_variable(ra)) {
      parent_[ra] = rb;
    } else {
      parent_[rb] = ra;
    }
    return consistent();
  }

  [[nodiscard]] std::string find(const std::string& t) const {
    std::string r = t;
    for (auto it = parent_.find(r); it != parent_.end(); it = parent_.find(r)) r = it->second;
    return r;
  }

  [[nodiscard]] Atom substitute(const Atom& atom) const {
    Atom out = atom;
    for (Term& t : out.args) t.name = find(t.name);
    return out;
  }

 private:
  static bool is_variable(const std::string& t) { return !t.empty() && t.front() == '?'; }

  bool consistent() const {
    for (const auto& [x, y] : facts_.not_equal) {
      if (find(x) == find(y)) return false;
    }
    // Parameters merged into one object must admit a common type.
    std::map<std::string, std::vector<const std::vector<DomainIndex::TypeId>*>> classes;
    for (const auto& [name, types] : facts_.parameter_types) classes[find(name)].push_back(&types);
    for (const auto& [root, members] : classes) {
      for (std::size_t i = 0; i < members.size(); ++i) {
        for (std::size_t j = i + 1; j < members.size(); ++j) {
          if (!index_.compatible(*members[i], *members[j]) && !index_.compatible(*members[j], *members[i])) {
            return false;
          }
        }
      }
    }
    return true;
  }

  const DomainIndex& index_;
  const ActionFacts& facts_;
  std::map<std::string, std::string> parent_;
};

std::string key(const Invariant& inv) {
  std::string k = std::to_string(inv.parameters);
  for (const InvariantPart& p : inv.parts) {
    k += "|" + p.predicate;
    for (std::size_t o : p.order) k += "," + std::to_string(o);
    k += p.counted ? "*" + std::to_string(*p.counted) : "-";
  }
  return k;
}

std::vector<std::string> arguments(const InvariantPart& part, const Atom& atom) {
  std::vector<std::string> out;
  out.reserve(part.order.size());
  for (std::size_t o : part.order) out.push_back(atom.args[o].name);
  return out;
}

// Why a candidate failed: a heavy action kills it; an unbalanced add effect may be
// repaired by adding one of the action's deleted predicates.
struct Verdict {
  enum class Kind { Proven, Heavy, Unbalanced } kind = Kind::Proven;
  const ActionFacts* action = nullptr;
  const Atom* add = nullptr;
};

class Synthesizer {
 public:
  Synthesizer(const DomainIndex& index, const InvariantOptions& options) : index_(index), options_(options) {
    for (const Action& a : index.domain().actions) actions_.push_back(action_facts(index, a));
    for (const ActionFacts& f : actions_) {
      for (const Atom* a : f.add) fluent_.insert(a->predicate);
      for (const Atom* a : f.del) fluent_.insert(a->predicate);
    }
  }

  std::vector<Invariant> run() {
    for (const PredicateDecl& p : index_.domain().predicates) {
      if (!fluent_.contains(p.name)) continue;
      const std::size_t arity = p.params.size();
      std::vector<std::size_t> all(arity);
      for (std::size_t i = 0; i < arity; ++i) all[i] = i;
      push(Invariant{{InvariantPart{p.name, all, std::nullopt}}, arity, false});
      for (std::size_t c = 0; c < arity; ++c) {
        std::vector<std::size_t> order;
        for (std::size_t i = 0; i < arity; ++i) {
          if (i != c) order.push_back(i);
        }
        push(Invariant{{InvariantPart{p.name, order, c}}, arity - 1, false});
      }
    }
    std::vector<Invariant> proven;
    std::size_t examined = 0;
    while (!queue_.empty() && examined++ < options_.max_candidates) {
      Invariant candidate = std::move(queue_.front());
      queue_.pop_front();
      const Verdict v = check(candidate);
      if (v.kind == Verdict::Kind::Proven) {
        candidate.exactly_one = never_emptied(candidate);
        proven.push_back(std::move(candidate));
      } else if (v.kind == Verdict::Kind::Unbalanced) {
        refine(candidate, *v.action, *v.add);
      }
    }
    return proven;
  }

 private:
  void push(Invariant inv) {
    std::sort(inv.parts.begin(), inv.parts.end(),
              [](const InvariantPart& a, const InvariantPart& b) { return a.predicate < b.predicate; });
    if (seen_.insert(key(inv)).second) queue_.push_back(std::move(inv));
  }

  Verdict check(const Invariant& inv) const {
    for (const ActionFacts& f : actions_) {
      if (too_heavy(inv, f)) return {Verdict::Kind::Heavy, &f, nullptr};
    }
    for (const ActionFacts& f : actions_) {
      for (const Atom* add : f.add) {
        const InvariantPart* part = inv.part(add->predicate);
        if (part != nullptr && !balanced(inv, f, *add, *part)) return {Verdict::Kind::Unbalanced, &f, add};
      }
    }
    return {};
  }

  // Whether one application could make two atoms of the same group true that were false
  // before. Two add effects can only do that when their invariant arguments can be the
  // same objects and, once they are, neither is already required by the precondition
  // (then it was true, and adding it changes nothing).
  bool too_heavy(const Invariant& inv, const ActionFacts& f) const {
    std::vector<std::pair<const Atom*, const InvariantPart*>> adds;
    for (const Atom* a : f.add) {
      if (const InvariantPart* p = inv.part(a->predicate)) adds.emplace_back(a, p);
    }
    for (std::size_t i = 0; i < adds.size(); ++i) {
      for (std::size_t j = i + 1; j < adds.size(); ++j) {
        Unifier u(index_, f);
        const auto x = arguments(*adds[i].second, *adds[i].first);
        const auto y = arguments(*adds[j].second, *adds[j].first);
        bool can_coincide = true;
        for (std::size_t k = 0; k < x.size() && can_coincide; ++k) can_coincide = u.unify(x[k], y[k]);
        if (!can_coincide) continue;
        const Atom a = u.substitute(*adds[i].first);
        const Atom b = u.substitute(*adds[j].first);
        if (same_atom(a, b)) continue;  // then one atom, added once
        const auto required = [&](const Atom& atom) {
          return std::any_of(f.pre.begin(), f.pre.end(),
                             [&](const Atom* p) { return same_atom(u.substitute(*p), atom); });
        };
        if (required(a) || required(b) || never_applicable(inv, f, u, arguments(*adds[i].second, a))) continue;
        return true;
      }
    }
    return false;
  }

  // An add effect keeps the count when it was true already (it is in the precondition),
  // or when the action deletes another atom of the group for the same arguments that the
  // precondition requires and no add effect can restore.
  bool balanced(const Invariant& inv, const ActionFacts& f, const Atom& add, const InvariantPart& part) const {
    if (in_precondition(f, add)) return true;
    const auto args = arguments(part, add);
    for (const Atom* del : f.del) {
      const InvariantPart* dp = inv.part(del->predicate);
      if (dp == nullptr || arguments(*dp, *del) != args || !in_precondition(f, *del)) continue;
      if (!restored(inv, f, *del, add)) return true;
    }
    return false;
  }

  // Whether an add effect other than `except` could be the very atom `del` (add wins).
  bool restored(const Invariant& inv, const ActionFacts& f, const Atom& del, const Atom& except) const {
    for (const Atom* a : f.add) {
      if (a == &except || a->predicate != del.predicate) continue;
      Unifier u(index_, f);
      bool unifies = true;
      for (std::size_t k = 0; k < del.args.size() && unifies; ++k) unifies = u.unify(a->args[k].name, del.args[k].name);
      if (unifies && !never_applicable(inv, f, u, arguments(*inv.part(except.predicate), u.substitute(except)))) {
        return true;
      }
    }
    return false;
  }

  // Whether the precondition, with the unifier's identifications, needs two atoms of the
  // group for `args`: then no state where that group has at most one true atom (the
  // induction hypothesis, for these arguments only) allows the action. It is how
  // `stack ?x ?x` — needing (holding ?x) and (clear ?x) — is ruled out for
  // {(clear ?0) (holding ?0) (on * ?0)}.
  bool never_applicable(const Invariant& inv, const ActionFacts& f, const Unifier& u,
                        const std::vector<std::string>& args) const {
    std::vector<Atom> needed;
    for (const Atom* p : f.pre) {
      const InvariantPart* part = inv.part(p->predicate);
      if (part == nullptr) continue;
      Atom atom = u.substitute(*p);
      if (arguments(*part, atom) != args) continue;
      if (std::any_of(needed.begin(), needed.end(), [&](const Atom& n) { return !same_atom(n, atom); })) return true;
      needed.push_back(std::move(atom));
    }
    return false;
  }

  // Every delete of a group atom comes with an add for the same arguments: the group is
  // never emptied.
  bool never_emptied(const Invariant& inv) const {
    for (const ActionFacts& f : actions_) {
      for (const Atom* del : f.del) {
        const InvariantPart* dp = inv.part(del->predicate);
        if (dp == nullptr) continue;
        const auto args = arguments(*dp, *del);
        const bool refilled = std::any_of(f.add.begin(), f.add.end(), [&](const Atom* add) {
          const InvariantPart* ap = inv.part(add->predicate);
          return ap != nullptr && arguments(*ap, *add) == args;
        });
        if (!refilled) return false;
      }
    }
    return true;
  }

  // Candidates that add a predicate the action deletes (and requires) for the same
  // invariant arguments as `add`, leaving at most one argument counted.
  void refine(const Invariant& inv, const ActionFacts& f, const Atom& add) {
    const auto args = arguments(*inv.part(add.predicate), add);
    for (const Atom* del : f.del) {
      if (inv.part(del->predicate) != nullptr || !in_precondition(f, *del)) continue;
      InvariantPart part{del->predicate, {}, std::nullopt};
      std::vector<char> used(del->args.size(), 0);
      bool ok = true;
      for (const std::string& a : args) {
        std::size_t pos = 0;
        while (pos < del->args.size() && (used[pos] || del->args[pos].name != a)) ++pos;
        if (pos == del->args.size()) {
          ok = false;
          break;
        }
        used[pos] = 1;
        part.order.push_back(pos);
      }
      const auto free = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
      if (!ok || free > 1) continue;
      if (free == 1) part.counted = static_cast<std::size_t>(std::find(used.begin(), used.end(), 0) - used.begin());
      Invariant refined = inv;
      refined.parts.push_back(std::move(part));
      push(std::move(refined));
    }
  }

  const DomainIndex& index_;
  const InvariantOptions& options_;
  std::vector<ActionFacts> actions_;
  absl::flat_hash_set<std::string> fluent_;
  std::deque<Invariant> queue_;
  absl::flat_hash_set<std::string> seen_;
};

}  // namespace

std::string Invariant::text() const {
  std::string out = "{";
  for (const InvariantPart& p : parts) {
    if (out.size() > 1) out += " ";
    out += "(" + p.predicate;
    const std::size_t arity = p.order.size() + (p.counted ? 1 : 0);
    for (std::size_t pos = 0; pos < arity; ++pos) {
      const auto it = std::find(p.order.begin(), p.order.end(), pos);
      out += it == p.order.end() ? " *" : " ?" + std::to_string(it - p.order.begin());
    }
    out += ")";
  }
  return out + "}";
}

const InvariantPart* Invariant::part(std::string_view predicate) const {
  for (const InvariantPart& p : parts) {
    if (p.predicate == predicate) return &p;
  }
  return nullptr;
}

std::vector<std::string> invariant_arguments(const InvariantPart& part, const Atom& atom) {
  return arguments(part, atom);
}

std::vector<Invariant> find_invariants(const DomainIndex& domain, const InvariantOptions& options) {
  return Synthesizer(domain, options).run();
}

}  // namespace nesy::pddl
