// Two-arm schedules: every ordering the plan's facts require is kept, each arm's moves
// never overlap, and independent work runs in parallel.

#include <QtTest>

#include "planner/deorder.h"
#include "support/planner_test_helpers.h"

using namespace nesy;
using namespace nesy::planner;

namespace {

struct Scheduled {
  test::Loaded loaded;
  Task task;
  SearchResult result;
  TwoArmSchedule schedule;
};

Scheduled schedule_for(const std::string& problem_text) {
  Scheduled s{
      test::load_texts(test::read_file(test::resource_path("domains/blocksworld.pddl")), problem_text), {}, {}, {}};
  s.task = test::ground_task(s.loaded);
  SearchOptions o;
  s.result = search(s.task, o);
  if (!s.result) qFatal("no plan");
  s.schedule = schedule_two_arms(s.task, s.result.operators);
  return s;
}

// Slot of every step, and its lane.
struct Placement {
  int start = -1, end = -1, lane = -1;
};

std::vector<Placement> placements(const TwoArmSchedule& s, std::size_t steps) {
  std::vector<Placement> p(steps);
  for (int lane = 0; lane < 2; ++lane) {
    for (const ScheduledStep& step : s.lanes[static_cast<std::size_t>(lane)]) {
      p[step.step] = {step.start, step.end, lane};
    }
  }
  return p;
}

void check_consistent(const Scheduled& s) {
  const std::size_t n = s.result.operators.size();
  const auto p = placements(s.schedule, n);
  for (std::size_t i = 0; i < n; ++i) QVERIFY2(p[i].lane >= 0, "every step is scheduled");
  for (const auto& [a, b] : s.schedule.order) {
    QVERIFY(a < b);
    QVERIFY2(p[a].end <= p[b].start, "the partial order is respected");
  }
  for (int lane = 0; lane < 2; ++lane) {
    const auto& steps = s.schedule.lanes[static_cast<std::size_t>(lane)];
    for (std::size_t k = 1; k < steps.size(); ++k) QVERIFY2(steps[k - 1].end <= steps[k].start, "one arm, one step");
  }
  for (const auto& move : s.schedule.moves) {
    for (std::size_t k = 1; k < move.size(); ++k) {
      QCOMPARE(p[move[k]].lane, p[move[0]].lane);  // a grasp and its release on the same arm
      QCOMPARE(p[move[k]].start, p[move[k - 1]].end);
    }
  }
}

}  // namespace

class TestPlannerDeorder : public QObject {
  Q_OBJECT

 private slots:
  void towerRestackIsSequential() {
    const Scheduled s = schedule_for(test::read_file(test::resource_path("domains/examples/stack.pddl")));
    check_consistent(s);
    QCOMPARE(s.schedule.moves.size(), std::size_t{4});
    // Red can be unstacked by the other arm while blue is still being put down; the rest
    // waits for the block below it to be uncovered.
    QCOMPARE(s.schedule.makespan, 7);
  }

  void independentTowersRunInParallel() {
    const Scheduled s = schedule_for(
        "(define (problem two) (:domain blocksworld)"
        " (:objects a b c d - block t1 t2 t3 t4 - table)"
        " (:init (arm-empty) (on-table b t1) (on a b) (clear a) (on-table d t2) (on c d) (clear c)"
        "  (clear-table t3) (clear-table t4))"
        " (:goal (and (on-table a t3) (on-table c t4))))");
    check_consistent(s);
    QCOMPARE(s.result.operators.size(), std::size_t{4});
    QCOMPARE(s.schedule.moves.size(), std::size_t{2});
    QCOMPARE(s.schedule.makespan, 2);  // both arms at once
    QVERIFY(!s.schedule.lanes[0].empty() && !s.schedule.lanes[1].empty());
    const auto move_of = [&](std::size_t step) {
      for (std::size_t m = 0; m < s.schedule.moves.size(); ++m) {
        const auto& mv = s.schedule.moves[m];
        if (std::find(mv.begin(), mv.end(), step) != mv.end()) return m;
      }
      return s.schedule.moves.size();
    };
    for (const auto& [a, b] : s.schedule.order) QCOMPARE(move_of(a), move_of(b));  // no edge between the towers
  }

  void sharedSectionKeepsOrder() {
    // Both blocks go through t3 in turn: the second must wait until the first left it.
    const Scheduled s = schedule_for(
        "(define (problem via) (:domain blocksworld)"
        " (:objects a b - block t1 t2 t3 - table)"
        " (:init (arm-empty) (on-table a t1) (clear a) (on-table b t2) (clear b) (clear-table t3))"
        " (:goal (and (on a b))))");
    check_consistent(s);
    QCOMPARE(s.schedule.makespan, 2);
  }
};

QTEST_APPLESS_MAIN(TestPlannerDeorder)
#include "tst_planner_deorder.moc"
