// pipeline/operator_actions.h: the operator's actions as core decides them — their stages,
// when each may run, staleness of a checked artifact — on a real pipeline with the simulated
// LLM, without Qt widgets (the window only forwards to these).
#include <QtTest>
#include <string>
#include <vector>

#include "pipeline/operator_actions.h"
#include "session/attempt_queries.h"
#include "support/pipeline_test_helpers.h"

using namespace nesy;
using pipeline::Action;
using pipeline::Pipeline;
using session::Stage;

namespace {

std::vector<Stage> stages_recorded_since(const Pipeline& p, std::size_t first) {
  std::vector<Stage> out;
  for (std::size_t i = first; i < p.session().attempts.size(); ++i) out.push_back(p.session().attempts[i].stage);
  return out;
}

Pipeline stacking() {
  return Pipeline(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
}

}  // namespace

class TestOperatorActions : public QObject {
  Q_OBJECT

 private slots:
  void aFreshSessionCanOnlyLook() {
    Pipeline p = stacking();
    const pipeline::UnappliedEdits goal{test::kStackRedGreenBlue, false, false, false};
    QVERIFY(pipeline::can_run(p, Action::Perceive, goal));
    QVERIFY(pipeline::can_run(p, Action::Describe, goal));
    for (Action a : {Action::Formulate, Action::Check, Action::Plan, Action::Translate, Action::CheckCode,
                     Action::DryRun, Action::Approve, Action::Dispatch, Action::Replan})
      QVERIFY2(!pipeline::can_run(p, a, goal), std::to_string(static_cast<int>(a)).c_str());
    QCOMPARE(pipeline::next_for_goal(p, goal), Action::Describe);
  }

  void eachActionRunsItsStagesInOrder() {
    Pipeline p = stacking();
    std::size_t first = 0;
    QVERIFY(pipeline::run(p, Action::Describe));
    QCOMPARE(stages_recorded_since(p, first), (std::vector<Stage>{Stage::Perceive, Stage::Describe}));
    QCOMPARE(pipeline::next_for_goal(p, {}), Action::Formulate);
    // Formulate needs a goal as typed; the session's own is not the window's.
    QVERIFY(!pipeline::can_run(p, Action::Formulate, {"  ", false, false, false}));
    QVERIFY(pipeline::can_run(p, Action::Formulate, {"stack them", false, false, false}));
    first = p.session().attempts.size();
    QVERIFY(pipeline::run(p, Action::Formulate));
    QCOMPARE(stages_recorded_since(p, first), (std::vector<Stage>{Stage::Formulate, Stage::Check}));
    QVERIFY(!pipeline::stale(p.session(), Stage::Check));
    QCOMPARE(pipeline::stages_of(p, Action::Plan), std::vector<Stage>{Stage::Plan});
    first = p.session().attempts.size();
    QVERIFY(pipeline::run(p, Action::Plan));
    QVERIFY(pipeline::run(p, Action::Translate));
    QVERIFY(pipeline::run(p, Action::DryRun));
    QCOMPARE(stages_recorded_since(p, first),
             (std::vector<Stage>{Stage::Plan, Stage::Translate, Stage::CheckCode, Stage::DryRun}));
    QVERIFY(pipeline::can_run(p, Action::Approve));
    QVERIFY(!pipeline::can_run(p, Action::Dispatch));  // not approved yet
    QVERIFY(pipeline::run(p, Action::Approve, "test"));
    QCOMPARE(p.session().approvals.back().by, std::string("test"));
    QVERIFY(pipeline::can_run(p, Action::Dispatch));
  }

  void anEditedProblemIsCheckedBeforeItIsPlanned() {
    Pipeline p = stacking();
    QVERIFY(pipeline::run(p, Action::Describe) && pipeline::run(p, Action::Formulate));
    const std::string checked = p.session().problem;
    // Typed, not applied: Plan may start (the window applies the edit first).
    QVERIFY(pipeline::can_run(p, Action::Plan, {"g", false, true, false}));
    p.set_problem(checked + "\n; edited");
    QVERIFY(pipeline::stale(p.session(), Stage::Check));
    QVERIFY(!p.can_run(Stage::Plan));             // the stage alone has no checked problem …
    QVERIFY(pipeline::can_run(p, Action::Plan));  // … the action checks it first
    QCOMPARE(pipeline::stages_of(p, Action::Plan), (std::vector<Stage>{Stage::Check, Stage::Plan}));
    const std::size_t first = p.session().attempts.size();
    QVERIFY(pipeline::run(p, Action::Plan));
    QCOMPARE(stages_recorded_since(p, first), (std::vector<Stage>{Stage::Check, Stage::Plan}));
    QVERIFY(!pipeline::stale(p.session(), Stage::Check));
  }

  void aNewLookMakesTheCheckedProblemStale() {
    Pipeline p = stacking();
    QVERIFY(pipeline::run(p, Action::Describe) && pipeline::run(p, Action::Formulate));
    QVERIFY(!pipeline::stale(p.session(), Stage::Check));
    QVERIFY(pipeline::run(p, Action::Perceive));
    QVERIFY(pipeline::stale(p.session(), Stage::Check));       // cross-checked against the old look
    QVERIFY(!pipeline::stale(p.session(), Stage::CheckCode));  // no program yet
  }

  void aBrokenProblemFailsItsActionAndOffersReplan() {
    Pipeline p = stacking();
    QVERIFY(pipeline::run(p, Action::Describe) && pipeline::run(p, Action::Formulate));
    p.set_problem(
        "(define (problem broken) (:domain blocksworld) (:objects red - block) (:init (on red ghost)) "
        "(:goal (on red red)))");
    QVERIFY(!pipeline::run(p, Action::Plan));  // check fails: plan never runs
    QCOMPARE(p.session().attempts.back().stage, Stage::Check);
    QVERIFY(pipeline::can_run(p, Action::Replan));
    QCOMPARE(pipeline::reported_stage(p, Action::Replan), Stage::Formulate);
    QCOMPARE(pipeline::stages_of(p, Action::Replan), (std::vector<Stage>{Stage::Formulate, Stage::Check}));
    QVERIFY(pipeline::run(p, Action::Replan));
    QCOMPARE(session::last_attempt(p.session(), Stage::Formulate)->round, 1);
    QVERIFY(!pipeline::can_run(p, Action::Replan));
  }

  void stagesBelongToTheirLoops() {
    QCOMPARE(session::loop_of(Stage::Check), std::optional<Stage>(Stage::Formulate));
    QCOMPARE(session::loop_of(Stage::Plan), std::optional<Stage>(Stage::Formulate));
    QCOMPARE(session::loop_of(Stage::DryRun), std::optional<Stage>(Stage::Translate));
    QCOMPARE(session::loop_of(Stage::CheckCode), std::optional<Stage>(Stage::Translate));
    QCOMPARE(session::loop_of(Stage::Dispatch), std::optional<Stage>());
    QCOMPARE(session::loop_of(Stage::Describe), std::optional<Stage>());
    for (Stage s : session::kStages) QCOMPARE(session::parse_stage(session::to_string(s)), std::optional<Stage>(s));
    QCOMPARE(session::parse_stage("teleport"), std::optional<Stage>());
  }
};

QTEST_MAIN(TestOperatorActions)
#include "tst_operator_actions.moc"
