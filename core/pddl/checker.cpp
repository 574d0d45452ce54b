#include "pddl/checker.h"

#include <absl/container/flat_hash_set.h>
#include <algorithm>
#include <string_view>
#include <type_traits>
#include <vector>

#include "pddl/did_you_mean.h"
#include "pddl/invariant_check.h"
#include "pddl/object_index.h"
#include "pddl/writer.h"

namespace nesy::pddl {
namespace {

// A hint only for a diagnostic that is kept: past the cap the diagnostic is dropped, so its
// did-you-mean (linear in the candidates) is not computed, nor the list of candidates — a
// problem with a million unknown names costs as many suggestions as are shown.
std::string hint_for(const Diagnostics& diags, std::string_view name, const std::vector<std::string_view>& candidates) {
  return diags.full() ? std::string() : did_you_mean(name, candidates);
}

template <typename Candidates>
requires std::is_invocable_r_v<std::vector<std::string_view>, Candidates> std::string hint_for(
    const Diagnostics& diags, std::string_view name, Candidates&& candidates) {
  return diags.full() ? std::string() : did_you_mean(name, candidates());
}

std::string quoted(std::string_view s) {
  return "'" + std::string(s) + "'";
}

std::string type_text(const DomainIndex& d, DomainIndex::Types types) {
  std::string out;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i > 0) out += " or ";
    out += types[i] < 0 ? std::string("?") : quoted(d.type_name(types[i]));
  }
  return out;
}

std::string ordinal(std::size_t i) {
  static const char* const names[] = {"first", "second", "third", "fourth", "fifth", "sixth"};
  return i < 6 ? names[i] : "argument " + std::to_string(i + 1);
}

// Checks atoms (predicate, arity, names, types) in one scope: an action's parameters and
// the domain's constants, or a problem's objects. Allocation-free per atom in the common
// case: the checker runs on every LLM reply and on 5 MB problems.
class AtomChecker {
 public:
  AtomChecker(const DomainIndex& domain, const ObjectIndex* objects, std::string file, Diagnostics& diagnostics)
      : d_(domain), objects_(objects), file_(std::move(file)), diags_(diagnostics) {
    for (const TypedName& c : domain.domain().constants) constant_types_.emplace(c.name, domain.types(c.types));
  }

  void set_parameters(const std::vector<TypedName>* params) {
    params_ = params;
    param_types_.clear();
    if (params != nullptr) {
      for (const TypedName& p : *params) param_types_.push_back(d_.types(p.types));
    }
  }

  // Returns false if it reported an error. On success in a problem, ids() holds the
  // arguments' object ids.
  bool check(const Atom& atom, std::string_view where) {
    const DomainIndex::PredicateInfo* info = d_.predicate_info(atom.predicate);
    if (info == nullptr) {
      diags_.error("pddl.check.unknown-predicate", file_, atom.origin.range,
                   "unknown predicate " + quoted(atom.predicate) + " in " + std::string(where),
                   hint_for(diags_, atom.predicate, [&] { return d_.predicate_names(); }));
      return false;
    }
    predicate_id_ = info->id;
    return check_args(atom.predicate, atom.args, info->decl->params, info->param_types, atom.origin.range, "predicate");
  }

