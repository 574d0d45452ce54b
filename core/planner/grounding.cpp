#include "planner/grounding.h"

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>
#include <absl/container/inlined_vector.h>

#include <algorithm>
#include <chrono>
#include <functional>

#include "pddl/domain_index.h"
#include "pddl/invariants.h"
#include "pddl/object_index.h"
#include "planner/run_budget.h"
#include "planner/search.h"

namespace nesy::planner {
namespace {

using ObjectId = std::uint32_t;
// Predicate id, then object ids (or schema id, then the binding). Inline up to six: a
// grounding holds millions of them, and one heap block each made freeing them, after a
// limit stopped the grounding, take longer than the limit's margin (2 M operators: 3 s).
constexpr std::size_t kInlineTuple = 6;
using Tuple = absl::InlinedVector<std::uint32_t, kInlineTuple>;

// An argument of a schema atom: a parameter (index >= 0) or a constant (-1 - object id).
using ArgRef = std::int64_t;
ArgRef constant_ref(ObjectId id) {
  return -1 - static_cast<ArgRef>(id);
}

struct SchemaAtom {
  std::uint32_t predicate = 0;
  std::vector<ArgRef> args;
};

struct Schema {
  const pddl::Action* action = nullptr;
  std::size_t params = 0;
  std::vector<std::vector<char>> allowed;  // allowed[p][object]: the object has the parameter's type
  std::vector<std::vector<ObjectId>> domain;
  std::vector<SchemaAtom> positive;  // static and fluent positive preconditions (joined)
  std::vector<SchemaAtom> negative;  // negative preconditions
  std::vector<std::pair<ArgRef, ArgRef>> equal, not_equal;
  std::vector<SchemaAtom> add, del;
  std::optional<Cost> constant_cost;
  std::optional<SchemaAtom> cost_function;  // predicate field holds the function id
};

class Grounder {
 public:
  Grounder(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingLimits& limits, RunBudget& budget)
      : domain_(domain),
        problem_(problem),
        index_(domain),
        objects_(index_, problem),
        limits_(limits),
        budget_(budget) {}

  GroundingResult run();

 private:
  std::uint32_t predicate_id(const std::string& name) const { return index_.predicate_info(name)->id; }
  ArgRef arg_ref(const pddl::Term& t, const pddl::Action& a) const;
  SchemaAtom schema_atom(const pddl::Atom& atom, const pddl::Action& a) const;
  void compile_condition(const pddl::Condition& c, bool negated, Schema& s) const;
  Schema compile(const pddl::Action& a) const;
  Tuple ground_atom(const SchemaAtom& atom, const std::vector<std::int64_t>& binding) const;
  bool unify(const SchemaAtom& atom, const Tuple& fact, std::vector<std::int64_t>& binding,
             std::vector<std::size_t>& bound, const Schema& s) const;
  void enumerate(const Schema& s, std::size_t schema_index, std::size_t k, std::vector<std::int64_t>& binding);
  void bind_free(const Schema& s, std::size_t schema_index, std::size_t p, std::vector<std::int64_t>& binding);
  void emit(const Schema& s, std::size_t schema_index, const std::vector<std::int64_t>& binding);
  bool holds_statically(const Tuple& t) const { return static_true_.contains(t); }
  std::string atom_text(const Tuple& t) const;
  std::vector<std::string> explain_unreachable(const Tuple& goal) const;
  std::size_t estimated_bytes() const;
  std::vector<FactGroup> instantiate_invariants(std::size_t initial_facts) const;

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  pddl::DomainIndex index_;
  pddl::ObjectIndex objects_;
  GroundingLimits limits_;
  RunBudget& budget_;

