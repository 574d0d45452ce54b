// The operator window walked as an operator walks it (issue: "tells the truth at every
// moment"): only input events on the widgets an operator uses — clicks on the action bar,
// typing into the goal field and the editors, Esc and the Cancel button, the dialogs'
// buttons — never calls into the controllers. After every step, what the window shows is
// compared with the core's state (checkShownIsTrue): the 3D view's cell is the pipeline's
// world, each timeline step sits on the lane of the arm that executes it in the dry run, the
// diagnostics footer counts the list's rows and the editor's underlines, Dispatch is enabled
// exactly when an unspent approval covers what is there, the camera says when its frame is
// history, and no progress indicator shows without a running stage.
#include <QAbstractButton>
#include <QApplication>
#include <QClipboard>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QToolButton>
#include <QTreeWidget>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "exec/plan_timeline.h"
#include "gui/gui_fixture.h"
#include "llm/chat.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/docks/diagnostics_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/docks/plan_timeline_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/docks/program_dock.h"
#include "widgets/docks/scene_description_dock.h"
#include "widgets/operator_status_bar.h"
#include "widgets/pddl_live_checker.h"
#include "widgets/progress_panel.h"
#include "widgets/views/code_editor.h"
#include "widgets/views/plan_timeline_view.h"
#include "widgets/views/playback_bar.h"
#include "widgets/views/scene_view_3d.h"

using nesy::test::GuiStation;
using nesy::test::SlowLlm;
using nesy::widgets::ActionId;
namespace llm = nesy::llm;
namespace pipeline = nesy::pipeline;