  bool check_args(std::string_view head, const std::vector<Term>& args, const std::vector<TypedName>& params,
                  const std::vector<std::vector<DomainIndex::TypeId>>& param_types, const SourceRange& range,
                  std::string_view kind) {
    bool ok = true;
    arg_types_.clear();
    ids_.clear();
    std::size_t joined = 0;  // how many arguments a "blue block" split name swallowed
    for (std::size_t i = 0; i < args.size(); ++i) {
      const Term& t = args[i];
      if (resolve(t)) continue;
      ok = false;
      arg_types_.push_back({});
      if (t.is_variable) {
        report_unknown_variable(t);
        continue;
      }
      // `(on blue block red_block)`: a name with a space in it.
      if (const std::size_t n = split_name_length(args, i); n > 1) {
        std::string spaced;
        for (std::size_t k = i; k < i + n; ++k) spaced += (k > i ? " " : "") + args[k].name;
        diags_.error(objects_ ? "pddl.check.unknown-object" : "pddl.check.unknown-constant", file_,
                     SourceRange{t.origin.range.begin, args[i + n - 1].origin.range.end},
                     "unknown object " + quoted(spaced) + ": names cannot contain spaces",
                     "did you mean " + quoted(joined_name(args, i, n)) + "?");
        joined += n - 1;
        i += n - 1;
        continue;
      }
      report_unknown_name(t);
    }
    if (args.size() - joined != params.size()) {
      diags_.error("pddl.check.arity", file_, range,
                   std::string(kind) + " " + quoted(head) + " takes " + std::to_string(params.size()) + " argument" +
                       (params.size() == 1 ? "" : "s") + ", found " + std::to_string(args.size() - joined),
                   "declared as " + declaration_text(head, params));
      return false;
    }
    if (joined > 0) return false;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const DomainIndex::Types want = param_types[i];
      if (arg_types_[i].empty() || d_.compatible(arg_types_[i], want)) continue;
      ok = false;
      if (objects_ != nullptr && report_untyped_object(ids_[i], head, args, want)) continue;
      diags_.error("pddl.check.type-mismatch", file_, args[i].origin.range,
                   "the " + ordinal(i) + " argument of " + quoted(head) + " must be " + type_text(d_, want) + ", but " +
                       quoted(args[i].name) + " is " + type_text(d_, arg_types_[i]),
                   "declared as " + declaration_text(head, params));
    }
    return ok;
  }

  static constexpr ObjectIndex::Id kNoObject = ~ObjectIndex::Id{0};

  [[nodiscard]] std::uint32_t predicate_id() const { return predicate_id_; }
  // In a problem, the object id of each argument of the last atom checked (kNoObject for
  // an unknown name).
  [[nodiscard]] const std::vector<ObjectIndex::Id>& ids() const { return ids_; }

 private:
  // An object declared without a type in a typed domain fails every use; say so once, at
  // its declaration, instead of at each of its uses.
  bool report_untyped_object(ObjectIndex::Id id, std::string_view head, const std::vector<Term>& args,
                             DomainIndex::Types want) {
    const TypedName& decl = objects_->declaration(id);
    if (objects_->is_constant(id) || d_.domain().types.empty() || decl.types != std::vector<std::string>{"object"} ||
        decl.type_origin.range.valid()) {
      return false;
    }
    if (untyped_reported_.size() < objects_->size()) untyped_reported_.resize(objects_->size(), 0);
    if (untyped_reported_[id]) return true;
    untyped_reported_[id] = 1;
    std::string use = "(" + std::string(head);
    for (const Term& a : args) use += " " + a.name;
    use += ")";
    diags_.error(
        "pddl.check.type-mismatch", file_, decl.origin.range,
        "object " + quoted(decl.name) + " is declared without a type, but " + use + " needs " + type_text(d_, want),
        "declare it with its type in ':objects', e.g. '" + decl.name + " - " +
            (want.empty() || want[0] < 0 ? std::string("object") : d_.type_name(want[0])) + "'");
    return true;
  }

  // Appends the term's types to arg_types_ (and its id to ids_ in a problem).
  bool resolve(const Term& t) {
    if (t.is_variable) {
      if (params_ == nullptr) return false;
      for (std::size_t k = 0; k < params_->size(); ++k) {
        if ((*params_)[k].name == t.name) {
          arg_types_.push_back(param_types_[k]);
          return true;
        }
      }
      return false;
    }
    if (objects_ != nullptr) {
      const auto id = objects_->id(t.name);
      ids_.push_back(id.value_or(kNoObject));
      if (!id) return false;
      arg_types_.push_back(objects_->types(*id));
      return true;
    }
    const auto it = constant_types_.find(t.name);
    if (it == constant_types_.end()) return false;
    arg_types_.push_back(it->second);
    return true;
  }

  bool known(std::string_view name) const {
    if (objects_ != nullptr) return objects_->id(name).has_value();
    return constant_types_.contains(name);
  }

  static std::string joined_name(const std::vector<Term>& args, std::size_t i, std::size_t n, char sep = '_') {
    std::string out = args[i].name;
    for (std::size_t k = i + 1; k < i + n; ++k) out += sep + args[k].name;
    return out;
  }

  // How many arguments starting at i, joined by '_' or '-', form a declared name (0: none).
  std::size_t split_name_length(const std::vector<Term>& args, std::size_t i) const {
    for (std::size_t n = 2; n <= 3 && i + n <= args.size(); ++n) {
      bool names = true;
      for (std::size_t k = i; k < i + n; ++k) names = names && !args[k].is_variable;
      if (!names) break;
      if (known(joined_name(args, i, n, '_')) || known(joined_name(args, i, n, '-'))) return n;
    }
    return 0;
  }

  void report_unknown_variable(const Term& t) {
    std::vector<std::string_view> names;
    if (params_ != nullptr) {
      for (const TypedName& p : *params_) names.push_back(p.name);
    }
    std::string hint = hint_for(diags_, t.name, names);
    if (hint.empty()) hint = "declare it in ':parameters'";
    diags_.error("pddl.check.unknown-variable", file_, t.origin.range,
                 "variable " + quoted(t.name) + " is not a parameter of this action", std::move(hint));
  }

  void report_unknown_name(const Term& t) {
    if (objects_ != nullptr) {
      std::string hint = hint_for(diags_, t.name, [&] { return objects_->names(); });
      if (hint.empty()) hint = "declare it in ':objects'";
      diags_.error("pddl.check.unknown-object", file_, t.origin.range,
                   "unknown object " + quoted(t.name) + ": it is not declared in ':objects'", std::move(hint));
    } else {
      std::string hint = hint_for(diags_, t.name, [&] { return d_.constant_names(); });
      if (hint.empty()) hint = "declare it in ':constants', or use a parameter '?" + t.name + "'";
      diags_.error("pddl.check.unknown-constant", file_, t.origin.range,
                   "unknown constant " + quoted(t.name) + " in the domain", std::move(hint));
    }
  }

  std::string declaration_text(std::string_view head, const std::vector<TypedName>& params) const {
    std::string out = "(" + std::string(head);
    for (const TypedName& p : params) {
      out += " " + p.name;
      if (!(p.types.size() == 1 && p.types[0] == "object")) out += " - " + type_text(d_, d_.types(p.types));
    }
    return out + ")";
  }

  const DomainIndex& d_;
  const ObjectIndex* objects_;
  std::string file_;
  Diagnostics& diags_;
  NameMap<std::vector<DomainIndex::TypeId>> constant_types_;
  const std::vector<TypedName>* params_ = nullptr;
  std::vector<std::vector<DomainIndex::TypeId>> param_types_;
  std::vector<DomainIndex::Types> arg_types_;
  std::vector<ObjectIndex::Id> ids_;
  std::vector<char> untyped_reported_;
  std::uint32_t predicate_id_ = 0;
};

