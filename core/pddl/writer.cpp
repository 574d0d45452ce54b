#include "pddl/writer.h"

namespace nesy::pddl {
namespace {

void append_terms(std::string& out, const std::vector<Term>& args) {
  for (const Term& t : args) {
    out += ' ';
    out += t.name;
  }
}

void append_atom(std::string& out, const Atom& atom) {
  out += '(';
  out += atom.predicate;
  append_terms(out, atom.args);
  out += ')';
}

void append_function(std::string& out, const FunctionTerm& f) {
  out += '(';
  out += f.function;
  append_terms(out, f.args);
  out += ')';
}

bool is_plain_object(const std::vector<std::string>& types) {
  return types.size() == 1 && types[0] == "object";
}

void append_type(std::string& out, const std::vector<std::string>& types) {
  if (types.size() == 1) {
    out += types[0];
    return;
  }
  out += "(either";
  for (const std::string& t : types) {
    out += ' ';
    out += t;
  }
  out += ')';
}

// "a b - block c - table": consecutive names of the same type share one "- type".
// Groups are joined by `group_separator` (" " inline, "\n" + indent for long lists).
void append_typed_list(std::string& out, const std::vector<TypedName>& items, const std::string& group_separator) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += items[i].types == items[i - 1].types ? " " : group_separator;
    out += items[i].name;
    const bool last_of_group = i + 1 == items.size() || items[i + 1].types != items[i].types;
    if (last_of_group && !items[i].types.empty() && !is_plain_object(items[i].types)) {
      out += " - ";
      append_type(out, items[i].types);
    }
  }
}

void append_condition(std::string& out, const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::Atom:
      append_atom(out, c.atom);
      return;
    case Condition::Kind::Equal:
      out += "(=";
      append_terms(out, c.atom.args);
      out += ')';
      return;
    case Condition::Kind::Not:
      out += "(not ";
      if (!c.children.empty()) append_condition(out, c.children[0]);
      out += ')';
      return;
    case Condition::Kind::And:
      out += "(and";
      for (const Condition& child : c.children) {
        out += ' ';
        append_condition(out, child);
      }
      out += ')';
      return;
  }
}

void append_literal(std::string& out, const Literal& l) {
  if (l.negated) out += "(not ";
  append_atom(out, l.atom);
  if (l.negated) out += ')';
}

void append_increase(std::string& out, const CostIncrease& inc) {
  out += "(increase ";
  append_function(out, inc.target);
  out += ' ';
  if (inc.function) {
    append_function(out, *inc.function);
  } else {
    out += std::to_string(inc.constant.value_or(0));
  }
  out += ')';
}

void append_effect(std::string& out, const Effect& e) {
  const std::size_t count = e.literals.size() + e.increases.size();
  if (count == 1 && e.increases.empty()) {
    append_literal(out, e.literals[0]);
    return;
  }
  out += "(and";
  for (const Literal& l : e.literals) {
    out += ' ';
    append_literal(out, l);
  }
  for (const CostIncrease& inc : e.increases) {
    out += ' ';
    append_increase(out, inc);
  }
  out += ')';
}

void append_requirements(std::string& out, const std::vector<Requirement>& reqs) {
  if (reqs.empty()) return;
  out += "  (:requirements";
  for (const Requirement& r : reqs) {
    out += ' ';
    out += r.name;
  }
  out += ")\n";
}

void append_declarations(std::string& out, const std::string& name, const std::vector<TypedName>& params) {
  out += '(';
  out += name;
  if (!params.empty()) {
    out += ' ';
    append_typed_list(out, params, " ");
  }
  out += ')';
}

}  // namespace

std::string write_domain(const Domain& d) {
  std::string out = "(define (domain " + d.name + ")\n";
  append_requirements(out, d.requirements);
  if (!d.types.empty()) {
    out += "  (:types ";
    append_typed_list(out, d.types, "\n    ");
    out += ")\n";
  }
  if (!d.constants.empty()) {
    out += "  (:constants ";
    append_typed_list(out, d.constants, "\n    ");
    out += ")\n";
  }
  if (!d.predicates.empty()) {
    out += "  (:predicates";
    for (const PredicateDecl& p : d.predicates) {
      out += "\n    ";
      append_declarations(out, p.name, p.params);
    }
    out += ")\n";
  }
  if (!d.functions.empty()) {
    out += "  (:functions";
    for (const FunctionDecl& f : d.functions) {
      out += "\n    ";
      append_declarations(out, f.name, f.params);
      out += " - number";
    }
    out += ")\n";
  }
  for (const Action& a : d.actions) {
    out += "  (:action " + a.name + "\n    :parameters (";
    append_typed_list(out, a.params, " ");
    out += ")\n    :precondition ";
    append_condition(out, a.precondition);
    out += "\n    :effect ";
    append_effect(out, a.effect);
    out += ")\n";
  }
  out += ")\n";
  return out;
}

std::string write_problem(const Problem& p) {
  std::string out = "(define (problem " + p.name + ")\n  (:domain " + p.domain_name + ")\n";
  append_requirements(out, p.requirements);
  out += "  (:objects";
  if (!p.objects.empty()) {
    out += "\n    ";
    append_typed_list(out, p.objects, "\n    ");
  }
  out += ")\n  (:init";
  for (const Atom& a : p.init) {
    out += "\n    ";
    append_atom(out, a);
  }
  for (const FunctionValue& v : p.init_values) {
    out += "\n    (= ";
    append_function(out, v.term);
    out += ' ' + std::to_string(v.value) + ')';
  }
  out += ")\n  (:goal ";
  if (p.goal.kind == Condition::Kind::And && !p.goal.children.empty()) {
    out += "(and";
    for (const Condition& c : p.goal.children) {
      out += "\n    ";
      append_condition(out, c);
    }
    out += ')';
  } else {
    append_condition(out, p.goal);
  }
  out += ")\n";
  if (p.minimize_total_cost) out += "  (:metric minimize (total-cost))\n";
  out += ")\n";
  return out;
}

std::string write_plan(const Plan& plan, std::int64_t cost, bool unit_cost) {
  std::string out;
  for (const PlanStep& s : plan.steps) {
    out += to_pddl(s);
    out += '\n';
  }
  out += "; cost = " + std::to_string(cost) + (unit_cost ? " (unit cost)\n" : " (general cost)\n");
  return out;
}

std::string to_pddl(const Atom& atom) {
  std::string out;
  append_atom(out, atom);
  return out;
}

std::string to_pddl(const Condition& condition) {
  std::string out;
  append_condition(out, condition);
  return out;
}

std::string to_pddl(const Literal& literal) {
  std::string out;
  append_literal(out, literal);
  return out;
}

std::string to_pddl(const PlanStep& step) {
  std::string out = "(" + step.action;
  for (const std::string& a : step.args) out += ' ' + a;
  out += ')';
  return out;
}

}  // namespace nesy::pddl
