// The operator window over the real pipeline (README "Layout", §6): the action bar walks the
// stack scene from Describe to Dispatch on the simulated LLM, each action enabled only when
// its input exists; a syntax fault shows in the diagnostics dock and Replan repairs it; and
// the UI thread keeps serving events while an LLM call or a planner search runs on the
// worker, which STOP cancels.
#include <QAction>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSet>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "exec/plan_timeline.h"
#include "gui/gui_fixture.h"
#include "llm/fault.h"
#include "llm/http_backend.h"
#include "llm/simulated_backend.h"
#include "support/http_test_server.h"
#include "support/pipeline_test_helpers.h"
#include "widgets/action_bar.h"
#include "widgets/action_registry.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/docks/diagnostics_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/docks/plan_timeline_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/docks/program_dock.h"
#include "widgets/docks/scene_description_dock.h"
#include "widgets/main_window.h"
#include "widgets/operator_controller.h"
#include "widgets/operator_status_bar.h"
#include "widgets/pipeline_controller.h"
#include "widgets/views/camera_frame_view.h"
#include "widgets/views/plan_timeline_view.h"

using nesy::test::column_texts;
using nesy::widgets::ActionId;
using nesy::widgets::PipelineController;
namespace llm = nesy::llm;
namespace pipeline = nesy::pipeline;
namespace session = nesy::session;

namespace {

const char* const kGoal = nesy::test::kStackOnTheRight;

using Station = nesy::test::WiredStation;

std::shared_ptr<llm::Backend> simulated(const llm::FaultRates& rates, double repair = 0.4) {
  llm::SimulatedConfig config;
  config.seed = 1;
  config.rates = rates;
  config.repair_probability = repair;
  return std::make_shared<llm::SimulatedBackend>(config);
}

pipeline::PipelineInput stackInput(std::shared_ptr<llm::Backend> backend) {
  return nesy::test::pipeline_input("stack", "", std::move(backend));
}

// The stage actions that are enabled, by object name, in bar order.
QStringList enabledStages(const Station& s) {
  QStringList names;
  for (const ActionId id : nesy::widgets::ActionRegistry::kStageOrder)
    if (s.action(id)->isEnabled()) names << s.action(id)->objectName();
  return names;
}

// Runs the event loop until the controller is idle or `ms` passed; true when idle.
bool spinUntilIdle(PipelineController& controller, int ms) {
  if (!controller.isBusy()) return true;
  QEventLoop loop;
  QObject::connect(&controller, &PipelineController::busyChanged, &loop, [&loop](bool busy) {
    if (!busy) loop.quit();
  });
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
  return !controller.isBusy();
}

}  // namespace