  std::vector<char> fluent_;  // by predicate id: some action adds or deletes it
  std::vector<std::string> predicate_names_;
  absl::flat_hash_set<Tuple> static_true_;
  std::vector<std::vector<const Tuple*>> static_by_predicate_;
  // Reachable fluent facts, in discovery order (initial facts first).
  std::vector<Tuple> facts_;
  absl::flat_hash_map<Tuple, FactId> fact_ids_;
  std::vector<std::vector<FactId>> facts_by_predicate_;
  // Reachable operators: schema index and binding.
  absl::flat_hash_set<Tuple> operator_keys_;
  std::vector<Tuple> operators_;
  absl::flat_hash_map<Tuple, Cost> function_values_;
  bool changed_ = false;
  bool over_limit_ = false;
  std::uint64_t candidates_ = 0;
};

ArgRef Grounder::arg_ref(const pddl::Term& t, const pddl::Action& a) const {
  if (t.is_variable) {
    for (std::size_t i = 0; i < a.params.size(); ++i) {
      if (a.params[i].name == t.name) return static_cast<ArgRef>(i);
    }
  }
  return constant_ref(*objects_.id(t.name));
}

SchemaAtom Grounder::schema_atom(const pddl::Atom& atom, const pddl::Action& a) const {
  SchemaAtom out{predicate_id(atom.predicate), {}};
  for (const pddl::Term& t : atom.args) out.args.push_back(arg_ref(t, a));
  return out;
}

void Grounder::compile_condition(const pddl::Condition& c, bool negated, Schema& s) const {
  using Kind = pddl::Condition::Kind;
  switch (c.kind) {
    case Kind::And:
      for (const pddl::Condition& child : c.children) compile_condition(child, negated, s);
      return;
    case Kind::Not:
      compile_condition(c.children.at(0), !negated, s);
      return;
    case Kind::Equal: {
      const auto pair = std::make_pair(arg_ref(c.atom.args[0], *s.action), arg_ref(c.atom.args[1], *s.action));
      (negated ? s.not_equal : s.equal).push_back(pair);
      return;
    }
    case Kind::Atom:
      (negated ? s.negative : s.positive).push_back(schema_atom(c.atom, *s.action));
      return;
  }
}

Schema Grounder::compile(const pddl::Action& a) const {
  Schema s;
  s.action = &a;
  s.params = a.params.size();
  for (const pddl::TypedName& p : a.params) {
    const auto want = index_.types(p.types);
    std::vector<char> allowed(objects_.size(), 0);
    std::vector<ObjectId> domain;
    for (ObjectId o = 0; o < objects_.size(); ++o) {
      if (index_.compatible(objects_.types(o), want)) {
        allowed[o] = 1;
        domain.push_back(o);
      }
    }
    s.allowed.push_back(std::move(allowed));
    s.domain.push_back(std::move(domain));
  }
  compile_condition(a.precondition, false, s);
  // Join the most selective preconditions first: static ones (fixed tables), then fluent.
  std::stable_sort(s.positive.begin(), s.positive.end(), [&](const SchemaAtom& x, const SchemaAtom& y) {
    return !fluent_[x.predicate] && fluent_[y.predicate];
  });
  for (const pddl::Literal& l : a.effect.literals) (l.negated ? s.del : s.add).push_back(schema_atom(l.atom, a));
  if (!a.effect.increases.empty()) {
    const pddl::CostIncrease& inc = a.effect.increases.front();
    if (inc.constant) {
      s.constant_cost = *inc.constant;
    } else {
      SchemaAtom f;
      f.predicate = static_cast<std::uint32_t>(
          std::find_if(domain_.functions.begin(), domain_.functions.end(),
                       [&](const pddl::FunctionDecl& d) { return d.name == inc.function->function; }) -
          domain_.functions.begin());
      for (const pddl::Term& t : inc.function->args) f.args.push_back(arg_ref(t, a));
      s.cost_function = std::move(f);
    }
  }
  return s;
}

Tuple Grounder::ground_atom(const SchemaAtom& atom, const std::vector<std::int64_t>& binding) const {
  Tuple t;
  t.reserve(atom.args.size() + 1);
  t.push_back(atom.predicate);
  for (ArgRef r : atom.args) {
    t.push_back(static_cast<std::uint32_t>(r >= 0 ? binding[static_cast<std::size_t>(r)] : -1 - r));
  }
  return t;
}

bool Grounder::unify(const SchemaAtom& atom, const Tuple& fact, std::vector<std::int64_t>& binding,
                     std::vector<std::size_t>& bound, const Schema& s) const {
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    const ArgRef r = atom.args[i];
    const std::uint32_t value = fact[i + 1];
    if (r < 0) {
      if (static_cast<std::uint32_t>(-1 - r) != value) return false;
      continue;
    }
    const auto p = static_cast<std::size_t>(r);
    if (binding[p] >= 0) {
      if (binding[p] != value) return false;
      continue;
    }
    if (!s.allowed[p][value]) return false;
    binding[p] = value;
    bound.push_back(p);
  }
  return true;
}

void Grounder::enumerate(const Schema& s, std::size_t schema_index, std::size_t k, std::vector<std::int64_t>& binding) {
  if (over_limit_) return;
  if (k == s.positive.size()) {
    bind_free(s, schema_index, 0, binding);
    return;
  }
  const SchemaAtom& atom = s.positive[k];
  // Fully bound by the atoms before it: a lookup, not a scan (a nested-loop join over
  // 10^5 facts per binding would never finish).
  if (std::all_of(atom.args.begin(), atom.args.end(),
                  [&](ArgRef r) { return r < 0 || binding[static_cast<std::size_t>(r)] >= 0; })) {
    const Tuple fact = ground_atom(atom, binding);
    if (fluent_[atom.predicate] ? fact_ids_.contains(fact) : holds_statically(fact)) {
      enumerate(s, schema_index, k + 1, binding);
    }
    return;
  }
  std::vector<std::size_t> bound;
  const auto try_fact = [&](const Tuple& fact) {
    if (budget_.exhausted()) {
      over_limit_ = true;
      return;
    }
    bound.clear();
    if (unify(atom, fact, binding, bound, s)) enumerate(s, schema_index, k + 1, binding);
    for (std::size_t p : bound) binding[p] = -1;
  };
  if (fluent_[atom.predicate]) {
    // By index: emit() may append facts (and reallocate) while we iterate.
    for (std::size_t i = 0; i < facts_by_predicate_[atom.predicate].size(); ++i) {
      const Tuple fact = facts_[facts_by_predicate_[atom.predicate][i]];
      try_fact(fact);
    }
  } else {
    for (const Tuple* fact : static_by_predicate_[atom.predicate]) try_fact(*fact);
  }
}

void Grounder::bind_free(const Schema& s, std::size_t schema_index, std::size_t p, std::vector<std::int64_t>& binding) {
  if (over_limit_) return;
  while (p < s.params && binding[p] >= 0) ++p;
  if (p == s.params) {
    emit(s, schema_index, binding);
    return;
  }
  for (ObjectId o : s.domain[p]) {
    if (budget_.exhausted()) {
      over_limit_ = true;
      break;
    }
    binding[p] = o;
    bind_free(s, schema_index, p + 1, binding);
  }
  binding[p] = -1;
}

void Grounder::emit(const Schema& s, std::size_t schema_index, const std::vector<std::int64_t>& binding) {
  ++candidates_;
  const auto value = [&](ArgRef r) { return r >= 0 ? binding[static_cast<std::size_t>(r)] : -1 - r; };
  for (const auto& [a, b] : s.equal) {
    if (value(a) != value(b)) return;
  }
  for (const auto& [a, b] : s.not_equal) {
    if (value(a) == value(b)) return;
  }
  for (const SchemaAtom& atom : s.negative) {
    if (!fluent_[atom.predicate] && holds_statically(ground_atom(atom, binding))) return;
  }
  Tuple key;
  key.reserve(binding.size() + 1);
  key.push_back(static_cast<std::uint32_t>(schema_index));
  for (std::int64_t b : binding) key.push_back(static_cast<std::uint32_t>(b));
  if (!operator_keys_.insert(key).second) return;
  operators_.push_back(std::move(key));
  for (const SchemaAtom& atom : s.add) {
    Tuple fact = ground_atom(atom, binding);
    if (fact_ids_.contains(fact)) continue;
    const auto id = static_cast<FactId>(facts_.size());
    fact_ids_.emplace(fact, id);
    facts_by_predicate_[atom.predicate].push_back(id);
    facts_.push_back(std::move(fact));
    changed_ = true;
  }
  if ((operators_.size() & 0xFFF) == 0) {
    const std::size_t bytes = estimated_bytes();
    if (bytes > limits_.max_memory_bytes) budget_.stop(LimitKind::Memory);
    budget_.note_table_bytes(bytes);
    over_limit_ = over_limit_ || budget_.hit() != LimitKind::None;
  }
}

std::size_t Grounder::estimated_bytes() const {
  // Each tuple: itself, a heap block past its inline capacity, and its share of a hash table.
  const auto tuple_bytes = [](std::size_t size) {
    return sizeof(Tuple) + (size > kInlineTuple ? 4 * size + 16 : 0) + 16;
  };
  std::size_t bytes = 0;
  for (std::size_t i = 0; i < operators_.size(); i += std::max<std::size_t>(1, operators_.size() / 64)) {
    bytes = std::max(bytes, tuple_bytes(operators_[i].size()));
  }
  return bytes * operators_.size() * 2 + tuple_bytes(3) * facts_.size() * 2;
}

std::string Grounder::atom_text(const Tuple& t) const {
  std::string out = "(" + predicate_names_[t[0]];
  for (std::size_t i = 1; i < t.size(); ++i) out += " " + objects_.declaration(t[i]).name;
  return out + ")";
}

std::vector<std::string> Grounder::explain_unreachable(const Tuple& goal) const {
  std::vector<std::string> reasons;
  const bool static_predicate = !fluent_[goal[0]];
  if (static_predicate) {
    reasons.push_back("no action adds or deletes '" + predicate_names_[goal[0]] + "', and it is false in ':init'");
    return reasons;
  }
  bool any_adder = false;
  for (const pddl::Action& a : domain_.actions) {
    const Schema s = compile(a);
    for (const SchemaAtom& add : s.add) {
      if (add.predicate != goal[0]) continue;
      any_adder = true;
      std::vector<std::int64_t> binding(s.params, -1);
      std::vector<std::size_t> bound;
      if (!unify(add, goal, binding, bound, s)) {
        reasons.push_back("'" + a.name + "' cannot add it: the objects do not have the parameters' types");
        continue;
      }
      std::string call = "(" + a.name;
      for (std::size_t p = 0; p < s.params; ++p) {
        call +=
            " " + (binding[p] >= 0 ? objects_.declaration(static_cast<ObjectId>(binding[p])).name : a.params[p].name);
      }
      call += ")";
      std::vector<std::string> missing;
      for (const SchemaAtom& pre : s.positive) {
        const bool ground = std::all_of(pre.args.begin(), pre.args.end(),
                                        [&](ArgRef r) { return r < 0 || binding[static_cast<std::size_t>(r)] >= 0; });
        if (!ground) continue;
        const Tuple t = ground_atom(pre, binding);
        if (fluent_[t[0]] ? !fact_ids_.contains(t) : !holds_statically(t)) missing.push_back(atom_text(t));
      }
      if (missing.empty()) {
        reasons.push_back(call + " is never applicable: its preconditions never hold together");
      } else {
        std::string list;
        for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
        reasons.push_back(call + " needs " + list +
                          (missing.size() == 1 ? ", which never holds" : ", which never hold"));
      }
    }
  }
  if (!any_adder) reasons.push_back("no action adds '" + predicate_names_[goal[0]] + "'");
  return reasons;
}

// The domain's invariants over the reachable facts: one group per invariant and value of
// its parameters. Groups the initial state violates (the conservation laws among the
// invariants, like "at most one clear block in all") and single facts are dropped.
std::vector<FactGroup> Grounder::instantiate_invariants(std::size_t initial_facts) const {
  std::vector<FactGroup> groups;
  for (const pddl::Invariant& inv : pddl::find_invariants(index_)) {
    std::vector<const pddl::InvariantPart*> part_of(predicate_names_.size(), nullptr);
    for (const pddl::InvariantPart& p : inv.parts) part_of[predicate_id(p.predicate)] = &p;
    absl::flat_hash_map<Tuple, std::size_t> group_of;  // invariant arguments -> index in `found`
    std::vector<FactGroup> found;
    std::vector<int> initially_true;
    for (FactId f = 0; f < facts_.size(); ++f) {
      if (budget_.exhausted()) return groups;  // the caller sees the limit
      const Tuple& t = facts_[f];
      const pddl::InvariantPart* part = part_of[t[0]];
      if (part == nullptr) continue;
      Tuple args;
      for (std::size_t o : part->order) args.push_back(t[o + 1]);
      const auto [it, inserted] = group_of.emplace(std::move(args), found.size());
      if (inserted) {
        found.push_back({{}, inv.exactly_one});
        initially_true.push_back(0);
      }
      found[it->second].facts.push_back(f);
      initially_true[it->second] += f < initial_facts ? 1 : 0;
    }
    for (std::size_t g = 0; g < found.size(); ++g) {
      if (initially_true[g] > 1 || found[g].facts.size() < 2) continue;
      found[g].exactly_one = found[g].exactly_one && initially_true[g] == 1;
      groups.push_back(std::move(found[g]));
    }
  }
  return groups;
}

GroundingResult Grounder::run() {
  const auto start = std::chrono::steady_clock::now();
  GroundingResult result;
  const std::size_t predicates = domain_.predicates.size();
  fluent_.assign(predicates, 0);
  for (const pddl::PredicateDecl& p : domain_.predicates) predicate_names_.push_back(p.name);
  for (const pddl::Action& a : domain_.actions) {
    for (const pddl::Literal& l : a.effect.literals) fluent_[predicate_id(l.atom.predicate)] = 1;
  }
  facts_by_predicate_.assign(predicates, {});
  static_by_predicate_.assign(predicates, {});

  const auto tuple_of = [&](const pddl::Atom& atom) {
    Tuple t{predicate_id(atom.predicate)};
    for (const pddl::Term& arg : atom.args) t.push_back(*objects_.id(arg.name));
    return t;
  };
  for (const pddl::Atom& atom : problem_.init) {
    Tuple t = tuple_of(atom);
    if (!fluent_[t[0]]) {
      static_true_.insert(std::move(t));
    } else if (!fact_ids_.contains(t)) {
      const auto id = static_cast<FactId>(facts_.size());
      fact_ids_.emplace(t, id);
      facts_by_predicate_[t[0]].push_back(id);
      facts_.push_back(std::move(t));
    }
  }
  for (const Tuple& t : static_true_) static_by_predicate_[t[0]].push_back(&t);
  const std::size_t initial_facts = facts_.size();
  for (const pddl::FunctionValue& v : problem_.init_values) {
    Tuple t{static_cast<std::uint32_t>(
        std::find_if(domain_.functions.begin(), domain_.functions.end(),
                     [&](const pddl::FunctionDecl& d) { return d.name == v.term.function; }) -
        domain_.functions.begin())};
    for (const pddl::Term& arg : v.term.args) t.push_back(*objects_.id(arg.name));
    function_values_[t] = v.value;
  }

  std::vector<Schema> schemas;
  for (const pddl::Action& a : domain_.actions) schemas.push_back(compile(a));

  // Relaxed reachability: instantiate every schema over the facts reached so far, add
  // the effects of new operators, until nothing new is reached.
  do {
    changed_ = false;
    for (std::size_t i = 0; i < schemas.size() && !over_limit_; ++i) {
      std::vector<std::int64_t> binding(schemas[i].params, -1);
      enumerate(schemas[i], i, 0, binding);
    }
  } while (changed_ && !over_limit_);
  const auto stopped = [&](const char* phase) {
    result.limit = budget_.hit();
    result.error = std::string("stopped at the ") + to_string(result.limit) + " limit " + phase + " after " +
                   std::to_string(operators_.size()) + " operators";
    return result;
  };
  if (over_limit_) return stopped("while grounding");

  Task task;
  task.unit_cost = std::none_of(domain_.actions.begin(), domain_.actions.end(),
                                [](const pddl::Action& a) { return !a.effect.increases.empty(); });
  for (const Tuple& t : facts_) {
    if (budget_.exhausted(4)) return stopped("while building the task");
    task.facts.push_back(atom_text(t));
  }
  for (FactId f = 0; f < initial_facts; ++f) task.init.push_back(f);
  const auto id_of = [&](const Tuple& t) -> std::optional<FactId> {
    const auto it = fact_ids_.find(t);
    if (it == fact_ids_.end()) return std::nullopt;
    return it->second;
  };
  task.operators.reserve(operators_.size());
  for (const Tuple& key : operators_) {
    if (budget_.exhausted(8)) return stopped("while building the task");
    const Schema& s = schemas[key[0]];
    const std::vector<std::int64_t> binding(key.begin() + 1, key.end());
    Operator op;
    op.name = "(" + s.action->name;
    for (std::int64_t b : binding) op.name += " " + objects_.declaration(static_cast<ObjectId>(b)).name;
    op.name += ")";
    for (const SchemaAtom& a : s.positive) {
      if (fluent_[a.predicate]) op.pre.push_back(*id_of(ground_atom(a, binding)));
    }
    for (const SchemaAtom& a : s.negative) {
      if (!fluent_[a.predicate]) continue;  // static: checked while instantiating
      if (const auto id = id_of(ground_atom(a, binding))) op.neg_pre.push_back(*id);  // unreachable: always false
    }
    for (const SchemaAtom& a : s.add) op.add.push_back(*id_of(ground_atom(a, binding)));
    for (const SchemaAtom& a : s.del) {
      const auto id = id_of(ground_atom(a, binding));
      if (id && std::find(op.add.begin(), op.add.end(), *id) == op.add.end()) op.del.push_back(*id);
    }
    for (auto* list : {&op.pre, &op.neg_pre, &op.add, &op.del}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    if (task.unit_cost) {
      op.cost = 1;
    } else if (s.constant_cost) {
      op.cost = *s.constant_cost;
    } else if (s.cost_function) {
      const Tuple f = ground_atom(*s.cost_function, binding);
      const auto it = function_values_.find(f);
      if (it == function_values_.end()) {
        std::string term = "(" + domain_.functions[f[0]].name;
        for (std::size_t i = 1; i < f.size(); ++i) term += " " + objects_.declaration(f[i]).name;
        result.error = op.name + " costs " + term + ")" + ", which has no value in ':init'";
        return result;
      }
      op.cost = it->second;
    } else {
      op.cost = 0;  // with :action-costs, an action without (increase ...) is free
    }
    task.operators.push_back(std::move(op));
  }

  // The goal: conjunctive literals (the checker guarantees the shape).
  std::function<void(const pddl::Condition&, bool)> goal = [&](const pddl::Condition& c, bool negated) {
    using Kind = pddl::Condition::Kind;
    if (c.kind == Kind::And) {
      for (const pddl::Condition& child : c.children) goal(child, negated);
    } else if (c.kind == Kind::Not) {
      goal(c.children.at(0), !negated);
    } else if (c.kind == Kind::Equal) {
      const bool same = c.atom.args[0].name == c.atom.args[1].name;
      if (same == negated) {
        result.unreachable_goals.push_back({std::string(negated ? "(not (= " : "(= ") + c.atom.args[0].name + " " +
                                                c.atom.args[1].name + (negated ? "))" : ")"),
                                            {"it compares two object names, which never changes"}});
      }
    } else {
      const Tuple t = tuple_of(c.atom);
      const auto id = fluent_[t[0]] ? id_of(t) : std::nullopt;
      if (!negated) {
        if (id) {
          task.goal.push_back(*id);
        } else if (fluent_[t[0]] || !holds_statically(t)) {
          result.unreachable_goals.push_back({atom_text(t), explain_unreachable(t)});
        }
      } else if (id) {
        task.goal_false.push_back(*id);
      } else if (!fluent_[t[0]] && holds_statically(t)) {
        result.unreachable_goals.push_back(
            {"(not " + atom_text(t) + ")",
             {"'" + predicate_names_[t[0]] + "' never changes, and it holds in ':init'"}});
      }
    }
  };
  goal(problem_.goal, false);
  for (auto* list : {&task.goal, &task.goal_false}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }

  task.groups = instantiate_invariants(initial_facts);
  if (budget_.hit() != LimitKind::None) return stopped("while instantiating the invariants");

  task.stats.objects = objects_.size();
  task.stats.schemas = schemas.size();
  task.stats.facts = task.facts.size();
  task.stats.static_facts = static_true_.size();
  task.stats.operators = task.operators.size();
  task.stats.candidate_operators = candidates_;
  task.stats.groups = task.groups.size();
  task.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.task = std::move(task);
  return result;
}

}  // namespace

GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingLimits& limits) {
  if (limits.budget != nullptr) return Grounder(domain, problem, limits, *limits.budget).run();
  RunBudget own{SearchLimits{}};
  return Grounder(domain, problem, limits, own).run();
}

}  // namespace nesy::planner
