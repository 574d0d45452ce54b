// The status bar's progress panel (docs/operator-window.md: "Every long step shows progress and can be
// cancelled"): on its own, hidden while idle, a percentage or a busy bar, the elapsed time
// ticking only while shown, Cancel by mouse and keyboard; then in the real window over the
// real pipeline, a long planner search shown in the panel and cancelled with its button.
#include <QAction>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>
#include <QVBoxLayout>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gui/gui_fixture.h"
#include "llm/simulated_backend.h"
#include "support/pipeline_test_helpers.h"
#include "widgets/action_bar.h"
#include "widgets/action_registry.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/main_window.h"
#include "widgets/operator_controller.h"
#include "widgets/operator_status_bar.h"
#include "widgets/pipeline_controller.h"
#include "widgets/progress_panel.h"

using nesy::widgets::ActionId;
using nesy::widgets::ProgressPanel;
namespace llm = nesy::llm;
namespace pipeline = nesy::pipeline;
namespace session = nesy::session;

namespace {

using Station = nesy::test::WiredStation;

pipeline::PipelineInput stackInput() {
  llm::SimulatedConfig config;
  config.seed = 1;
  config.rates = llm::FaultRates();
  return nesy::test::pipeline_input("stack", "", std::make_shared<llm::SimulatedBackend>(config));
}

// The panel inside a shown parent, as in the status bar: show()/hide() mean visible/not.
struct Host {
  Host() : panel(new ProgressPanel(&widget)) {
    auto* layout = new QVBoxLayout(&widget);
    layout->addWidget(panel);
    nesy::test::show_and_settle(widget, {900, 60});
  }
  QWidget widget;
  ProgressPanel* panel;
};

}  // namespace