class TestGuiPipeline : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { nesy::test::init_gui_suite(); }

  // (a) Describe → … → Dispatch through the action bar's buttons, zero fault rates.
  void actionBarWalksTheStackSceneToItsGoal() {
    Station s(stackInput(simulated(llm::FaultRates())));
    nesy::test::show_and_settle(s.window);
    QTest::keyClicks(s.window.goalDock()->lineEdit(), QString::fromLatin1(kGoal));
    QCOMPARE(s.controller->goal(), QString::fromLatin1(kGoal));

    struct Step {
      ActionId id;
      QStringList enabledBefore;  // the stage actions enabled just before the click
    };
    const std::vector<Step> steps = {
        {ActionId::Describe, {"describeAction"}},
        {ActionId::Formulate, {"describeAction", "formulateAction"}},
        {ActionId::Plan, {"describeAction", "formulateAction", "planAction"}},
        {ActionId::Translate, {"describeAction", "formulateAction", "planAction", "translateAction"}},
        {ActionId::DryRun, {"describeAction", "formulateAction", "planAction", "translateAction", "dryRunAction"}},
        {ActionId::Approve,
         {"describeAction", "formulateAction", "planAction", "translateAction", "dryRunAction", "approveAction"}},
        {ActionId::Dispatch,
         {"describeAction", "formulateAction", "planAction", "translateAction", "dryRunAction", "approveAction",
          "dispatchAction"}},
    };
    for (const Step& step : steps) {
      const QString name = s.action(step.id)->objectName();
      QCOMPARE(enabledStages(s), step.enabledBefore);
      QVERIFY2(s.button(step.id) != nullptr && s.button(step.id)->isEnabled(), qPrintable(name));
      QVERIFY(!s.action(ActionId::Replan)->isEnabled());
      QTest::mouseClick(s.button(step.id), Qt::LeftButton);
      // While it runs: every stage action off, STOP on.
      QVERIFY2(s.controller->isBusy(), qPrintable(name));
      QVERIFY(enabledStages(s).isEmpty());
      QVERIFY(s.action(ActionId::Stop)->isEnabled());
      QTRY_VERIFY_WITH_TIMEOUT(!s.controller->isBusy(), nesy::test::kGuiStageTimeoutMs);
      QVERIFY2(s.session().attempts.back().failure.empty(), s.session().attempts.back().failure_message.c_str());
    }

    const session::Session& session = s.session();
    QVERIFY(session.goal_reached);
    QCOMPARE(session.goal, std::string(kGoal));
    // The docks hold the artifacts.
    QVERIFY(!session.description.empty());
    QCOMPARE(s.window.sceneDescriptionDock()->editor()->toPlainText(), QString::fromStdString(session.description));
    QVERIFY(session.problem.find("(:init") != std::string::npos);
    QCOMPARE(s.window.problemPddlDock()->editor()->toPlainText(), QString::fromStdString(session.problem));
    QVERIFY(session.program.find("rw.") != std::string::npos);
    QCOMPARE(s.window.programDock()->editor()->toPlainText(), QString::fromStdString(session.program));
    // The camera dock: the captured frame with a box per detection (three blocks, a basket).
    const auto* frame = s.window.cameraDock()->frameView();
    QVERIFY(frame->isVisible());
    QCOMPARE(frame->frame().size(), QSize(1280, 720));
    QCOMPARE(frame->boxes().size(), 4);
    QStringList labels;
    for (const auto& b : frame->boxes()) labels << b.label;
    QVERIFY2(labels.contains(QStringLiteral("blue block")), qPrintable(labels.join(", ")));
    // For looking at it: NESY_GUI_SCREENSHOT=/tmp/walk.png writes what the operator sees now.
    if (const QByteArray out = qgetenv("NESY_GUI_SCREENSHOT"); !out.isEmpty())
      QVERIFY(s.window.grab().save(QString::fromLocal8Bit(out)));
    // The timeline: the plan's 8 actions, each on the lane of the arm that did it.
    const auto& timeline = s.window.planTimelineDock()->view()->actions();
    QCOMPARE(timeline.size(), 8);
    QSet<int> lanes;
    QStringList texts;
    for (const auto& a : timeline) {
      lanes.insert(a.lane);
      texts << a.text;
      QVERIFY(a.end > a.start);
    }
    QCOMPARE(s.window.planTimelineDock()->view()->laneNames().size(), 2);
    const auto executed = nesy::exec::executed_timeline(*s.controller->pipeline().current_plan(),
                                                        *s.controller->pipeline().dry_run_trace());
    QCOMPARE(timeline.size(), static_cast<qsizetype>(executed.size()));
    for (qsizetype i = 0; i < timeline.size(); ++i)
      QCOMPARE(timeline[i].lane, executed[static_cast<std::size_t>(i)].arm == "right" ? 1 : 0);
    QCOMPARE(lanes, (QSet<int>{0, 1}));  // the stacking demo uses both arms
    QVERIFY(texts.contains(QStringLiteral("(unstack blue red)")));
    QVERIFY(texts.contains(QStringLiteral("(stack blue green)")));
    // The check was clean: no error in the diagnostics dock.
    QVERIFY(!column_texts(s.window.diagnosticsDock()->list(), nesy::widgets::DiagnosticsDock::SeverityColumn)
                 .contains(QStringLiteral("error")));

    // The attempts dock: every attempt, in order.
    const QTreeWidget* attempts = s.window.attemptsDock()->list();
    const QStringList stages = {"perceive",  "describe",   "formulate", "check",   "plan",
                                "translate", "check-code", "dry-run",   "approve", "dispatch"};
    QCOMPARE(column_texts(attempts, nesy::widgets::AttemptsDock::StageColumn), stages);
    QCOMPARE(static_cast<int>(session.attempts.size()), static_cast<int>(stages.size()));
    for (int i = 0; i < attempts->topLevelItemCount(); ++i) {
      const QTreeWidgetItem* row = attempts->topLevelItem(i);
      const session::Attempt& a = session.attempts[static_cast<std::size_t>(i)];
      QCOMPARE(row->text(nesy::widgets::AttemptsDock::NumberColumn), QString::number(i + 1));
      QCOMPARE(row->text(nesy::widgets::AttemptsDock::OutcomeColumn), QStringLiteral("ok"));
      using nesy::widgets::AttemptsDock;
      QCOMPARE(row->text(AttemptsDock::RoundColumn), QStringLiteral("0"));
      const QString model = row->text(AttemptsDock::ModelColumn);
      QCOMPARE(model.contains(QStringLiteral("simulated")), a.simulated);
      if (a.prompt_tokens + a.completion_tokens > 0)
        QCOMPARE(row->text(AttemptsDock::TokensColumn).remove(QLatin1Char(',')).toInt(),
                 a.prompt_tokens + a.completion_tokens);
    }
    for (const int llmRow : {1, 2, 5}) QVERIFY(session.attempts[static_cast<std::size_t>(llmRow)].simulated);

    // The status bar: backend and model, the tokens so far, the last call's latency.
    const auto* bar = s.window.operatorStatusBar();
    QVERIFY2(bar->backendLabel()->text().contains(QStringLiteral("sim")), qPrintable(bar->backendLabel()->text()));
    QVERIFY2(bar->backendLabel()->text().contains(QString::fromLatin1(llm::kSimulatedModel)),
             qPrintable(bar->backendLabel()->text()));
    QVERIFY(bar->tokensLabel()->text() != QStringLiteral("0 tokens"));
    QVERIFY(bar->latencyLabel()->text().contains(QStringLiteral(" s")));
  }

  // (b) A syntax fault: the diagnostics dock shows it at its line; Replan repairs it.
  void syntaxFaultIsListedAndReplanRepairsIt() {
    llm::FaultRates rates;
    rates.set(llm::FaultKind::UnbalancedParens, 1.0);
    Station s(stackInput(simulated(rates, 1.0)));
    nesy::test::show_and_settle(s.window);
    QTest::keyClicks(s.window.goalDock()->lineEdit(), QString::fromLatin1(kGoal));

    QTest::mouseClick(s.button(ActionId::Describe), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller->isBusy(), nesy::test::kGuiStageTimeoutMs);
    QVERIFY(s.action(ActionId::Formulate)->isEnabled());
    QTest::mouseClick(s.button(ActionId::Formulate), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller->isBusy(), nesy::test::kGuiStageTimeoutMs);

    const auto& attempts = s.session().attempts;
    QCOMPARE(attempts.back().stage, nesy::session::Stage::Check);
    QCOMPARE(attempts.back().failure, std::string("problem.syntax"));
    const std::string faulty = attempts[attempts.size() - 2].artifact;
    QCOMPARE(attempts[attempts.size() - 2].injected_fault, std::string("unbalanced-parens"));
    QVERIFY(!s.action(ActionId::Plan)->isEnabled());
    QVERIFY(s.action(ActionId::Replan)->isEnabled());

    const QTreeWidget* diagnostics = s.window.diagnosticsDock()->list();
    using nesy::widgets::DiagnosticsDock;
    const int row = static_cast<int>(
        column_texts(diagnostics, DiagnosticsDock::CodeColumn).indexOf(QStringLiteral("pddl.syntax.unbalanced")));
    QVERIFY2(row >= 0, qPrintable(column_texts(diagnostics, DiagnosticsDock::CodeColumn).join(QLatin1Char(','))));
    const QTreeWidgetItem* item = diagnostics->topLevelItem(row);
    QCOMPARE(item->text(DiagnosticsDock::SeverityColumn), QStringLiteral("error"));
    const int line = item->data(DiagnosticsDock::LocationColumn, Qt::UserRole).toInt();
    QVERIFY(item->text(DiagnosticsDock::LocationColumn).startsWith(QString::number(line) + QLatin1Char(':')));

    // Replan: fix-problem with the diagnostics; the simulator repairs (probability 1).
    QTest::mouseClick(s.button(ActionId::Replan), Qt::LeftButton);
    QVERIFY(s.controller->isBusy());
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller->isBusy(), nesy::test::kGuiStageTimeoutMs);
    QCOMPARE(attempts.back().stage, nesy::session::Stage::Check);
    QVERIFY2(attempts.back().failure.empty(), attempts.back().failure_message.c_str());
    QCOMPARE(attempts.back().round, 1);
    const session::Attempt& fixed = attempts[attempts.size() - 2];
    QCOMPARE(fixed.stage, nesy::session::Stage::Formulate);
    QCOMPARE(fixed.round, 1);
    QVERIFY(fixed.feedback.find("unbalanced") != std::string::npos || fixed.feedback.find("')'") != std::string::npos);
    QVERIFY(!column_texts(diagnostics, DiagnosticsDock::SeverityColumn).contains(QStringLiteral("error")));
    QVERIFY(s.action(ActionId::Plan)->isEnabled());
    QVERIFY(!s.action(ActionId::Replan)->isEnabled());
    QCOMPARE(s.window.problemPddlDock()->editor()->toPlainText(), QString::fromStdString(fixed.artifact));

    // The right line: where the faulty answer differs from the repaired one (the fact whose
    // ')' the simulator removed).
    std::istringstream a(faulty), b(fixed.artifact);
    std::string la, lb;
    int first = 0;
    for (int n = 1; std::getline(a, la) && std::getline(b, lb); ++n)
      if (la != lb) {
        first = n;
        break;
      }
    QVERIFY(first > 0);
    QCOMPARE(line, first);

    // The attempts dock shows the failure and the replan round.
    const QTreeWidget* list = s.window.attemptsDock()->list();
    const QStringList outcomes = column_texts(list, nesy::widgets::AttemptsDock::OutcomeColumn);
    QVERIFY(outcomes.contains(QStringLiteral("problem.syntax")));
    QCOMPARE(list->topLevelItem(list->topLevelItemCount() - 2)->text(nesy::widgets::AttemptsDock::RoundColumn),
             QStringLiteral("1"));
  }

  // (c) A 3 s LLM call over HTTP: the UI thread keeps ticking.
  void uiStaysResponsiveDuringASlowLlmCall() {
    nesy::test::HttpTestServer server;
    nesy::test::CannedResponse reply =
        nesy::test::chat_reply("Three blocks stand in one tower on the back centre section: blue on red on green.");
    reply.delay_seconds = 3;
    server.push(reply);
    llm::HttpSettings settings;
    settings.base_url = server.base_url();
    settings.model = "test-model";
    settings.api_key_env = "NESY_TEST_GUI_KEY_THAT_IS_NOT_SET";
    settings.max_retries = 0;
    Station s(stackInput(std::make_shared<llm::HttpBackend>(settings)));
    nesy::test::show_and_settle(s.window);

    nesy::test::GapMeter meter;
    meter.start();
    QTest::mouseClick(s.button(ActionId::Describe), Qt::LeftButton);
    QVERIFY(s.controller->isBusy());
    QVERIFY(spinUntilIdle(*s.controller, 60000));
    meter.stop();

    const session::Attempt& describe = s.session().attempts.back();
    QCOMPARE(describe.stage, nesy::session::Stage::Describe);
    QVERIFY2(describe.failure.empty(), describe.failure_message.c_str());
    QVERIFY2(describe.llm_seconds >= 2.9, qPrintable(QString::number(describe.llm_seconds)));
    QCOMPARE(server.request_count(), std::size_t{1});
    QVERIFY(s.window.sceneDescriptionDock()->editor()->toPlainText().startsWith(QStringLiteral("Three blocks")));
    qInfo("slow LLM call: %lld ms largest event-loop gap (ending at %lld ms) over %d ticks", meter.maxGap(),
          meter.maxGapEnd(), meter.ticks());
    QVERIFY(meter.ticks() > 100);  // ~3 s of 10 ms ticks; the loop was not stalled
    QVERIFY2(meter.maxGap() < 100, qPrintable(QStringLiteral("max gap %1 ms").arg(meter.maxGap())));
    QVERIFY(s.window.operatorStatusBar()->latencyLabel()->text().contains(QStringLiteral("3.")));
  }

  // (c) A long planner search: the UI thread keeps ticking, and STOP cancels the search.
  void uiStaysResponsiveDuringALongSearchAndStopCancelsIt() {
    pipeline::PipelineInput input = stackInput(simulated(llm::FaultRates()));
    input.settings.planner_time_limit = 120;  // STOP, not the limit, ends it
    input.settings.planner_memory_mb = 1024;
    Station s(std::move(input));
    nesy::test::show_and_settle(s.window);

    // The operator pastes a problem: Plan goes through set_problem, check, plan.
    QVERIFY(!s.action(ActionId::Plan)->isEnabled());
    s.window.problemPddlDock()->editor()->setPlainText(QString::fromStdString(nesy::test::twelve_block_problem()));
    QVERIFY(s.action(ActionId::Plan)->isEnabled());

    nesy::test::GapMeter meter;
    meter.start();
    QTest::mouseClick(s.button(ActionId::Plan), Qt::LeftButton);
    QVERIFY(s.controller->isBusy());
    nesy::test::spin(1500);
    if (!s.controller->isBusy()) {
      const session::Attempt& last = s.session().attempts.back();
      QFAIL(qPrintable(QStringLiteral("the search ended before STOP: %1 %2 %3")
                           .arg(QString::fromStdString(std::string(nesy::session::to_string(last.stage))),
                                QString::fromStdString(last.failure), QString::fromStdString(last.failure_message))));
    }
    QVERIFY(s.action(ActionId::Stop)->isEnabled());
    QVERIFY(enabledStages(s).isEmpty());
    QElapsedTimer stopping;
    stopping.start();
    QTest::mouseClick(s.window.actionBar()->stopButton(), Qt::LeftButton);
    QVERIFY(spinUntilIdle(*s.controller, 30000));
    meter.stop();
    qInfo("long search: %lld ms largest event-loop gap (ending at %lld ms); stopped in %lld ms", meter.maxGap(),
          meter.maxGapEnd(), stopping.elapsed());
    QVERIFY2(stopping.elapsed() < 5000, qPrintable(QString::number(stopping.elapsed())));
    QVERIFY2(meter.maxGap() < 100, qPrintable(QStringLiteral("max gap %1 ms").arg(meter.maxGap())));

    const auto& attempts = s.session().attempts;
    QCOMPARE(attempts.size(), std::size_t{3});
    QCOMPARE(attempts[0].stage, nesy::session::Stage::Formulate);
    QVERIFY(attempts[0].edited_by_operator);
    QCOMPARE(attempts[1].stage, nesy::session::Stage::Check);
    QVERIFY2(attempts[1].failure.empty(), attempts[1].failure_message.c_str());
    QCOMPARE(attempts[2].stage, nesy::session::Stage::Plan);
    QVERIFY(attempts[2].cancelled);
    QCOMPARE(attempts[2].failure, std::string(pipeline::kCancelledCode));
    QCOMPARE(column_texts(s.window.attemptsDock()->list(), nesy::widgets::AttemptsDock::OutcomeColumn).last(),
             QStringLiteral("cancelled"));
    // The session goes on after a Stop: the checked problem is still there, so Plan may run
    // again (and Describe start over); a cancelled search is not the model's to fix.
    QCOMPARE(enabledStages(s), (QStringList{QStringLiteral("describeAction"), QStringLiteral("planAction")}));
    QVERIFY(!s.action(ActionId::Replan)->isEnabled());
  }
};

QTEST_MAIN(TestGuiPipeline)
#include "tst_gui_pipeline.moc"