namespace {

// The LLM slow (SlowLlm) and the dry run's motions re-checked at 1 mm spacing, as the motion
// benchmark does: every stage lasts long enough for an operator's STOP to land inside it.
nesy::widgets::SessionDocument::ControllerFactory slowFactory(pipeline::PipelineSettings settings = {}) {
  settings.executor.verify_step = 0.001;
  return nesy::test::simulated_factory(llm::FaultRates(), settings, [](std::shared_ptr<llm::Backend> inner) {
    return std::make_shared<SlowLlm>(std::move(inner), std::chrono::milliseconds(800));
  });
}

struct Demo {
  const char* scene;
  const char* goal;
};

// What the window shows, compared with the core's state; call it whenever a step is over.
void checkShownIsTrue(GuiStation& s) {
  nesy::widgets::MainWindow& w = s.window;
  // No progress indicator without a running stage.
  QCOMPARE(!w.operatorStatusBar()->progressPanel()->isHidden(), s.busy());
  if (s.busy()) return;  // the pipeline is the worker's while a stage runs
  const pipeline::Pipeline& p = s.pipeline();

  // The 3D view: the cell as the pipeline knows it, or the dry run waiting for approval,
  // played from that cell. A dispatched dry run is not shown as if it were still to come.
  nesy::widgets::SceneView3d* view = w.sceneView();
  const bool traceShown = p.dry_run_trace().has_value() && !p.trace_dispatched();
  QCOMPARE(view->hasTrace(), traceShown);
  QVERIFY2(view->world() == p.world(), "the 3D view's cell is not the pipeline's world");

  // The timeline: each step on the lane of the arm that executes it in the dry run.
  const nesy::widgets::PlanTimelineView* timeline = w.planTimelineDock()->view();
  const auto& actions = timeline->actions();
  if (!p.current_plan()) {
    QVERIFY(actions.isEmpty());
  } else if (p.dry_run_trace()) {  // waiting, or dispatched: what the arms do or did
    const auto executed = nesy::exec::executed_timeline(*p.current_plan(), *p.dry_run_trace());
    QCOMPARE(timeline->laneNames().size(), 2);
    QCOMPARE(actions.size(), static_cast<qsizetype>(executed.size()));
    for (qsizetype i = 0; i < actions.size(); ++i) {
      const auto& e = executed[static_cast<std::size_t>(i)];
      QCOMPARE(actions[i].step, static_cast<int>(e.plan_step));
      QCOMPARE(timeline->laneNames().at(actions[i].lane),
               e.arm == "right" ? QStringLiteral("right arm") : QStringLiteral("left arm"));
    }
  } else {
    QCOMPARE(timeline->laneNames().size(), 1);  // no arm is chosen before a dry run
    for (const auto& a : actions) QCOMPARE(a.lane, 0);
  }

  // Diagnostics: one list of the problem's findings, counted in the footer, underlined.
  nesy::widgets::DiagnosticsDock* diagnostics = w.diagnosticsDock();
  nesy::widgets::ProblemPddlDock* problem = w.problemPddlDock();
  if (diagnostics->subject() == QStringLiteral("problem PDDL")) {
    QTRY_VERIFY(!problem->liveChecker()->isPending());
    const int rows = diagnostics->list()->topLevelItemCount();
    QCOMPARE(rows, static_cast<int>(problem->findings().size()));
    QCOMPARE(problem->codeEditor()->markSelections().size(), rows);
    int errors = 0, warnings = 0;
    for (const auto& d : problem->findings()) {
      errors += d.severity == "error";
      warnings += d.severity == "warning";
    }
    const QString footer = problem->checkStatusLabel()->text();
    if (!problem->editor()->toPlainText().trimmed().isEmpty()) {
      if (rows == 0) {
        QCOMPARE(footer, QStringLiteral("No problems found"));
      } else {
        QVERIFY2(footer.contains(QStringLiteral("%1 error").arg(errors)), qPrintable(footer));
        QVERIFY2(footer.contains(QStringLiteral("%1 warning").arg(warnings)), qPrintable(footer));
      }
    }
  }

  // What may run: Dispatch only on an unspent approval of exactly what is there; Approve
  // only a dry run not yet dispatched.
  QCOMPARE(s.action(ActionId::Dispatch)->isEnabled(), p.dispatch_approved());
  QCOMPARE(s.action(ActionId::Approve)->isEnabled(), p.can_run(nesy::session::Stage::Approve));
  if (p.look_stale()) {
    QVERIFY(!s.action(ActionId::Formulate)->isEnabled());
    QVERIFY(!s.action(ActionId::Plan)->isEnabled());
    QVERIFY(!s.action(ActionId::DryRun)->isEnabled());
  }
  // The camera says when its frame is of a cell that has changed since.
  QCOMPARE(w.cameraDock()->isStale(), p.look_stale());
  QCOMPARE(!w.cameraDock()->staleBanner()->isHidden(), p.look_stale());

  // A message that names a failure names its reason.
  const QString message = w.operatorStatusBar()->currentMessage();
  QVERIFY2(!message.trimmed().endsWith(QLatin1Char(':')), qPrintable(message));
}

// A click on the action's button in the action bar, the stage to its end, then the check.
void click(GuiStation& s, ActionId id) {
  s.click(id);
  if (QTest::currentTestFailed()) return;
  checkShownIsTrue(s);
}

// Approve and Dispatch ask first: the dialog's go button clicked.
void clickAndConfirm(GuiStation& s, ActionId id, const char* dialog) {
  bool seen = false;
  nesy::test::when_modal(
      QString::fromLatin1(dialog), [](QWidget* box) { nesy::test::click_box_button(box, QMessageBox::AcceptRole); },
      &seen);
  click(s, id);
  QVERIFY2(seen, dialog);
}

// Describe → Dry-run from a typed goal; every stage must succeed.
void walkToDryRun(GuiStation& s, const QString& goal) {
  s.typeGoal(goal);
  for (ActionId id : {ActionId::Describe, ActionId::Formulate, ActionId::Plan, ActionId::Translate, ActionId::DryRun}) {
    click(s, id);
    QVERIFY2(s.session().attempts.back().failure.empty(), qPrintable(s.status()));
  }
}

void approveAndDispatch(GuiStation& s) {
  clickAndConfirm(s, ActionId::Approve, "approvalSummary");
  clickAndConfirm(s, ActionId::Dispatch, "dispatchConfirmation");
}

// Waits until the running stage has reported progress, then presses the panel's Cancel.
void cancelWhenRunning(GuiStation& s) {
  nesy::widgets::ProgressPanel* panel = s.window.operatorStatusBar()->progressPanel();
  QTRY_VERIFY_WITH_TIMEOUT(!panel->isHidden(), 10000);
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  s.waitIdle();
  checkShownIsTrue(s);
}

// The position just after the first occurrence of `text` in the editor, clicked.
void clickAfter(QPlainTextEdit* editor, const QString& text) {
  const int at = static_cast<int>(editor->toPlainText().indexOf(text));
  QVERIFY2(at >= 0, qPrintable(text));
  QTextCursor cursor(editor->document());
  cursor.setPosition(at + static_cast<int>(text.size()));
  editor->ensureCursorVisible();
  const QRect r = editor->cursorRect(cursor);
  // Just left of the cursor's line: a click lands between the characters nearest to it.
  QTest::mouseClick(editor->viewport(), Qt::LeftButton, {}, r.center());
  QCOMPARE(editor->textCursor().position(), at + static_cast<int>(text.size()));
}

}  // namespace

