#include "script/plan_state.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <unordered_map>

namespace nesy::script {

namespace {

using Binding = std::unordered_map<std::string, std::string>;

pddl::Atom ground(const pddl::Atom& schema, const Binding& binding) {
  pddl::Atom a;
  a.predicate = schema.predicate;
  for (const pddl::Term& t : schema.args) {
    pddl::Term g;
    g.name = t.is_variable ? binding.at(t.name) : t.name;
    a.args.push_back(g);
  }
  return a;
}

// The first false literal of the precondition, or "".
std::string false_literal(const pddl::Condition& c, const Binding& b, const std::map<std::string, pddl::Atom>& state,
                          bool negated = false) {
  switch (c.kind) {
    case pddl::Condition::Kind::And:
      for (const pddl::Condition& child : c.children) {
        std::string f = false_literal(child, b, state, negated);
        if (!f.empty()) return f;
      }
      return {};
    case pddl::Condition::Kind::Not:
      return c.children.empty() ? std::string() : false_literal(c.children[0], b, state, !negated);
    case pddl::Condition::Kind::Atom: {
      const std::string text = atom_text(ground(c.atom, b));
      const bool holds = state.count(text) != 0;
      if (holds == negated) return negated ? "(not " + text + ")" : text;
      return {};
    }
    case pddl::Condition::Kind::Equal: {
      const pddl::Atom g = ground(c.atom, b);
      const bool same = g.args.size() == 2 && g.args[0].name == g.args[1].name;
      if (same == negated)
        return fmt::format("{}(= {} {}){}", negated ? "(not " : "", g.args[0].name, g.args[1].name, negated ? ")" : "");
      return {};
    }
  }
  return {};
}

}  // namespace

std::string atom_text(const pddl::Atom& atom) {
  std::string out = "(" + atom.predicate;
  for (const pddl::Term& t : atom.args) out += " " + t.name;
  return out + ")";
}

PlanStates apply_plan(const pddl::Domain& domain, const std::vector<pddl::Atom>& init, const pddl::Plan& plan) {
  PlanStates out;
  std::map<std::string, pddl::Atom> state;
  for (const pddl::Atom& a : init) state.emplace(atom_text(a), a);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const pddl::PlanStep& step = plan.steps[i];
    std::string step_text = "(" + step.action;
    for (const std::string& a : step.args) step_text += " " + a;
    step_text += ")";
    const auto action = std::find_if(domain.actions.begin(), domain.actions.end(),
                                     [&](const pddl::Action& a) { return a.name == step.action; });
    if (action == domain.actions.end()) {
      out.error = fmt::format("step {} {}: the domain has no action '{}'", i + 1, step_text, step.action);
      return out;
    }
    if (action->params.size() != step.args.size()) {
      out.error =
          fmt::format("step {} {}: '{}' takes {} arguments", i + 1, step_text, step.action, action->params.size());
      return out;
    }
    Binding binding;
    for (std::size_t k = 0; k < step.args.size(); ++k) binding[action->params[k].name] = step.args[k];
    if (const std::string f = false_literal(action->precondition, binding, state); !f.empty()) {
      out.error = fmt::format("step {} {}: precondition {} is false", i + 1, step_text, f);
      return out;
    }
    // PDDL: deletes first, then adds, so an action may delete and add the same atom.
    for (const pddl::Literal& l : action->effect.literals) {
      if (l.negated) state.erase(atom_text(ground(l.atom, binding)));
    }
    for (const pddl::Literal& l : action->effect.literals) {
      if (!l.negated) {
        pddl::Atom g = ground(l.atom, binding);
        state.emplace(atom_text(g), std::move(g));
      }
    }
  }
  std::vector<pddl::Atom> atoms;
  for (auto& [text, atom] : state) atoms.push_back(std::move(atom));
  out.final_state = std::move(atoms);
  return out;
}

}  // namespace nesy::script
