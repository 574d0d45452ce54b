#include "pddl/plan_validator.h"

#include <unordered_set>

#include <absl/container/flat_hash_map.h>

#include "pddl/did_you_mean.h"
#include "pddl/object_index.h"
#include "pddl/writer.h"

namespace nesy::pddl {
namespace {

using State = std::unordered_set<std::string>;
using Binding = NameMap<std::string>;  // ?param → object

std::string quoted(std::string_view s) {
  return "'" + std::string(s) + "'";
}

std::string ground_key(const std::string& head, const std::vector<Term>& args, const Binding& binding) {
  std::string key = head;
  for (const Term& t : args) {
    key += ' ';
    if (t.is_variable) {
      const auto it = binding.find(t.name);
      key += it == binding.end() ? t.name : it->second;
    } else {
      key += t.name;
    }
  }
  return key;
}

std::string key_to_pddl(const std::string& key) {
  return "(" + key + ")";
}

std::string term_value(const Term& t, const Binding& binding) {
  if (!t.is_variable) return t.name;
  const auto it = binding.find(t.name);
  return it == binding.end() ? t.name : it->second;
}

// Evaluates `c` in `state`; appends each false leaf literal (ground, as PDDL) to `failed`.
bool holds(const Condition& c, const State& state, const Binding& binding, std::vector<std::string>* failed) {
  switch (c.kind) {
    case Condition::Kind::And: {
      bool all = true;
      for (const Condition& child : c.children) all = holds(child, state, binding, failed) && all;
      return all;
    }
    case Condition::Kind::Atom: {
      const std::string key = ground_key(c.atom.predicate, c.atom.args, binding);
      const bool ok = state.count(key) > 0;
      if (!ok && failed != nullptr) failed->push_back(key_to_pddl(key));
      return ok;
    }
    case Condition::Kind::Equal: {
      const bool ok = term_value(c.atom.args[0], binding) == term_value(c.atom.args[1], binding);
      if (!ok && failed != nullptr) {
        failed->push_back("(= " + term_value(c.atom.args[0], binding) + " " + term_value(c.atom.args[1], binding) +
                          ")");
      }
      return ok;
    }
    case Condition::Kind::Not: {
      const bool inner = holds(c.children[0], state, binding, nullptr);
      if (inner && failed != nullptr) {
        const Condition& a = c.children[0];
        const std::string text =
            a.kind == Condition::Kind::Equal
                ? "(= " + term_value(a.atom.args[0], binding) + " " + term_value(a.atom.args[1], binding) + ")"
                : key_to_pddl(ground_key(a.atom.predicate, a.atom.args, binding));
        failed->push_back("(not " + text + ")");
      }
      return !inner;
    }
  }
  return false;
}

bool domain_has_costs(const Domain& d) {
  for (const Action& a : d.actions) {
    if (!a.effect.increases.empty()) return true;
  }
  return false;
}

}  // namespace

PlanValidation validate_plan(const DomainIndex& index, const Problem& problem, const Plan& plan,
                             const std::string& plan_file, Diagnostics& diags) {
  PlanValidation result;
  result.unit_cost = !domain_has_costs(index.domain());
  const ObjectIndex objects(index, problem);

  State state;
  state.reserve(problem.init.size() * 2);
  for (const Atom& a : problem.init) state.insert(ground_key(a.predicate, a.args, {}));
  absl::flat_hash_map<std::string, std::int64_t> values;
  for (const FunctionValue& v : problem.init_values) values[ground_key(v.term.function, v.term.args, {})] = v.value;

  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    const std::string where = "step " + std::to_string(i + 1) + " " + to_pddl(step);
    const auto fail = [&](std::string code, std::string message, std::string hint = {}) {
      diags.error(std::move(code), plan_file, step.origin.range, std::move(message), std::move(hint));
      result.failed_step = i;
      return result;
    };
    const Action* action = index.action(step.action);
    if (action == nullptr) {
      return fail("pddl.plan.unknown-action", where + ": unknown action " + quoted(step.action),
                  did_you_mean(step.action, index.action_names()));
    }
    if (step.args.size() != action->params.size()) {
      return fail("pddl.plan.arity", where + ": action " + quoted(action->name) + " takes " +
                                         std::to_string(action->params.size()) + " arguments, found " +
                                         std::to_string(step.args.size()));
    }
    Binding binding;
    for (std::size_t k = 0; k < step.args.size(); ++k) {
      const std::string& arg = step.args[k];
      const auto id = objects.id(arg);
      if (!id) {
        return fail("pddl.plan.unknown-object", where + ": unknown object " + quoted(arg),
                    did_you_mean(arg, objects.names()));
      }
      const TypedName& param = action->params[k];
      if (!index.compatible(objects.types(*id), index.types(param.types))) {
        return fail("pddl.plan.type-mismatch", where + ": " + quoted(arg) + " is not of the type of parameter " +
                                                   quoted(param.name) + " (" + param.types.front() + ")");
      }
      binding[param.name] = arg;
    }
    std::vector<std::string> failed;
    if (!holds(action->precondition, state, binding, &failed)) {
      std::string list;
      for (const std::string& f : failed) list += (list.empty() ? "" : ", ") + f;
      result.failed_literals = failed;
      return fail(
          "pddl.plan.precondition",
          where + " is not applicable: precondition " + list + (failed.size() == 1 ? " does" : " do") + " not hold",
          "the steps before it must make " + list + " true");
    }
    // Deletes first, then adds: an atom both deleted and added stays true (PDDL semantics).
    for (const Literal& l : action->effect.literals) {
      if (l.negated) state.erase(ground_key(l.atom.predicate, l.atom.args, binding));
    }
    for (const Literal& l : action->effect.literals) {
      if (!l.negated) state.insert(ground_key(l.atom.predicate, l.atom.args, binding));
    }
    if (result.unit_cost) {
      result.cost += 1;
    } else {
      for (const CostIncrease& inc : action->effect.increases) {
        if (inc.constant) {
          result.cost += *inc.constant;
          continue;
        }
        const std::string key = ground_key(inc.function->function, inc.function->args, binding);
        const auto it = values.find(key);
        if (it == values.end()) {
          return fail("pddl.plan.cost", where + ": the cost " + key_to_pddl(key) + " has no value in ':init'",
                      "add (= " + key_to_pddl(key) + " N) to ':init'");
        }
        result.cost += it->second;
      }
    }
    ++result.steps_applied;
  }

  std::vector<std::string> failed;
  if (!holds(problem.goal, state, {}, &failed)) {
    std::string list;
    for (const std::string& f : failed) list += (list.empty() ? "" : ", ") + f;
    result.failed_literals = failed;
    const SourceRange end = plan.steps.empty() ? SourceRange{} : plan.steps.back().origin.range;
    diags.error("pddl.plan.goal", plan_file, end,
                "after all " + std::to_string(plan.steps.size()) + " steps the goal does not hold: " + list +
                    (failed.size() == 1 ? " is" : " are") + " false",
                "the plan is incomplete");
    return result;
  }
  if (plan.declared_cost && *plan.declared_cost != result.cost) {
    diags.warning("pddl.plan.cost-mismatch", plan_file, {},
                  "the plan says '; cost = " + std::to_string(*plan.declared_cost) + "' but its cost is " +
                      std::to_string(result.cost));
  }
  result.valid = true;
  return result;
}

}  // namespace nesy::pddl