class TestGuiAcceptance : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nesy::test::init_gui_suite();
    QVERIFY(dir_.isValid());
  }

  // Each of the paper's three demonstrations from a typed goal to "goal reached"; then a
  // second Dispatch is impossible, nothing is planned from the old look, and a new look
  // makes the window current again.
  void demoToGoalReached_data() {
    QTest::addColumn<QString>("scene");
    QTest::addColumn<QString>("goal");
    QTest::newRow("pickplace") << "pickplace" << QString::fromLatin1(nesy::test::kClosestIntoBasket);
    QTest::newRow("stack") << "stack" << QString::fromLatin1(nesy::test::kStackRedGreenBlue);
    QTest::newRow("rearrange") << "rearrange" << QString::fromLatin1(nesy::test::kAlphabetical);
  }
  void demoToGoalReached() {
    QFETCH(QString, scene);
    QFETCH(QString, goal);
    GuiStation s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene(scene.toStdString())));
    nesy::test::show_and_settle(s.window);
    checkShownIsTrue(s);
    walkToDryRun(s, goal);
    approveAndDispatch(s);
    QVERIFY2(s.session().goal_reached, qPrintable(s.status()));
    QCOMPARE(s.status(), QStringLiteral("Dispatch done: the goal is reached."));

    // The approval is spent: neither the button nor its shortcut dispatches again.
    QVERIFY(!s.action(ActionId::Dispatch)->isEnabled());
    QVERIFY(!s.button(ActionId::Dispatch)->isEnabled());
    const int attempts = static_cast<int>(s.session().attempts.size());
    QTest::mouseClick(s.button(ActionId::Dispatch), Qt::LeftButton);
    if (!s.action(ActionId::Dispatch)->shortcut().isEmpty()) {
      s.window.activateWindow();
      QTest::keySequence(&s.window, s.action(ActionId::Dispatch)->shortcut());
    }
    s.waitIdle();
    QCOMPARE(static_cast<int>(s.session().attempts.size()), attempts);
    checkShownIsTrue(s);

    // The camera's frame is history; a new look makes everything current again.
    QVERIFY(s.window.cameraDock()->isStale());
    click(s, ActionId::Describe);
    QVERIFY(!s.window.cameraDock()->isStale());
    QVERIFY(s.action(ActionId::Formulate)->isEnabled());
  }

  // The stacking demonstration with the keyboard only: the goal typed where the window puts
  // the focus, Enter for Describe and again for Formulate, Ctrl+3…Ctrl+7 for the rest, the
  // confirmations answered with Tab and Space (Enter alone would cancel them).
  void keyboardOnlyStackingDemo() {
    GuiStation s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&s.window));
    QWidget* focused = QApplication::focusWidget();
    QCOMPARE(focused, static_cast<QWidget*>(s.window.goalDock()->lineEdit()));
    QTest::keyClicks(focused, QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    const auto key = [&s](int k, Qt::KeyboardModifiers m = Qt::NoModifier) {
      // A closed dialog hands the activation back to the window (as a window manager does).
      if (QApplication::activeWindow() != &s.window) {
        s.window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&s.window));
      }
      QWidget* target = QApplication::focusWidget() != nullptr ? QApplication::focusWidget() : &s.window;
      QTest::keyClick(target, static_cast<Qt::Key>(k), m);
      s.waitIdle();
      checkShownIsTrue(s);
    };
    key(Qt::Key_Return);  // Describe
    QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Describe);
    key(Qt::Key_Return);  // Formulate (then check)
    QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Check);
    for (int k : {Qt::Key_3, Qt::Key_4, Qt::Key_5}) {
      key(k, Qt::ControlModifier);
      QVERIFY2(s.session().attempts.back().failure.empty(), qPrintable(s.status()));
    }
    QVERIFY(s.pipeline().dry_run_trace().has_value());
    // A confirmation: Enter alone cancels; Shift+Tab to the go button, Space presses it.
    const auto confirmWithKeys = [](const char* name, bool* seen) {
      nesy::test::when_modal(
          QString::fromLatin1(name),
          [](QWidget* box) {
            QWidget* focus = QApplication::focusWidget();
            QTest::keyClick(focus != nullptr ? focus : box, Qt::Key_Tab, Qt::ShiftModifier);
            QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
          },
          seen);
    };
    bool seen = false;
    nesy::test::when_modal(
        QStringLiteral("approvalSummary"),
        [](QWidget* box) {
          QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : box, Qt::Key_Return);
        },
        &seen);
    key(Qt::Key_6, Qt::ControlModifier);
    QVERIFY(seen);
    QCOMPARE(s.status(), QStringLiteral("Not approved."));
    QVERIFY(!s.pipeline().dispatch_approved());
    seen = false;
    confirmWithKeys("approvalSummary", &seen);
    key(Qt::Key_6, Qt::ControlModifier);
    QVERIFY(seen);
    QVERIFY(s.pipeline().dispatch_approved());
    seen = false;
    confirmWithKeys("dispatchConfirmation", &seen);
    key(Qt::Key_7, Qt::ControlModifier);
    QVERIFY(seen);
    QVERIFY2(s.session().goal_reached, qPrintable(s.status()));
    QCOMPARE(s.status(), QStringLiteral("Dispatch done: the goal is reached."));
  }

  // Goals as operators type them, not as the scene's catalogue words them: read by the
  // simulated model against the scene, planned, dispatched, and the cell ends as asked.
  void freeFormGoals_data() {
    QTest::addColumn<QString>("scene");
    QTest::addColumn<QString>("goal");
    QTest::addColumn<QStringList>("wanted");  // "block on", each must hold at the end
    QTest::newRow("pickplace") << "pickplace"
                               << "Drop the green block into the basket, please"
                               << QStringList{QStringLiteral("green basket")};
    QTest::newRow("stack") << "stack"
                           << "Build a tower on t3: red at the bottom, then green, then blue on top"
                           << QStringList{QStringLiteral("red t3"), QStringLiteral("green red"),
                                          QStringLiteral("blue green")};
    QTest::newRow("rearrange") << "rearrange"
                               << "Put Z on blue, X on red and Y on green"
                               << QStringList{QStringLiteral("z blue"), QStringLiteral("x red"),
                                              QStringLiteral("y green")};
  }
  void freeFormGoals() {
    QFETCH(QString, scene);
    QFETCH(QString, goal);
    QFETCH(QStringList, wanted);
    GuiStation s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene(scene.toStdString())));
    nesy::test::show_and_settle(s.window);
    walkToDryRun(s, goal);
    approveAndDispatch(s);
    QVERIFY2(s.session().goal_reached, qPrintable(s.status()));
    for (const QString& w : wanted) {
      const QStringList parts = w.split(QLatin1Char(' '));
      const nesy::world::Block* b = s.pipeline().world().block(parts[0].toStdString());
      QVERIFY(b != nullptr);
      const std::string on = parts[1].toStdString();
      // A section or the basket is a table support; a block, a block one.
      QVERIFY2(b->on == nesy::world::Support::block(on) || b->on == nesy::world::Support::table(on), qPrintable(w));
    }
  }

  // A goal the simulated model cannot read: the status bar says which words and what it
  // reads instead; nothing is re-asked, nothing offered to replan.
  void anUnreadGoalIsSaidInTheStatusBar() {
    GuiStation s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.typeGoal(QStringLiteral("stack the purple block on the red one"));
    click(s, ActionId::Describe);
    click(s, ActionId::Formulate);
    QCOMPARE(s.session().attempts.back().failure, std::string(llm::kNotUnderstood));
    QVERIFY2(s.status().startsWith(QStringLiteral("formulate failed (llm.not-understood): ")), qPrintable(s.status()));
    QVERIFY2(s.status().contains(QStringLiteral("'purple'")), qPrintable(s.status()));
    QVERIFY(!s.action(ActionId::Replan)->isEnabled());
    QCOMPARE(std::count_if(s.session().attempts.begin(), s.session().attempts.end(),
                           [](const auto& a) { return a.stage == nesy::session::Stage::Formulate; }),
             1);
  }

  // STOP during each stage an operator can catch running (the LLM's three calls, a long
  // search, the dry run with its motion planning, the dry run's playback, the dispatch),
  // then carrying on to the goal.
  void stopAtEveryStageThenCarryOn() {
    GuiStation s(dir_.path(), slowFactory());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));

    const auto stopped = [&s](const char* stage) {
      QVERIFY2(s.status().contains(QStringLiteral("stopped by the operator")), qPrintable(s.status()));
      QCOMPARE(s.session().attempts.back().failure, std::string(pipeline::kCancelledCode));
      QVERIFY2(s.status().startsWith(QString::fromLatin1(stage)), qPrintable(s.status()));
    };
    for (ActionId id : {ActionId::Describe, ActionId::Formulate}) {
      QTest::mouseClick(s.button(id), Qt::LeftButton);
      cancelWhenRunning(s);
      stopped(id == ActionId::Describe ? "describe" : "formulate");
      click(s, id);  // carrying on
      QVERIFY2(s.session().attempts.back().failure.empty(), qPrintable(s.status()));
    }
    click(s, ActionId::Plan);
    QTest::mouseClick(s.button(ActionId::Translate), Qt::LeftButton);
    // Esc is STOP too.
    QTRY_VERIFY(!s.window.operatorStatusBar()->progressPanel()->isHidden());
    QTest::keyClick(&s.window, Qt::Key_Escape);
    s.waitIdle();
    checkShownIsTrue(s);
    stopped("translate");
    click(s, ActionId::Translate);

    // The dry run plans motions for seconds: stopped after its first report.
    QTest::mouseClick(s.button(ActionId::DryRun), Qt::LeftButton);
    cancelWhenRunning(s);
    stopped("dry-run");
    QVERIFY(!s.pipeline().dry_run_trace().has_value());
    QVERIFY(!s.action(ActionId::Approve)->isEnabled());
    click(s, ActionId::DryRun);
    QVERIFY(s.pipeline().dry_run_trace().has_value());

    // Playback of the dry run: STOP stops it and says so.
    nesy::widgets::SceneView3d* view = s.window.sceneView();
    QTest::mouseClick(view->playbackBar()->playButton(), Qt::LeftButton);
    QVERIFY(view->playing());
    QTest::keyClick(&s.window, Qt::Key_Escape);
    QVERIFY(!view->playing());
    QVERIFY2(s.status().startsWith(QStringLiteral("Playback stopped")), qPrintable(s.status()));
    checkShownIsTrue(s);

    // The dispatch: stopped as soon as it reports; what moved is what the window shows.
    clickAndConfirm(s, ActionId::Approve, "approvalSummary");
    bool confirmed = false;
    nesy::test::when_modal(
        QStringLiteral("dispatchConfirmation"),
        [](QWidget* box) { nesy::test::click_box_button(box, QMessageBox::AcceptRole); }, &confirmed);
    QTest::mouseClick(s.button(ActionId::Dispatch), Qt::LeftButton);
    QVERIFY(confirmed);
    cancelWhenRunning(s);
    stopped("dispatch");
    QVERIFY(!s.session().goal_reached);
    if (s.pipeline().trace_dispatched()) {
      // Arms moved: the approval is spent and the camera must look again.
      QVERIFY(!s.action(ActionId::Dispatch)->isEnabled());
      QVERIFY(s.window.cameraDock()->isStale());
      click(s, ActionId::Describe);
      click(s, ActionId::Formulate);
      click(s, ActionId::Plan);
      click(s, ActionId::Translate);
      click(s, ActionId::DryRun);
    }
    approveAndDispatch(s);
    QVERIFY2(s.session().goal_reached, qPrintable(s.status()));
  }

  // A long search (an operator's pasted twelve-block problem) stopped by STOP.
  void stopDuringTheSearch() {
    pipeline::PipelineSettings settings;
    settings.perception_check = false;  // the pasted problem is not the camera's cell
    settings.goal_check = false;
    GuiStation s(dir_.path(), slowFactory(settings));
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    click(s, ActionId::Describe);
    click(s, ActionId::Formulate);
    QPlainTextEdit* editor = s.window.problemPddlDock()->editor();
    QTest::mouseClick(editor->viewport(), Qt::LeftButton);
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(editor, Qt::Key_Delete);
    QApplication::clipboard()->setText(QString::fromStdString(nesy::test::twelve_block_problem()));
    QTest::keyClick(editor, Qt::Key_V, Qt::ControlModifier);  // pasted
    QCOMPARE(editor->toPlainText(), QString::fromStdString(nesy::test::twelve_block_problem()));
    QTest::mouseClick(s.button(ActionId::Plan), Qt::LeftButton);
    QTRY_VERIFY(!s.window.operatorStatusBar()->progressPanel()->isHidden());
    QTRY_VERIFY_WITH_TIMEOUT(
        s.window.operatorStatusBar()->progressPanel()->textLabel()->text().contains(QStringLiteral("expanded")), 20000);
    QTest::mouseClick(s.window.operatorStatusBar()->progressPanel()->cancelButton(), Qt::LeftButton);
    s.waitIdle();
    checkShownIsTrue(s);
    QVERIFY2(s.status().startsWith(QStringLiteral("plan stopped by the operator")), qPrintable(s.status()));
    QVERIFY(!s.pipeline().current_plan().has_value());
  }

  // A typo typed into the problem: the live check finds it (footer, list and underline
  // agree); Edit applies it without a stage left "running"; Plan checks it and says why it
  // fails; the fix typed, Plan again plans.
  void editLiveCheckEditPlan() {
    GuiStation s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.typeGoal(QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    click(s, ActionId::Describe);
    click(s, ActionId::Formulate);
    QVERIFY(s.pipeline().problem_checked());

    QPlainTextEdit* editor = s.window.problemPddlDock()->editor();
    s.window.problemPddlDock()->raise();
    clickAfter(editor, QStringLiteral("(on-table red"));
    QTest::keyClicks(editor, QStringLiteral("x"));
    QTRY_COMPARE(s.window.problemPddlDock()->findings().size(), std::size_t{1});
    checkShownIsTrue(s);
    QCOMPARE(s.window.problemPddlDock()->findings().front().code, std::string("pddl.check.unknown-object"));

    click(s, ActionId::Edit);  // applied as the operator's problem
    QVERIFY(s.window.operatorStatusBar()->progressPanel()->isHidden());
    QTest::qWait(600);  // the edit's queued notices have arrived: still nothing "running"
    checkShownIsTrue(s);

    click(s, ActionId::Plan);
    QVERIFY2(s.status().startsWith(QStringLiteral("check failed (")), qPrintable(s.status()));
    QVERIFY(s.status().contains(QStringLiteral("redx")));
    QVERIFY(!s.action(ActionId::Plan)->isEnabled());  // a failed check waits for a fix

    clickAfter(editor, QStringLiteral("(on-table redx"));
    QTest::keyClick(editor, Qt::Key_Backspace);
    QTRY_VERIFY(s.window.problemPddlDock()->findings().empty());
    checkShownIsTrue(s);
    click(s, ActionId::Plan);
    QVERIFY2(s.pipeline().current_plan().has_value(), qPrintable(s.status()));
  }

  // Save As, New (nothing of the old session is left in any dock), typed work that is not
  // applied makes quitting ask, reopening brings the saved session back.
  void newSaveAsQuitReopen() {
    const QString file = dir_.filePath(QStringLiteral("walked.nesy"));
    GuiStation s(dir_.path());
    s.prompts().path = [&file](bool) { return file; };
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    walkToDryRun(s, QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    const std::string problem = s.session().problem;
    s.window.activateWindow();
    QCOMPARE(s.action(ActionId::SaveAs)->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    QTest::keySequence(&s.window, s.action(ActionId::SaveAs)->shortcut());
    QTRY_VERIFY(QFileInfo::exists(file));
    QVERIFY(!s.window.isWindowModified());

    QVERIFY(QTest::qWaitForWindowActive(&s.window));
    QTest::keySequence(&s.window, QKeySequence::New);
    s.waitIdle();
    QVERIFY(s.session().attempts.empty());
    QVERIFY(s.window.goalDock()->lineEdit()->text().isEmpty());
    QVERIFY(s.window.sceneDescriptionDock()->editor()->toPlainText().isEmpty());
    QVERIFY(s.window.problemPddlDock()->editor()->toPlainText().isEmpty());
    QVERIFY(s.window.programDock()->editor()->toPlainText().isEmpty());
    QVERIFY(s.window.planTimelineDock()->view()->actions().isEmpty());
    QVERIFY(!s.window.sceneView()->hasTrace());
    QVERIFY(s.window.diagnosticsDock()->list()->topLevelItemCount() == 0);
    checkShownIsTrue(s);

    // Typed, not applied: quitting asks (and Cancel keeps the window).
    QTest::mouseClick(s.window.problemPddlDock()->editor()->viewport(), Qt::LeftButton);
    QTest::keyClicks(s.window.problemPddlDock()->editor(), QStringLiteral("(define"));
    bool asked = false;
    nesy::test::when_modal(
        QStringLiteral("unsavedChangesBox"),
        [](QWidget* box) { nesy::test::click_box_button(box, QMessageBox::RejectRole); }, &asked);
    QVERIFY(!s.window.close());
    QVERIFY(asked);

    // Quit, discarding the typed text (Ctrl+Q): the window closes.
    bool discarded = false;
    nesy::test::when_modal(
        QStringLiteral("unsavedChangesBox"),
        [](QWidget* box) { nesy::test::click_box_button(box, QMessageBox::DestructiveRole); }, &discarded);
    s.window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&s.window));
    QCOMPARE(s.action(ActionId::Quit)->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Q));
    QTest::keySequence(&s.window, s.action(ActionId::Quit)->shortcut());
    QVERIFY(discarded);
    QTRY_VERIFY(!s.window.isVisible());

    // A new window reopens it (Ctrl+O): the saved session, whole.
    GuiStation r(dir_.path());
    r.prompts().path = [&file](bool) { return file; };
    QVERIFY(r.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(r.window);
    r.window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&r.window));
    QTest::keySequence(&r.window, QKeySequence::Open);
    QTRY_COMPARE(r.document.path(), file);
    r.waitIdle();
    QCOMPARE(r.session().problem, problem);
    QCOMPARE(r.window.problemPddlDock()->editor()->toPlainText(), QString::fromStdString(problem));
    QCOMPARE(r.window.goalDock()->lineEdit()->text(), QString::fromLatin1(nesy::test::kStackRedGreenBlue));
    checkShownIsTrue(r);
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(TestGuiAcceptance)
#include "tst_gui_acceptance.moc"