// A fact as bytes: predicate id then object ids. Short enough for std::string's inline
// buffer up to two arguments, so the fact set rarely allocates.
void fact_key(std::string& key, std::uint32_t predicate, const std::vector<ObjectIndex::Id>& ids) {
  key.assign(reinterpret_cast<const char*>(&predicate), sizeof predicate);
  key.append(reinterpret_cast<const char*>(ids.data()), ids.size() * sizeof(ObjectIndex::Id));
}

// Reports names declared twice in one list (and across lists sharing `seen`).
void check_duplicates(const std::vector<TypedName>& items, std::string_view what, const std::string& file,
                      Diagnostics& diags, NameMap<const TypedName*>& seen) {
  for (const TypedName& item : items) {
    auto [it, inserted] = seen.emplace(item.name, &item);
    if (inserted) continue;
    Diagnostic* d = diags.error("pddl.check.duplicate", file, item.origin.range,
                                std::string(what) + " " + quoted(item.name) + " is declared twice");
    if (d != nullptr && it->second->origin.range.valid()) {
      d->notes.push_back({file, it->second->origin.range, "first declared here"});
    }
  }
}

// Reports each unknown type once per declaration group ("red green blue - blocks" is one
// mistake), at the type itself.
void check_types_known(const DomainIndex& d, const std::vector<TypedName>& items, const std::string& file,
                       Diagnostics& diags) {
  const TypedName* previous = nullptr;
  for (const TypedName& item : items) {
    const bool same_group =
        previous != nullptr && previous->types == item.types && previous->type_origin.range == item.type_origin.range;
    previous = &item;
    if (same_group) continue;
    for (const std::string& t : item.types) {
      if (d.type(t) >= 0) continue;
      const SourceRange where = item.type_origin.range.valid() ? item.type_origin.range : item.origin.range;
      diags.error("pddl.check.unknown-type", file, where, "unknown type " + quoted(t) + " for " + quoted(item.name),
                  hint_for(diags, t, [&] { return d.type_names(); }));
    }
  }
}

