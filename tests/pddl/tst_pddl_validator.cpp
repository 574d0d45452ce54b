// The plan validator: valid plans pass with their cost; a broken plan names the step and
// the literal that fails.

#include <QtTest>

#include "pddl/plan_validator.h"
#include "support/pddl_test_helpers.h"

using namespace nesy::pddl;
using nesy::test::dump;
using nesy::test::find_code;
using nesy::test::read_file;
using nesy::test::resource_path;

namespace {

struct Fixture {
  Domain domain;
  Problem problem;
};

Fixture load(const std::string& domain_text, const std::string& problem_text) {
  Diagnostics diags;
  auto d = parse_domain(domain_text, "domain.pddl", diags);
  auto p = parse_problem(problem_text, "problem.pddl", diags);
  if (!d || !p || diags.has_errors()) qFatal("fixture does not parse: %s", dump(diags).c_str());
  return Fixture{std::move(*d), std::move(*p)};
}

PlanValidation validate(const Fixture& f, const std::string& plan_text, Diagnostics& diags) {
  const auto plan = parse_plan(plan_text, "plan", diags);
  if (!plan) qFatal("plan does not parse");
  const DomainIndex index(f.domain);
  return validate_plan(index, f.problem, *plan, "plan", diags);
}

Fixture stack_fixture() {
  return load(read_file(resource_path("domains/blocksworld.pddl")),
              read_file(resource_path("domains/examples/stack.pddl")));
}

}  // namespace

class TestPddlValidator : public QObject {
  Q_OBJECT

 private slots:
  void shippedExamplePlansAreValid() {
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const Fixture f = load(read_file(resource_path("domains/blocksworld.pddl")),
                             read_file(resource_path(std::string("domains/examples/") + name + ".pddl")));
      Diagnostics diags;
      const auto r = validate(f, read_file(resource_path(std::string("domains/examples/") + name + ".plan")), diags);
      QVERIFY2(r.valid && diags.empty(), (std::string(name) + ": " + dump(diags)).c_str());
      QVERIFY(r.unit_cost);
      QCOMPARE(r.cost, static_cast<std::int64_t>(r.steps_applied));
    }
  }

  void firstInapplicableStepNamesTheLiteral() {
    Diagnostics diags;
    // blue is on red: red cannot be unstacked first.
    const auto r = validate(stack_fixture(), "(unstack blue red)\n(putdown blue t1)\n(pickup green t2)\n", diags);
    QVERIFY(!r.valid);
    QCOMPARE(r.failed_step, std::optional<std::size_t>(2));
    QCOMPARE(r.failed_literals, std::vector<std::string>{"(clear green)"});  // red is still on it
    const Diagnostic* d = find_code(diags, "pddl.plan.precondition");
    QVERIFY2(d, dump(diags).c_str());
    QCOMPARE(d->range.begin.line, 3u);
    QVERIFY(d->message.find("step 3 (pickup green t2)") != std::string::npos);
    QVERIFY(d->message.find("(clear green)") != std::string::npos);
  }

  void incompletePlanListsFalseGoals() {
    Diagnostics diags;
    const auto r = validate(stack_fixture(),
                            "(unstack blue red)\n(putdown blue t1)\n(unstack red green)\n(putdown red t6)\n", diags);
    QVERIFY(!r.valid);
    QVERIFY(!r.failed_step);
    QCOMPARE(r.failed_literals, (std::vector<std::string>{"(on green red)", "(on blue green)"}));
    QVERIFY(find_code(diags, "pddl.plan.goal"));
  }

  void unknownActionObjectAndArity() {
    const Fixture f = stack_fixture();
    {
      Diagnostics diags;
      (void)validate(f, "(pick-up blue red)\n", diags);
      const Diagnostic* d = find_code(diags, "pddl.plan.unknown-action");
      QVERIFY(d);
      QCOMPARE(d->hint, std::string("did you mean 'pickup'?"));
    }
    {
      Diagnostics diags;
      (void)validate(f, "(unstack blu red)\n", diags);
      QVERIFY(find_code(diags, "pddl.plan.unknown-object"));
    }
    {
      Diagnostics diags;
      (void)validate(f, "(unstack blue)\n", diags);
      QVERIFY(find_code(diags, "pddl.plan.arity"));
    }
    {
      Diagnostics diags;
      (void)validate(f, "(unstack blue t1)\n", diags);
      QVERIFY(find_code(diags, "pddl.plan.type-mismatch"));
    }
  }

  void actionCostsAreSummedAndDeclaredCostChecked() {
    const Fixture f = load(
        "(define (domain road) (:requirements :typing :action-costs) (:types place)"
        " (:predicates (at ?p - place)) (:functions (total-cost) - number (dist ?a ?b - place) - number)"
        " (:action go :parameters (?a ?b - place) :precondition (at ?a)"
        "  :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (dist ?a ?b))))"
        " (:action jump :parameters (?a - place) :precondition (at ?a) :effect (and (at ?a) (increase (total-cost) "
        "10))))",
        "(define (problem r) (:domain road) (:objects x y z - place)"
        " (:init (at x) (= (total-cost) 0) (= (dist x y) 3) (= (dist y z) 4))"
        " (:goal (at z)) (:metric minimize (total-cost)))");
    Diagnostics diags;
    const auto r = validate(f, "(go x y)\n(jump y)\n(go y z)\n; cost = 5 (general cost)\n", diags);
    QVERIFY2(r.valid, dump(diags).c_str());
    QVERIFY(!r.unit_cost);
    QCOMPARE(r.cost, std::int64_t{17});
    QVERIFY(find_code(diags, "pddl.plan.cost-mismatch"));
    Diagnostics missing;
    const auto r2 = validate(f, "(go x z)\n", missing);
    QVERIFY(!r2.valid);
    QVERIFY(find_code(missing, "pddl.plan.cost"));
  }

  void deleteThenAddKeepsAtomTrue() {
    // jump deletes nothing and adds (at ?a); go x x both deletes and adds (at x).
    const Fixture f = load(
        "(define (domain loop) (:predicates (at ?p)) (:action go :parameters (?a ?b) :precondition (at ?a)"
        " :effect (and (not (at ?a)) (at ?b))))",
        "(define (problem l) (:domain loop) (:objects x) (:init (at x)) (:goal (at x)))");
    Diagnostics diags;
    const auto r = validate(f, "(go x x)\n(go x x)\n", diags);
    QVERIFY2(r.valid, dump(diags).c_str());
  }

  void emptyPlanIsValidWhenGoalHolds() {
    const Fixture f = load("(define (domain e) (:predicates (p)) (:action a :parameters () :effect (p)))",
                           "(define (problem e) (:domain e) (:init (p)) (:goal (p)))");
    Diagnostics diags;
    QVERIFY(validate(f, "; nothing to do\n", diags).valid);
  }
};

QTEST_APPLESS_MAIN(TestPddlValidator)
#include "tst_pddl_validator.moc"
