// Heuristic values against the truth: on small tasks, every reachable state's true goal
// distance h* comes from exhaustive search; admissible heuristics never exceed it, LM-cut
// dominates h^max, and dead ends are reported only where h* is infinite.

#include <QtTest>

#include "planner/heuristic.h"
#include "planner/state_registry.h"
#include "support/planner_test_helpers.h"
#include "support/state_space.h"

using namespace nesy;
using namespace nesy::planner;

namespace {

constexpr Cost kInfinite = std::numeric_limits<Cost>::max();

struct SolvedSpace {
  std::vector<std::vector<Word>> states;
  std::vector<Cost> distance;  // h*: cheapest cost to a goal state (kInfinite if none)
};

bool is_goal(const Task& t, const std::vector<Word>& s) {
  for (FactId g : t.goal) {
    if (!StateRegistry::test(s, g)) return false;
  }
  return true;
}

// Every reachable state, then Bellman-Ford-style backward relaxation of goal distances.
SolvedSpace explore(const Task& t) {
  test::StateSpace all = test::enumerate_states(t);
  SolvedSpace space;
  space.distance.assign(all.states.size(), kInfinite);
  for (std::size_t i = 0; i < all.states.size(); ++i) {
    if (is_goal(t, all.states[i])) space.distance[i] = 0;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < all.states.size(); ++i) {
      for (const auto& [j, c] : all.edges[i]) {
        if (space.distance[j] != kInfinite && space.distance[j] + c < space.distance[i]) {
          space.distance[i] = space.distance[j] + c;
          changed = true;
        }
      }
    }
  }
  space.states = std::move(all.states);
  return space;
}

}  // namespace

class TestPlannerHeuristics : public QObject {
  Q_OBJECT

 private slots:
  void admissibleHeuristicsNeverExceedTheTrueDistance_data() {
    QTest::addColumn<QString>("domain");
    QTest::addColumn<QString>("problem");
    const auto blocks = [](const char* p) { return QString::fromStdString(test::blocks_path(p)); };
    QTest::newRow("blocks-4-0") << blocks("domain.pddl") << blocks("probBLOCKS-4-0.pddl");
    QTest::newRow("blocks-4-2") << blocks("domain.pddl") << blocks("probBLOCKS-4-2.pddl");
    QTest::newRow("blocks-5-1") << blocks("domain.pddl") << blocks("probBLOCKS-5-1.pddl");
    QTest::newRow("stack") << QString::fromStdString(test::resource_path("domains/blocksworld.pddl"))
                           << QString::fromStdString(test::resource_path("domains/examples/stack.pddl"));
    QTest::newRow("gripper-01") << QString::fromStdString(test::data_path("benchmarks/gripper/domain.pddl"))
                                << QString::fromStdString(test::data_path("benchmarks/gripper/prob01.pddl"));
  }

  void admissibleHeuristicsNeverExceedTheTrueDistance() {
    QFETCH(QString, domain);
    QFETCH(QString, problem);
    const auto l = test::load_files(domain.toStdString(), problem.toStdString());
    const Task t = test::ground_task(l);
    const SolvedSpace space = explore(t);
    QVERIFY(space.states.size() > 20);
    auto lmcut = make_heuristic("lmcut", t);
    auto hmax = make_heuristic("hmax", t);
    auto blind = make_heuristic("blind", t);
    std::size_t strictly_better = 0;
    for (std::size_t i = 0; i < space.states.size(); ++i) {
      const Cost truth = space.distance[i];
      const Cost lc = lmcut->evaluate(space.states[i]);
      const Cost hm = hmax->evaluate(space.states[i]);
      const Cost bl = blind->evaluate(space.states[i]);
      if (truth == kInfinite) continue;  // a dead end may still get a finite estimate
      QVERIFY2(lc != Heuristic::kDeadEnd && hm != Heuristic::kDeadEnd, "a solvable state was called a dead end");
      QVERIFY2(lc <= truth, ("LM-cut " + std::to_string(lc) + " > h* " + std::to_string(truth)).c_str());
      QVERIFY2(hm <= truth, ("h^max " + std::to_string(hm) + " > h* " + std::to_string(truth)).c_str());
      QVERIFY(bl <= truth);
      QVERIFY2(hm <= lc, "LM-cut must dominate h^max");
      if ((truth == 0) != (lc == 0)) QFAIL("h = 0 exactly in goal states");
      if (lc > hm) ++strictly_better;
    }
    QVERIFY(strictly_better > 0);  // LM-cut is more informed than h^max somewhere
  }

  void inadmissibleHeuristicsAreZeroExactlyInGoals() {
    const auto l = test::load_files(test::blocks_path("domain.pddl"), test::blocks_path("probBLOCKS-4-1.pddl"));
    const Task t = test::ground_task(l);
    const SolvedSpace space = explore(t);
    auto ff = make_heuristic("ff", t);
    auto add = make_heuristic("add", t);
    for (std::size_t i = 0; i < space.states.size(); ++i) {
      const bool goal = space.distance[i] == 0;
      QCOMPARE(ff->evaluate(space.states[i]) == 0, goal);
      QCOMPARE(add->evaluate(space.states[i]) == 0, goal);
      // FF's preferred operators are applicable in the state they were computed for.
      (void)ff->evaluate(space.states[i]);
      for (OperatorId o : ff->preferred()) QVERIFY(test::applicable(t.operators[o], space.states[i]));
    }
  }
};

QTEST_APPLESS_MAIN(TestPlannerHeuristics)
#include "tst_planner_heuristics.moc"