void check_condition(const Condition& c, AtomChecker& atoms, bool& negative, bool& equality, std::string_view where) {
  switch (c.kind) {
    case Condition::Kind::And:
      for (const Condition& child : c.children) check_condition(child, atoms, negative, equality, where);
      return;
    case Condition::Kind::Not:
      negative = true;
      for (const Condition& child : c.children) check_condition(child, atoms, negative, equality, where);
      return;
    case Condition::Kind::Equal:
      equality = true;
      return;
    case Condition::Kind::Atom:
      (void)atoms.check(c.atom, where);
      return;
  }
}

void require(const Domain& domain, std::string_view requirement, bool used, std::string_view what,
             const std::string& file, Diagnostics& diags) {
  if (!used || domain.has_requirement(requirement)) return;
  diags.warning("pddl.check.missing-requirement", file, domain.name_origin.range,
                "the domain uses " + std::string(what) + " but does not declare " + std::string(requirement),
                "add " + std::string(requirement) + " to ':requirements'");
}

// The literals of a conjunctive goal: (and a (not b)) → {a, +}, {b, -}.
void goal_literals(const Condition& c, bool negated, std::vector<std::pair<const Atom*, bool>>& out) {
  if (c.kind == Condition::Kind::Atom) out.emplace_back(&c.atom, negated);
  for (const Condition& child : c.children) goal_literals(child, negated || c.kind == Condition::Kind::Not, out);
}

std::vector<std::vector<DomainIndex::TypeId>> param_types(const DomainIndex& d, const std::vector<TypedName>& params) {
  std::vector<std::vector<DomainIndex::TypeId>> out;
  for (const TypedName& p : params) out.push_back(d.types(p.types));
  return out;
}

}  // namespace

