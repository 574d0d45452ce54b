#pragma once

// Loading checked PDDL into the planner for tests, and validating its plans with the
// PDDL toolchain's validator (an independent implementation of the semantics).

#include <QtTest>
#include <optional>
#include <string>

#include "pddl/analysis.h"
#include "pddl/domain_index.h"
#include "pddl/parse.h"
#include "pddl/plan_validator.h"
#include "planner/grounding.h"
#include "planner/planner.h"
#include "support/pddl_test_helpers.h"

namespace nesy::test {

struct Loaded {
  pddl::Domain domain;
  pddl::Problem problem;
};

inline Loaded load_texts(const std::string& domain_text, const std::string& problem_text) {
  const pddl::SourceText d{"domain.pddl", domain_text};
  const pddl::SourceText p{"problem.pddl", problem_text};
  pddl::Analysis a = pddl::analyze(d, &p);
  if (!a.ok() || !a.problem) qFatal("test input does not check clean:\n%s", dump(a.diagnostics).c_str());
  return Loaded{std::move(*a.domain), std::move(*a.problem)};
}

inline Loaded load_files(const std::string& domain_path, const std::string& problem_path) {
  return load_texts(read_file(domain_path), read_file(problem_path));
}

inline planner::Task ground_task(const Loaded& l) {
  planner::GroundingResult g = planner::ground(l.domain, l.problem);
  if (!g.task) qFatal("grounding failed: %s", g.error.c_str());
  return std::move(*g.task);
}

// The plan's cost if it validates, else nullopt (with the validator's message logged).
inline std::optional<std::int64_t> validated_cost(const Loaded& l, const std::vector<std::string>& steps) {
  std::string text;
  for (const std::string& s : steps) text += s + "\n";
  pddl::Diagnostics diags;
  const auto plan = pddl::parse_plan(text, "plan", diags);
  if (!plan) return std::nullopt;
  const pddl::DomainIndex index(l.domain);
  const pddl::PlanValidation v = pddl::validate_plan(index, l.problem, *plan, "plan", diags);
  if (!v.valid) {
    qWarning("plan does not validate: %s", dump(diags).c_str());
    return std::nullopt;
  }
  return v.cost;
}

// Places joined by roads with distances: :typing, :action-costs with a cost function.
inline const char* const kRoadDomain =
    "(define (domain road) (:requirements :typing :action-costs) (:types place)"
    " (:predicates (at ?p - place) (road ?a ?b - place))"
    " (:functions (total-cost) - number (dist ?a ?b - place) - number)"
    " (:action go :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))"
    "  :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (dist ?a ?b)))))";

// x→z costs 10 directly, 7 through y.
inline const char* const kRoadProblem =
    "(define (problem r) (:domain road) (:objects x y z - place)"
    " (:init (at x) (road x y) (road y z) (road x z) (= (total-cost) 0) (= (dist x y) 3) (= (dist y z) 4)"
    "  (= (dist x z) 10))"
    " (:goal (at z)) (:metric minimize (total-cost)))";

inline std::string blocks_path(const std::string& name) {
  return data_path("benchmarks/blocks/" + name);
}

}  // namespace nesy::test
