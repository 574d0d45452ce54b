// The writer: canonical text that reads back to an equal tree.

#include <QtTest>

#include "pddl/writer.h"
#include "support/pddl_test_helpers.h"

using namespace nesy::pddl;
using nesy::test::dump;
using nesy::test::read_file;
using nesy::test::resource_path;

class TestPddlWriter : public QObject {
  Q_OBJECT

 private slots:
  void writesCanonicalDomain() {
    Diagnostics diags;
    const auto d = parse_domain(
        "(define (domain D) (:requirements :strips :typing :action-costs)\n"
        "(:types a b - object c - (either a b))\n"
        "(:predicates (P ?x - a ?y ?z - b) (Q))\n"
        "(:functions (total-cost) - number)\n"
        "(:action Act :parameters (?x - a ?y ?z - b) :precondition (and (p ?x ?y ?z) (not (q)))"
        " :effect (and (q) (not (p ?x ?y ?z)) (increase (total-cost) 2))))",
        "d", diags);
    QVERIFY2(d && diags.empty(), dump(diags).c_str());
    QCOMPARE(write_domain(*d), std::string("(define (domain d)\n"
                                           "  (:requirements :strips :typing :action-costs)\n"
                                           "  (:types a b\n"
                                           "    c - (either a b))\n"
                                           "  (:predicates\n"
                                           "    (p ?x - a ?y ?z - b)\n"
                                           "    (q))\n"
                                           "  (:functions\n"
                                           "    (total-cost) - number)\n"
                                           "  (:action act\n"
                                           "    :parameters (?x - a ?y ?z - b)\n"
                                           "    :precondition (and (p ?x ?y ?z) (not (q)))\n"
                                           "    :effect (and (q) (not (p ?x ?y ?z)) (increase (total-cost) 2)))\n"
                                           ")\n"));
  }

  void roundTripsTheShippedFiles() {
    for (const char* name : {"stack", "pickplace", "rearrange"}) {
      Diagnostics diags;
      const std::string text = read_file(resource_path(std::string("domains/examples/") + name + ".pddl"));
      const auto p = parse_problem(text, name, diags);
      QVERIFY(p && diags.empty());
      const std::string written = write_problem(*p);
      const auto again = parse_problem(written, "written", diags);
      QVERIFY2(again && diags.empty(), (dump(diags) + written).c_str());
      QVERIFY(*again == *p);
      QCOMPARE(write_problem(*again), written);  // the canonical form is a fixed point
    }
  }

  void astEqualityIgnoresPositionsButNotContent() {
    Diagnostics diags;
    const auto a =
        parse_problem("(define (problem p) (:domain d) (:objects x) (:init (q x)) (:goal (q x)))", "a", diags);
    const auto b =
        parse_problem("(define (problem P)\n (:domain D)\n (:objects X)\n (:init (Q X))\n (:goal (q x)))", "b", diags);
    const auto c =
        parse_problem("(define (problem p) (:domain d) (:objects x) (:init (q x)) (:goal (not (q x))))", "c", diags);
    QVERIFY(a && b && c && diags.empty());
    QVERIFY(*a == *b);
    QVERIFY(!(*a == *c));
  }

  void writesPlansAsFastDownwardDoes() {
    Plan plan;
    plan.steps.push_back(PlanStep{"pickup", {"a", "t1"}, {}});
    plan.steps.push_back(PlanStep{"putdown", {"a", "t2"}, {}});
    QCOMPARE(write_plan(plan, 2, true), std::string("(pickup a t1)\n(putdown a t2)\n; cost = 2 (unit cost)\n"));
    Diagnostics diags;
    const auto back = parse_plan(write_plan(plan, 7, false), "p", diags);
    QVERIFY(back && diags.empty());
    QCOMPARE(back->steps, plan.steps);
    QCOMPARE(back->declared_cost, std::optional<std::int64_t>(7));
  }
};

QTEST_APPLESS_MAIN(TestPddlWriter)
#include "tst_pddl_writer.moc"