void check_domain(const Domain& domain, const std::string& file, Diagnostics& diags) {
  const DomainIndex index(domain);

  {
    NameMap<const TypedName*> seen;
    check_duplicates(domain.types, "type", file, diags, seen);
  }
  for (const TypedName& t : domain.types) {
    for (const std::string& parent : t.types) {
      const bool declared = parent == "object" || std::any_of(domain.types.begin(), domain.types.end(),
                                                              [&](const TypedName& o) { return o.name == parent; });
      if (!declared) {
        diags.warning("pddl.check.implicit-type", file, t.origin.range,
                      "type " + quoted(parent) + " is used as the parent of " + quoted(t.name) +
                          " but never declared; it is taken to be a subtype of 'object'",
                      hint_for(diags, parent, [&] { return index.type_names(); }));
      }
    }
  }
  if (index.has_type_cycle()) {
    diags.error("pddl.check.type-cycle", file, domain.name_origin.range, "the type hierarchy has a cycle",
                "each type must have 'object' as an ancestor");
  }
  {
    NameMap<const TypedName*> seen;
    check_duplicates(domain.constants, "constant", file, diags, seen);
  }
  check_types_known(index, domain.constants, file, diags);

  bool typed = !domain.types.empty();
  NameMap<const PredicateDecl*> predicates;
  for (const PredicateDecl& p : domain.predicates) {
    auto [it, inserted] = predicates.emplace(p.name, &p);
    if (!inserted) {
      Diagnostic* d = diags.error("pddl.check.duplicate", file, p.origin.range,
                                  "predicate " + quoted(p.name) + " is declared twice");
      if (d != nullptr) d->notes.push_back({file, it->second->origin.range, "first declared here"});
    }
    // Parameter names of a predicate are placeholders: IPC's logistics declares
    // (in ?obj ?obj), which is legal, so repeats are not reported here.
    check_types_known(index, p.params, file, diags);
  }
  for (const FunctionDecl& f : domain.functions) check_types_known(index, f.params, file, diags);

  bool negative = false, equality = false, costs = false;
  NameMap<const Action*> actions;
  AtomChecker atoms(index, nullptr, file, diags);
  for (const Action& a : domain.actions) {
    auto [it, inserted] = actions.emplace(a.name, &a);
    if (!inserted) {
      Diagnostic* d =
          diags.error("pddl.check.duplicate", file, a.origin.range, "action " + quoted(a.name) + " is declared twice");
      if (d != nullptr) d->notes.push_back({file, it->second->origin.range, "first declared here"});
    }
    NameMap<const TypedName*> seen;
    check_duplicates(a.params, "parameter", file, diags, seen);
    check_types_known(index, a.params, file, diags);
    for (const TypedName& p : a.params) typed = typed || !(p.types.size() == 1 && p.types[0] == "object");
    atoms.set_parameters(&a.params);
    check_condition(a.precondition, atoms, negative, equality, "the precondition of " + quoted(a.name));
    for (const Literal& l : a.effect.literals) (void)atoms.check(l.atom, "the effect of " + quoted(a.name));
    for (const CostIncrease& inc : a.effect.increases) {
      costs = true;
      if (inc.target.function != "total-cost" || !inc.target.args.empty()) {
        diags.error("pddl.unsupported", file, inc.target.origin.range,
                    "only '(total-cost)' may be increased, found " + quoted(inc.target.function),
                    "with :action-costs, effects may only be '(increase (total-cost) N)'");
      } else if (index.function("total-cost") == nullptr) {
        diags.error("pddl.check.unknown-function", file, inc.target.origin.range,
                    "'(total-cost)' is not declared in ':functions'",
                    "add (:functions (total-cost) - number) to the domain");
      }
      if (inc.function) {
        const FunctionDecl* f = index.function(inc.function->function);
        if (f == nullptr) {
          std::vector<std::string_view> names;
          for (const FunctionDecl& fd : domain.functions) names.push_back(fd.name);
          diags.error("pddl.check.unknown-function", file, inc.function->origin.range,
                      "unknown function " + quoted(inc.function->function),
                      hint_for(diags, inc.function->function, names));
        } else {
          (void)atoms.check_args(f->name, inc.function->args, f->params, param_types(index, f->params),
                                 inc.function->origin.range, "function");
        }
      }
    }
  }
  require(domain, ":typing", typed, "types", file, diags);
  require(domain, ":negative-preconditions", negative, "negative preconditions", file, diags);
  require(domain, ":equality", equality, "'='", file, diags);
  require(domain, ":action-costs", costs, "action costs", file, diags);
}

