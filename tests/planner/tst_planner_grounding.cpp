// Grounding: what is kept, what is folded away, and what is reported unreachable.

#include <QtTest>

#include "planner/h2_mutexes.h"
#include "support/planner_test_helpers.h"

using namespace nesy;
using namespace nesy::planner;
using nesy::test::load_files;
using nesy::test::load_texts;
using nesy::test::resource_path;

namespace {

bool has_fact(const Task& t, const std::string& fact) {
  return std::find(t.facts.begin(), t.facts.end(), fact) != t.facts.end();
}

const Operator* find_op(const Task& t, const std::string& name) {
  for (const Operator& op : t.operators) {
    if (op.name == name) return &op;
  }
  return nullptr;
}

const char* const kRooms =
    "(define (domain rooms) (:requirements :strips :typing :negative-preconditions :equality)"
    " (:types room robot)"
    " (:predicates (at ?r - robot ?x - room) (door ?x ?y - room) (locked ?x - room) (visited ?x - room))"
    " (:action go :parameters (?r - robot ?x ?y - room)"
    "  :precondition (and (at ?r ?x) (door ?x ?y) (not (= ?x ?y)) (not (locked ?y)))"
    "  :effect (and (not (at ?r ?x)) (at ?r ?y) (visited ?y))))";

}  // namespace

class TestPlannerGrounding : public QObject {
  Q_OBJECT

 private slots:
  void stackExample() {
    const auto l = load_files(resource_path("domains/blocksworld.pddl"), resource_path("domains/examples/stack.pddl"));
    const Task t = test::ground_task(l);
    QVERIFY(t.unit_cost);
    QCOMPARE(t.init.size(), std::size_t{11});  // every :init fact is fluent here
    QCOMPARE(t.goal.size(), std::size_t{3});
    const Operator* unstack = find_op(t, "(unstack blue red)");
    QVERIFY(unstack);
    QCOMPARE(unstack->pre.size(), std::size_t{3});
    QCOMPARE(unstack->add.size(), std::size_t{2});
    QCOMPARE(unstack->del.size(), std::size_t{3});
    // Relaxed reachability keeps only what can ever happen: nothing is ever on a table
    // object as a block, so no (on t1 ...) facts exist; types prune (stack t1 t2).
    QVERIFY(!find_op(t, "(stack t1 t2)"));
    QVERIFY(has_fact(t, "(holding green)"));
    QCOMPARE(t.stats.operators, t.operators.size());
    QVERIFY(t.stats.candidate_operators >= t.operators.size());
  }

  void staticPredicatesAreFoldedAndEqualityCompiled() {
    const auto l = load_texts(kRooms,
                              "(define (problem p) (:domain rooms) (:objects a b c d - room bot - robot)"
                              " (:init (at bot a) (door a b) (door b a) (door b c) (door a a) (locked c))"
                              " (:goal (visited b)))");
    const Task t = test::ground_task(l);
    QCOMPARE(t.stats.static_facts, std::size_t{5});  // door ×4, locked
    QVERIFY(!has_fact(t, "(door a b)"));             // folded into the operators
    QVERIFY(find_op(t, "(go bot a b)"));
    QVERIFY(find_op(t, "(go bot b a)"));
    QVERIFY(!find_op(t, "(go bot a a)"));  // (not (= ?x ?y))
    QVERIFY(!find_op(t, "(go bot b c)"));  // (not (locked c)): static, false
    QVERIFY(!find_op(t, "(go bot a c)"));  // no door
    QCOMPARE(t.operators.size(), std::size_t{2});
    QVERIFY(!has_fact(t, "(at bot d)"));  // unreachable: pruned
  }

  void unreachableGoalIsExplained() {
    const auto l = load_texts(kRooms,
                              "(define (problem p) (:domain rooms) (:objects a b c - room bot - robot)"
                              " (:init (at bot a) (door a b) (door b c) (locked c))"
                              " (:goal (and (visited b) (visited c))))");
    const GroundingResult g = ground(l.domain, l.problem);
    QVERIFY(g.task);
    QCOMPARE(g.unreachable_goals.size(), std::size_t{1});
    QCOMPARE(g.unreachable_goals[0].atom, std::string("(visited c)"));
    QVERIFY(!g.unreachable_goals[0].reasons.empty());
    const std::string text = explain(g.unreachable_goals);
    QVERIFY2(text.find("(go ?r ?x c)") != std::string::npos || text.find("(go ") != std::string::npos, text.c_str());
  }

  void missingPreconditionIsNamed() {
    const auto l = load_files(resource_path("domains/blocksworld.pddl"), resource_path("domains/examples/stack.pddl"));
    auto problem = l.problem;
    // Goal: red on section t7 — t7 exists but nothing ever makes (clear-table t7) true.
    pddl::TypedName t7{"t7", {"table"}, {}, {}};
    problem.objects.push_back(t7);
    problem.goal.children[0].atom.args[1].name = "t7";
    const GroundingResult g = ground(l.domain, problem);
    QCOMPARE(g.unreachable_goals.size(), std::size_t{1});
    const std::string text = explain(g.unreachable_goals);
    QVERIFY2(text.find("(on-table red t7)") != std::string::npos, text.c_str());
    QVERIFY2(text.find("(putdown red t7) needs (clear-table t7), which never holds") != std::string::npos,
             text.c_str());
  }

  void actionCostsFromFunctions() {
    const auto l = load_texts(test::kRoadDomain, test::kRoadProblem);
    const Task t = test::ground_task(l);
    QVERIFY(!t.unit_cost);
    QCOMPARE(find_op(t, "(go x z)")->cost, Cost{10});
    QCOMPARE(find_op(t, "(go y z)")->cost, Cost{4});
  }