class TestGuiProgress : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { nesy::test::init_gui_suite(); }

  // (a) The panel alone: idle hidden, a stage shown with a busy bar until it reports, a
  // percentage, a busy bar again for an unknown fraction, hidden after finish().
  void panelShowsWhatRunsOnlyWhileItRuns() {
    Host host;
    ProgressPanel* panel = host.panel;
    QCOMPARE(panel->objectName(), QStringLiteral("progressPanel"));
    QCOMPARE(panel->bar()->objectName(), QStringLiteral("progressBar"));
    QCOMPARE(panel->cancelButton()->objectName(), QStringLiteral("progressCancel"));
    QVERIFY(!panel->isVisible());
    QVERIFY(!panel->isTicking());  // no timer while idle

    panel->start(QStringLiteral("plan"));
    QVERIFY(panel->isVisible());
    QVERIFY(panel->isTicking());
    QCOMPARE(panel->stageLabel()->text(), QStringLiteral("plan"));
    QCOMPARE(panel->bar()->maximum(), 0);  // busy until the stage reports
    QCOMPARE(panel->elapsedLabel()->text(), QStringLiteral("0 s"));

    panel->setProgress(0.34, QStringLiteral("12000 expansions"));
    QCOMPARE(panel->bar()->minimum(), 0);
    QCOMPARE(panel->bar()->maximum(), 100);
    QCOMPARE(panel->bar()->value(), 34);
    QCOMPARE(panel->textLabel()->text(), QStringLiteral("12000 expansions"));
    QCOMPARE(panel->textLabel()->toolTip(), QStringLiteral("12000 expansions"));

    panel->setProgress(-1, QStringLiteral("searching"));
    QCOMPARE(panel->bar()->minimum(), 0);
    QCOMPARE(panel->bar()->maximum(), 0);  // QProgressBar's busy indicator
    QCOMPARE(panel->textLabel()->text(), QStringLiteral("searching"));

    // The clock ticks while shown.
    QTRY_COMPARE_WITH_TIMEOUT(panel->elapsedLabel()->text(), QStringLiteral("1 s"), 3000);

    panel->finish();
    QVERIFY(!panel->isVisible());
    QVERIFY(!panel->isTicking());
    // A report that arrives after the step ended does not bring the panel back.
    panel->setProgress(0.5, QStringLiteral("late"));
    QVERIFY(!panel->isVisible());

    // A new stage starts over: the clock from zero, a busy bar, no stale report.
    panel->start(QStringLiteral("dry-run"));
    QVERIFY(panel->isVisible());
    QCOMPARE(panel->elapsedLabel()->text(), QStringLiteral("0 s"));
    QCOMPARE(panel->bar()->maximum(), 0);
    QVERIFY(panel->textLabel()->text().isEmpty());
  }

  // (a) Cancel asks by mouse and by keyboard (Tab focus, Space); it is described for
  // tooltips and screen readers.
  void cancelButtonRequestsCancel() {
    Host host;
    ProgressPanel* panel = host.panel;
    QSignalSpy spy(panel, &ProgressPanel::cancelRequested);
    panel->start(QStringLiteral("plan"));
    QToolButton* cancel = panel->cancelButton();
    QVERIFY(!cancel->toolTip().isEmpty());
    QVERIFY(!cancel->accessibleName().isEmpty());
    QVERIFY(!panel->bar()->accessibleName().isEmpty());
    QVERIFY(cancel->focusPolicy() & Qt::TabFocus);

    QTest::mouseClick(cancel, Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    cancel->setFocus(Qt::TabFocusReason);
    QTest::keyClick(cancel, Qt::Key_Space);
    QCOMPARE(spy.count(), 2);
  }

  // (b) The real window: a long planner search shows in the panel, left of the status
  // fields; its Cancel goes the STOP path and the plan attempt is recorded cancelled.
  void cancelStopsALongSearchInTheWindow() {
    pipeline::PipelineInput input = stackInput();
    input.settings.planner_time_limit = 120;  // Cancel, not the limit, ends it
    input.settings.planner_memory_mb = 1024;
    Station s(std::move(input));
    nesy::test::show_and_settle(s.window);
    ProgressPanel* panel = s.panel();
    QVERIFY(!panel->isVisible());  // the status bar does not show it while idle
    QVERIFY(!panel->isTicking());

    s.window.problemPddlDock()->editor()->setPlainText(QString::fromStdString(nesy::test::twelve_block_problem()));
    QVERIFY(s.action(ActionId::Plan)->isEnabled());
    QSignalSpy stops(s.action(ActionId::Stop), &QAction::triggered);
    QTest::mouseClick(s.button(ActionId::Plan), Qt::LeftButton);
    QVERIFY(s.controller->isBusy());

    // The planner's reports reach the panel: its stage, the expansions, a busy bar (the
    // search cannot tell how far it is).
    QTRY_VERIFY(panel->isVisible());
    QTRY_COMPARE(panel->stageLabel()->text(), QStringLiteral("plan"));
    QTRY_VERIFY2_WITH_TIMEOUT(panel->textLabel()->toolTip().contains(QLatin1String("states expanded")),
                              qPrintable(panel->textLabel()->toolTip()), 10000);
    QCOMPARE(panel->bar()->maximum(), 0);
    QVERIFY(panel->isTicking());
    QVERIFY(s.controller->isBusy());
    const QLabel* backend = s.window.operatorStatusBar()->backendLabel();
    QVERIFY(panel->mapTo(&s.window, QPoint(panel->width(), 0)).x() <= backend->mapTo(&s.window, QPoint(0, 0)).x());

    QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
    QCOMPARE(stops.count(), 1);  // the STOP action's path
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller->isBusy(), 10000);
    QVERIFY(!panel->isVisible());
    QVERIFY(!panel->isTicking());

    const auto& attempts = s.session().attempts;
    QVERIFY(!attempts.empty());
    QCOMPARE(attempts.back().stage, nesy::session::Stage::Plan);
    QVERIFY(attempts.back().cancelled);
    QCOMPARE(attempts.back().failure, std::string(pipeline::kCancelledCode));
  }
};

QTEST_MAIN(TestGuiProgress)
#include "tst_gui_progress.moc"