void check_problem(const DomainIndex& index, const Problem& problem, const std::string& file, Diagnostics& diags) {
  const Domain& domain = index.domain();
  const std::size_t errors_before = diags.error_count();
  if (!problem.domain_name.empty() && problem.domain_name != domain.name) {
    diags.error(
        "pddl.check.domain-mismatch", file, problem.domain_name_origin.range,
        "the problem is for domain " + quoted(problem.domain_name) + ", but the domain is " + quoted(domain.name),
        "write '(:domain " + domain.name + ")'");
  }

  const ObjectIndex objects(index, problem);
  for (const auto& [second, first] : objects.duplicates()) {
    const bool is_constant = objects.is_constant(first);
    Diagnostic* d = diags.error("pddl.check.duplicate", file, second->origin.range,
                                is_constant ? "object " + quoted(second->name) + " is already a constant of the domain"
                                            : "object " + quoted(second->name) + " is declared twice");
    if (d != nullptr && !is_constant) {
      d->notes.push_back({file, objects.declaration(first).origin.range, "first declared here"});
    }
  }
  check_types_known(index, problem.objects, file, diags);

  AtomChecker atoms(index, &objects, file, diags);
  std::vector<char> used(objects.size(), 0);
  absl::flat_hash_set<std::string> facts;
  facts.reserve(problem.init.size());
  std::string key;
  const auto mark_used = [&] {
    for (ObjectIndex::Id id : atoms.ids()) {
      if (id != AtomChecker::kNoObject) used[id] = 1;
    }
  };
  std::vector<ResolvedAtom> resolved_init, resolved_goal;
  resolved_init.reserve(problem.init.size());
  const auto resolved = [&](const Atom& a) {
    return ResolvedAtom{&a, atoms.predicate_id(), {atoms.ids().begin(), atoms.ids().end()}};
  };
  for (const Atom& a : problem.init) {
    const bool ok = atoms.check(a, "':init'");
    mark_used();
    if (!ok) continue;
    resolved_init.push_back(resolved(a));
    fact_key(key, atoms.predicate_id(), atoms.ids());
    if (!facts.insert(key).second) {
      diags.warning("pddl.check.duplicate-fact", file, a.origin.range, "fact " + to_pddl(a) + " is listed twice");
    }
  }
  for (const FunctionValue& v : problem.init_values) {
    const FunctionDecl* f = index.function(v.term.function);
    if (f == nullptr) {
      std::vector<std::string_view> names;
      for (const FunctionDecl& fd : domain.functions) names.push_back(fd.name);
      diags.error("pddl.check.unknown-function", file, v.term.origin.range,
                  "unknown function " + quoted(v.term.function), hint_for(diags, v.term.function, names));
      continue;
    }
    (void)atoms.check_args(f->name, v.term.args, f->params, param_types(index, f->params), v.term.origin.range,
                           "function");
    if (v.value < 0) {
      diags.error("pddl.syntax.negative-cost", file, v.origin.range,
                  "function values used as costs must not be negative");
    }
  }

  // The goal: names and types of every literal, then what is suspicious about each
  // positive one.
  std::vector<std::pair<const Atom*, bool>> goal;
  goal_literals(problem.goal, false, goal);
  for (const auto& [g, negated] : goal) {
    const bool ok = atoms.check(*g, "the goal");
    mark_used();
    if (!ok || negated) continue;
    resolved_goal.push_back(resolved(*g));
    fact_key(key, atoms.predicate_id(), atoms.ids());
    if (facts.contains(key)) {
      diags.warning("pddl.check.goal-already-true", file, g->origin.range,
                    "goal " + to_pddl(*g) + " already holds in ':init'");
    } else if (!index.is_added_by_some_action(g->predicate)) {
      diags.error(
          "pddl.check.goal-unreachable", file, g->origin.range,
          "goal " + to_pddl(*g) + " can never hold: it is false in ':init' and no action adds " + quoted(g->predicate),
          "the goal must use predicates that actions make true");
    }
  }
  if (problem.minimize_total_cost && index.function("total-cost") == nullptr) {
    diags.error("pddl.check.unknown-function", file, problem.origin.range,
                "the metric minimizes '(total-cost)', which the domain does not declare");
  }
  for (ObjectIndex::Id id = 0; id < objects.size(); ++id) {
    if (used[id] || objects.is_constant(id)) continue;
    diags.warning("pddl.check.unused-object", file, objects.declaration(id).origin.range,
                  "object " + quoted(objects.declaration(id).name) + " appears in neither ':init' nor the goal");
  }
  // The state invariants compare atoms by name, so only once every name and type is right.
  if (diags.error_count() == errors_before) {
    check_invariants(index, objects, problem, find_invariants(index), resolved_init, resolved_goal, file, diags);
  }
}

}  // namespace nesy::pddl