  void missingCostValueIsAnError() {
    const auto l = load_texts(
        "(define (domain road) (:requirements :typing :action-costs) (:types place)"
        " (:predicates (at ?p - place)) (:functions (total-cost) - number (dist ?a ?b - place) - number)"
        " (:action go :parameters (?a ?b - place) :precondition (at ?a)"
        "  :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (dist ?a ?b)))))",
        "(define (problem r) (:domain road) (:objects x y - place) (:init (at x) (= (dist x y) 1))"
        " (:goal (at y)))");
    const GroundingResult g = ground(l.domain, l.problem);
    QVERIFY(!g.task);
    QVERIFY2(g.error.find("(dist x x)") != std::string::npos || g.error.find("(dist y") != std::string::npos,
             g.error.c_str());
  }

  void h2PrunesOperatorsWithMutexPreconditions() {
    const auto l = load_files(test::blocks_path("domain.pddl"), test::blocks_path("probBLOCKS-4-0.pddl"));
    Task t = test::ground_task(l);
    QVERIFY(find_op(t, "(stack a a)"));  // relaxed reachability alone keeps it
    QVERIFY(has_fact(t, "(on a a)"));
    const std::size_t before = t.operators.size();
    const H2Pruning h2 = prune_with_h2(t);
    QVERIFY(h2.computed);
    QVERIFY(!find_op(t, "(stack a a)"));  // needs (holding a) and (clear a): mutex
    QVERIFY(!find_op(t, "(unstack a a)"));
    QVERIFY(!has_fact(t, "(on a a)"));  // only (stack a a) added it
    QCOMPARE(h2.pruned_operators, before - t.operators.size());
    QCOMPARE(h2.pruned_operators, std::size_t{8});  // (stack x x), (unstack x x) for 4 blocks
    QVERIFY(h2.mutex_pairs > 0);
    // The rewritten task is consistent: every id in range.
    for (const Operator& op : t.operators) {
      for (const auto* list : {&op.pre, &op.add, &op.del}) {
        for (FactId f : *list) QVERIFY(f < t.fact_count());
      }
    }
  }

  void h2IsSkippedWhenOverBudget() {
    const auto l = load_files(test::blocks_path("domain.pddl"), test::blocks_path("probBLOCKS-4-0.pddl"));
    Task t = test::ground_task(l);
    const std::size_t operators = t.operators.size();
    const H2Pruning h2 = prune_with_h2(t, 3000, 0.0);
    QVERIFY(!h2.computed);
    QCOMPARE(t.operators.size(), operators);  // untouched
    QVERIFY(!prune_with_h2(t, 10).computed);  // over the fact limit
  }

  void mutexGoalsAreUnsolvable() {
    const auto l = load_files(resource_path("domains/blocksworld.pddl"), resource_path("domains/examples/stack.pddl"));
    auto problem = l.problem;
    problem.goal = pddl::Condition{};
    pddl::Condition holding{pddl::Condition::Kind::Atom, {}, pddl::Atom{"holding", {{"red", false, {}}}, {}}, {}};
    pddl::Condition empty{pddl::Condition::Kind::Atom, {}, pddl::Atom{"arm-empty", {}, {}}, {}};
    problem.goal.children = {holding, empty};
    const PlanResult r = plan(l.domain, problem, SearchOptions{});
    QCOMPARE(r.search.status, SearchStatus::Unsolvable);
    QVERIFY2(r.search.explanation.find("can never hold at the same time") != std::string::npos,
             r.search.explanation.c_str());
  }

  // Relaxed-reachable but never reachable: the explanation names the adder and the two
  // preconditions that exclude each other (what the LLM is told).
  void h2UnreachableGoalNamesTheMutexPrecondition() {
    const auto l = load_texts(test::read_file(resource_path("domains/blocksworld.pddl")),
                              "(define (problem p) (:domain blocksworld) (:objects red - block t1 - table)"
                              " (:init (arm-empty) (on-table red t1) (clear red)) (:goal (on red red)))");
    const PlanResult r = plan(l.domain, l.problem, SearchOptions{});
    QCOMPARE(r.search.status, SearchStatus::Unsolvable);
    QVERIFY2(r.search.explanation.find(
                 "(on red red) can never hold: (stack red red) needs (clear red) and (holding red) at once") !=
                 std::string::npos,
             r.search.explanation.c_str());
  }

  void memoryLimitStopsCleanly() {
    // 2,000 blocks on the table: stack has 4 million instantiations.
    std::string objects, init;
    for (int i = 0; i < 2000; ++i) {
      objects += " b" + std::to_string(i);
      init += " (ontable b" + std::to_string(i) + ") (clear b" + std::to_string(i) + ")";
    }
    const auto l = load_texts(test::read_file(test::blocks_path("domain.pddl")),
                              "(define (problem big) (:domain blocks) (:objects" + objects + ") (:init (handempty)" +
                                  init + ") (:goal (on b0 b1)))");
    GroundingLimits limits;
    limits.max_memory_bytes = 16u << 20;
    const GroundingResult g = ground(l.domain, l.problem, limits);
    QVERIFY(!g.task);
    QCOMPARE(g.limit, LimitKind::Memory);
    QVERIFY2(g.error.find("memory limit") != std::string::npos, g.error.c_str());
  }
};

QTEST_APPLESS_MAIN(TestPlannerGrounding)
#include "tst_planner_grounding.moc"
