// The operator window through a whole session (issue 9's bar), driven with mouse and
// keyboard under -platform offscreen: the stacking scene; Describe; Formulate with the
// simulator injecting a syntax error, underlined on its line and listed; Replan; Plan (8
// actions in two lanes); Translate; Dry-run; Approve; Dispatch (confirmed in its dialog)
// to the simulated cell, which ends in the goal; Save; and the file reopened in a fresh
// window with every artifact and attempt restored. Also: closing with unsaved work asks,
// the autosave is offered back, undo and redo of the operator's edits, the goal history.
#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <vector>

#include "exec/plan_timeline.h"
#include "gui/gui_fixture.h"
#include "llm/fault.h"
#include "llm/simulated_backend.h"
#include "session/session_file.h"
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
#include "widgets/docks/sections_dock.h"
#include "widgets/main_window.h"
#include "widgets/operator_controller.h"
#include "widgets/pipeline_controller.h"
#include "widgets/session_document.h"
#include "widgets/views/code_editor.h"
#include "widgets/views/plan_timeline_view.h"
#include "widgets/views/scene_view_3d.h"

using nesy::widgets::ActionId;
using nesy::widgets::DocumentPrompts;
using nesy::widgets::MainWindow;
using nesy::widgets::PipelineController;
using nesy::widgets::SessionDocument;
namespace llm = nesy::llm;
namespace pipeline = nesy::pipeline;
namespace session = nesy::session;

namespace {

const char* const kGoal = nesy::test::kStackOnTheRight;

// One operator station whose simulated LLM always drops a ')' from its first problem and
// always repairs it.
struct Station : nesy::test::GuiStation {
  explicit Station(const QString& dir) : GuiStation(dir, nesy::test::simulated_factory(syntaxFaults())) {}

  static llm::FaultRates syntaxFaults() {
    llm::FaultRates rates;
    rates.set(llm::FaultKind::UnbalancedParens, 1.0);
    return rates;
  }
};

// The real file dialog comes up named, in Qt's own (not the platform's) form; the test
// closes it and answers through the document's prompts instead: whether a typed
// Return accepts depends on how far the dialog's threaded file-system model has got.
void cancelFileDialog(QWidget* widget, QFileDialog::AcceptMode mode) {
  auto* dialog = qobject_cast<QFileDialog*>(widget);
  QVERIFY(dialog != nullptr);
  QVERIFY(dialog->testOption(QFileDialog::DontUseNativeDialog));
  QCOMPARE(dialog->acceptMode(), mode);
  dialog->reject();
}

int lineOf(const QTextEdit::ExtraSelection& selection) {
  QTextCursor start = selection.cursor;
  start.setPosition(selection.cursor.selectionStart());
  return start.blockNumber() + 1;
}

}  // namespace

class TestGuiOperatorSession : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nesy::test::init_gui_suite();
    QVERIFY(dir_.isValid());
  }

  void wholeSessionSavedAndReopened() {
    const QString file = dir_.filePath(QStringLiteral("stack-session.nesy"));
    session::Session saved;
    {
      Station s(dir_.path());
      QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
      nesy::test::show_and_settle(s.window);
      QCOMPARE(s.window.windowTitle(), QStringLiteral("NeSyPlan — untitled[*]"));

      // The goal, typed and submitted.
      QLineEdit* goal = s.window.goalDock()->lineEdit();
      QTest::mouseClick(goal, Qt::LeftButton);
      QTest::keyClicks(goal, QString::fromLatin1(kGoal));
      // Enter goes on with the goal: nothing is described yet, so Describe runs.
      QTest::keyClick(goal, Qt::Key_Return);
      QTRY_VERIFY_WITH_TIMEOUT(!s.controller().isBusy(), nesy::test::kGuiStageTimeoutMs);
      QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Describe);
      QVERIFY(!s.session().description.empty());
      QVERIFY(s.window.isWindowModified());

      // Formulate: the simulator's problem lacks a ')'; the check says where.
      s.click(ActionId::Formulate);
      const session::Attempt& check = s.session().attempts.back();
      QCOMPARE(check.stage, nesy::session::Stage::Check);
      QCOMPARE(check.failure, std::string("problem.syntax"));
      QVERIFY(!check.diagnostics.empty());
      const session::Diagnostic& d = check.diagnostics.front();
      QVERIFY(d.line > 0);
      // The diagnostics list shows it at its line...
      QTreeWidget* list = s.window.diagnosticsDock()->list();
      QVERIFY(list->topLevelItemCount() >= 1);
      QTreeWidgetItem* row = list->topLevelItem(0);
      QCOMPARE(row->text(nesy::widgets::DiagnosticsDock::SeverityColumn), QStringLiteral("error"));
      QCOMPARE(row->text(nesy::widgets::DiagnosticsDock::CodeColumn), QString::fromStdString(d.code));
      QVERIFY2(row->text(nesy::widgets::DiagnosticsDock::LocationColumn).startsWith(QString::number(d.line) + ":"),
               qPrintable(row->text(nesy::widgets::DiagnosticsDock::LocationColumn)));
      // ...and the PDDL editor underlines that line of the problem it shows.
      nesy::widgets::CodeEditor* editor = s.window.problemPddlDock()->codeEditor();
      QCOMPARE(editor->toPlainText(), QString::fromStdString(s.session().problem));
      QVERIFY(!editor->markSelections().isEmpty());
      QCOMPARE(lineOf(editor->markSelections().constFirst()), d.line);
      // The live re-check runs after its debounce; the check's underline stays.
      QTest::qWait(2 * 400 + 200);
      QVERIFY(!editor->markSelections().isEmpty());
      QCOMPARE(lineOf(editor->markSelections().constFirst()), d.line);
      QCOMPARE(editor->markSelections().constFirst().format.underlineStyle(), QTextCharFormat::WaveUnderline);
      // Clicking the diagnostic puts the cursor on its line.
      editor->moveCursor(QTextCursor::Start);
      QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(row).center());
      QCOMPARE(editor->textCursor().blockNumber() + 1, d.line);

      // Replan: the fix prompt carries the diagnostics; the repaired problem checks.
      QVERIFY(s.action(ActionId::Replan)->isEnabled());
      s.click(ActionId::Replan);
      QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Check);
      QVERIFY(s.session().attempts.back().failure.empty());
      QVERIFY(editor->markSelections().isEmpty());

      s.click(ActionId::Plan);
      // Before a dry run no arm is chosen: the plan in order on one lane that says so.
      const auto& timeline = s.window.planTimelineDock()->view()->actions();
      QCOMPARE(timeline.size(), 8);
      QCOMPARE(s.window.planTimelineDock()->view()->laneNames().size(), 1);
      for (const auto& a : timeline) QCOMPARE(a.lane, 0);

      s.click(ActionId::Translate);
      s.click(ActionId::DryRun);
      QVERIFY(s.session().attempts.back().failure.empty());
      // After it, each step on the lane of the arm that executed it in the dry run.
      QCOMPARE(s.window.planTimelineDock()->view()->laneNames().size(), 2);
      const auto executed = nesy::exec::executed_timeline(*s.controller().pipeline().current_plan(),
                                                          *s.controller().pipeline().dry_run_trace());
      QCOMPARE(timeline.size(), static_cast<qsizetype>(executed.size()));
      for (qsizetype i = 0; i < timeline.size(); ++i)
        QCOMPARE(timeline[i].lane, executed[static_cast<std::size_t>(i)].arm == "right" ? 1 : 0);
      // Approve shows the summary first (read, then accepted: a failed check inside the
      // handler would leave the dialog open).
      bool summarised = false;
      QString summary;
      nesy::test::when_modal(
          QStringLiteral("approvalSummary"),
          [&summary](QWidget* w) {
            auto* box = qobject_cast<QMessageBox*>(w);
            if (box == nullptr) return;
            summary = box->informativeText();
            for (QAbstractButton* b : box->buttons())
              if (box->buttonRole(b) == QMessageBox::AcceptRole) QTest::mouseClick(b, Qt::LeftButton);
          },
          &summarised);
      s.click(ActionId::Approve);
      QVERIFY(summarised);
      QVERIFY2(summary.contains(QStringLiteral("8 steps")), qPrintable(summary));
      QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Approve);
      QCOMPARE(s.session().approvals.size(), std::size_t{1});

      // Dispatch asks first, naming the target.
      bool asked = false;
      QString question;
      nesy::test::when_modal(
          QStringLiteral("dispatchConfirmation"),
          [&question](QWidget* w) {
            auto* box = qobject_cast<QMessageBox*>(w);
            if (box == nullptr) return;
            question = box->text();
            for (QAbstractButton* b : box->buttons())
              if (box->buttonRole(b) == QMessageBox::AcceptRole) QTest::mouseClick(b, Qt::LeftButton);
          },
          &asked);
      s.click(ActionId::Dispatch);
      QVERIFY(asked);
      QVERIFY2(question.contains(QStringLiteral("simulated cell")), qPrintable(question));
      QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Dispatch);
      QVERIFY(s.session().attempts.back().failure.empty());
      QVERIFY(s.session().goal_reached);
      QVERIFY(s.session().final_world.has_value());

      // Save: Ctrl+S on an untitled session asks where.
      QVERIFY(s.window.isWindowModified());
      s.activate();  // the confirmation dialog had the focus
      bool askedWhere = false;
      nesy::test::when_modal(
          QStringLiteral("saveSessionDialog"), [](QWidget* w) { cancelFileDialog(w, QFileDialog::AcceptSave); },
          &askedWhere);
      QTest::keyClick(&s.window, Qt::Key_S, Qt::ControlModifier);
      QVERIFY(askedWhere);
      QVERIFY(s.window.isWindowModified());  // cancelled: nothing written
      QVERIFY(!QFileInfo::exists(file));
      s.prompts().path = [file](bool saving) { return saving ? file : QString(); };
      s.activate();
      QTest::keyClick(&s.window, Qt::Key_S, Qt::ControlModifier);
      QTRY_VERIFY(!s.window.isWindowModified());
      QCOMPARE(s.document.path(), file);
      QCOMPARE(s.window.windowTitle(), QStringLiteral("NeSyPlan — stack-session.nesy[*]"));
      QVERIFY(QFileInfo::exists(file));
      saved = s.session();
      QVERIFY(s.document.recentFiles().contains(QFileInfo(file).absoluteFilePath()));
    }

    // A fresh window opens it (Ctrl+O, the file dialog) and finds everything.
    Station r(dir_.path());
    QVERIFY(r.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(r.window);
    r.activate();
    bool askedWhich = false;
    nesy::test::when_modal(
        QStringLiteral("openSessionDialog"), [](QWidget* w) { cancelFileDialog(w, QFileDialog::AcceptOpen); },
        &askedWhich);
    QTest::keyClick(&r.window, Qt::Key_O, Qt::ControlModifier);
    QVERIFY(askedWhich);
    QVERIFY(r.document.path().isEmpty());
    r.prompts().path = [file](bool saving) { return saving ? QString() : file; };
    r.activate();
    QTest::keyClick(&r.window, Qt::Key_O, Qt::ControlModifier);
    QTRY_COMPARE(r.document.path(), file);
    QTRY_VERIFY_WITH_TIMEOUT(!r.controller().isBusy(), nesy::test::kGuiStageTimeoutMs);
    QCOMPARE(r.session().attempts, saved.attempts);
    QCOMPARE(r.session().description, saved.description);
    QCOMPARE(r.session().problem, saved.problem);
    QCOMPARE(r.session().plan, saved.plan);
    QCOMPARE(r.session().program, saved.program);
    QCOMPARE(r.session().approvals, saved.approvals);
    QCOMPARE(r.session().log, saved.log);
    QCOMPARE(r.session().final_world, saved.final_world);
    QVERIFY(r.session().goal_reached);
    QCOMPARE(r.window.goalDock()->lineEdit()->text(), QString::fromLatin1(kGoal));
    QCOMPARE(r.window.sceneDescriptionDock()->editor()->toPlainText(), QString::fromStdString(saved.description));
    QCOMPARE(r.window.problemPddlDock()->editor()->toPlainText(), QString::fromStdString(saved.problem));
    QCOMPARE(r.window.programDock()->editor()->toPlainText(), QString::fromStdString(saved.program));
    QCOMPARE(r.window.planTimelineDock()->view()->actions().size(), 8);
    QCOMPARE(r.window.windowTitle(), QStringLiteral("NeSyPlan — stack-session.nesy[*]"));
    QVERIFY(!r.window.isWindowModified());
    // The session was dispatched: its perception is of the cell before, so nothing is
    // planned until the camera looks again (trajectories are not saved, the approval is
    // history). After a new look it plans again.
    QVERIFY(r.window.cameraDock()->isStale());
    QVERIFY(!r.action(ActionId::Translate)->isEnabled());
    QVERIFY(!r.action(ActionId::DryRun)->isEnabled());
    QVERIFY(!r.action(ActionId::Dispatch)->isEnabled());
    QVERIFY(r.action(ActionId::Describe)->isEnabled());
    QTest::mouseClick(r.button(ActionId::Describe), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!r.controller().isBusy(), nesy::test::kGuiStageTimeoutMs);
    QVERIFY(!r.window.cameraDock()->isStale());
    QVERIFY(r.action(ActionId::Formulate)->isEnabled());
  }

  // Closing with unsaved work asks; Cancel keeps the window, Discard closes it.
  void closingWithUnsavedWorkAsks() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.click(ActionId::Describe);
    QVERIFY(s.window.isWindowModified());
    bool asked = false;
    nesy::test::when_modal(
        QStringLiteral("unsavedChangesBox"), [](QWidget* w) { nesy::test::click_box_button(w, QMessageBox::Cancel); },
        &asked);
    QVERIFY(!s.window.close());
    QVERIFY(asked);
    QVERIFY(s.window.isVisible());
    asked = false;
    nesy::test::when_modal(
        QStringLiteral("unsavedChangesBox"), [](QWidget* w) { nesy::test::click_box_button(w, QMessageBox::Discard); },
        &asked);
    QVERIFY(s.window.close());
    QVERIFY(asked);
    QVERIFY(s.document.pendingRecovery().isEmpty());  // discarded work leaves no recovery file
  }

  // New with unsaved work asks through the document's prompts, no dialog in between: Cancel
  // keeps the session as it is, Discard starts a fresh one; typed, unapplied text is said.
  void newWithUnsavedWorkAsksThePrompts() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.click(ActionId::Describe);
    QVERIFY(s.document.isModified());
    const std::vector<session::Attempt> before = s.session().attempts;
    QList<bool> asked;   // unapplied edits, as each question said
    bool modal = false;  // whether a dialog was up while it was asked
    DocumentPrompts::Unsaved answer = DocumentPrompts::Unsaved::Cancel;
    s.prompts().unsaved = [&asked, &modal, &answer](bool unapplied) {
      asked << unapplied;
      modal = modal || QApplication::activeModalWidget() != nullptr;
      return answer;
    };

    s.action(ActionId::New)->trigger();
    QCOMPARE(asked, QList<bool>{false});
    QCOMPARE(s.session().attempts, before);
    QVERIFY(s.document.isModified());
    QVERIFY(s.window.isWindowModified());

    s.window.problemPddlDock()->editor()->appendPlainText(QStringLiteral("; typed, not applied"));
    s.action(ActionId::New)->trigger();
    QCOMPARE(asked, (QList<bool>{false, true}));
    QCOMPARE(s.session().attempts, before);

    answer = DocumentPrompts::Unsaved::Discard;
    s.action(ActionId::New)->trigger();
    QCOMPARE(asked, (QList<bool>{false, true, true}));
    s.waitIdle();
    QVERIFY(s.session().attempts.empty());
    QVERIFY(!s.document.isModified());
    QVERIFY(s.window.problemPddlDock()->editor()->toPlainText().isEmpty());
    QCOMPARE(s.status(), QStringLiteral("Ready"));  // not the last session's "describe done."
    // Nothing to ask about now.
    s.action(ActionId::New)->trigger();
    QCOMPARE(asked.size(), 3);
    QVERIFY(!modal);
  }

  // A session that cannot be written or read is reported through the prompts, and nothing
  // changes: the path, the unsaved mark, the session.
  void failuresAreToldThroughThePrompts() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.click(ActionId::Describe);
    QList<DocumentPrompts::Failure> failures;
    QStringList messages;
    s.prompts().failure = [&failures, &messages](DocumentPrompts::Failure f, const QString& m) {
      failures << f;
      messages << m;
    };
    QVERIFY(!s.document.saveAs(dir_.filePath(QStringLiteral("no-such-folder/x.nesy"))));
    QCOMPARE(failures, QList<DocumentPrompts::Failure>{DocumentPrompts::Failure::Save});
    QVERIFY(!messages.constFirst().isEmpty());
    QVERIFY(s.document.path().isEmpty());
    QVERIFY(s.document.isModified());

    const QString damaged = dir_.filePath(QStringLiteral("damaged.nesy"));
    {
      QFile file(damaged);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("{ not a session");
    }
    const std::size_t attempts = s.session().attempts.size();
    QVERIFY(!s.document.open(damaged, false));
    QCOMPARE(failures.size(), 2);
    QCOMPARE(failures.at(1), DocumentPrompts::Failure::Open);
    QVERIFY2(messages.at(1).contains(QStringLiteral("damaged.nesy")), qPrintable(messages.at(1)));
    QVERIFY(s.document.path().isEmpty());
    QCOMPARE(s.session().attempts.size(), attempts);
  }

  // The undo stack is the document's: the wiring pushes onto it, saving marks it clean, and
  // a new session empties it (its commands spoke to the controller that went).
  void theUndoStackIsTheDocuments() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    QUndoStack& stack = s.document.undoStack();
    QCOMPARE(stack.count(), 0);
    s.click(ActionId::Describe);
    QPlainTextEdit* editor = s.window.sceneDescriptionDock()->editor();
    editor->moveCursor(QTextCursor::End);
    QTest::keyClicks(editor, QStringLiteral(" The basket is empty."));
    s.click(ActionId::Edit);
    nesy::test::settle();  // the edit's queued notices delivered: a later one would mark it again
    QCOMPARE(stack.count(), 1);
    QVERIFY(!stack.isClean());
    QCOMPARE(s.action(ActionId::Undo)->isEnabled(), stack.canUndo());

    const QString file = dir_.filePath(QStringLiteral("undo-clean.nesy"));
    QVERIFY(s.document.saveAs(file));
    QVERIFY(stack.isClean());
    QVERIFY(!s.document.isModified());
    // Undone after the save: the history grew, so the session is not the saved one.
    s.action(ActionId::Undo)->trigger();
    QVERIFY(!stack.isClean());
    QTRY_VERIFY(s.document.isModified());

    s.prompts().unsaved = [](bool) { return DocumentPrompts::Unsaved::Discard; };
    s.action(ActionId::New)->trigger();
    s.waitIdle();
    QCOMPARE(stack.count(), 0);
    QVERIFY(!s.action(ActionId::Undo)->isEnabled());
    QVERIFY(!s.action(ActionId::Redo)->isEnabled());
  }

  // The autosave is offered after a run that did not end cleanly, and restores the session.
  void autosaveIsRecoveredAfterACrash() {
    QTemporaryDir crashDir;
    std::vector<session::Attempt> attempts;
    {
      Station s(crashDir.path());
      QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
      nesy::test::show_and_settle(s.window);
      s.click(ActionId::Describe);
      QTRY_VERIFY(!s.document.pendingRecovery().isEmpty());  // autosaved when the stage ended
      attempts = s.session().attempts;
      // No close, no save: the station is torn down as a crash would leave it.
    }
    Station r(crashDir.path());
    QVERIFY(r.document.start(nesy::test::shipped_scene("stack")));
    QVERIFY(!r.document.pendingRecovery().isEmpty());
    QVERIFY(r.document.recover());
    QTRY_VERIFY_WITH_TIMEOUT(!r.controller().isBusy(), nesy::test::kGuiStageTimeoutMs);
    QCOMPARE(r.session().attempts, attempts);
    QVERIFY(r.document.isModified());
    QVERIFY(r.document.path().isEmpty());  // it was never saved: still untitled
    QVERIFY(!r.document.recentFiles().contains(r.document.recoveryPath()));
  }

  // An edit applied with Edit is an attempt; Undo applies the text it replaced, Redo again.
  void undoAndRedoOperatorEdits() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.click(ActionId::Describe);
    const std::string original = s.session().description;
    QVERIFY(!s.action(ActionId::Undo)->isEnabled());
    QPlainTextEdit* editor = s.window.sceneDescriptionDock()->editor();
    editor->moveCursor(QTextCursor::End);
    QTest::keyClicks(editor, QStringLiteral(" The basket is empty."));
    QVERIFY(s.action(ActionId::Edit)->isEnabled());
    QTest::keyClick(&s.window, Qt::Key_E, Qt::ControlModifier);
    QCOMPARE(s.session().description, original + " The basket is empty.");
    QVERIFY(s.session().attempts.back().edited_by_operator);
    QVERIFY(s.action(ActionId::Undo)->isEnabled());
    QVERIFY(s.action(ActionId::Undo)->text().contains(QStringLiteral("description")));
    const std::size_t attempts = s.session().attempts.size();
    s.action(ActionId::Undo)->trigger();
    QCOMPARE(s.session().description, original);
    QCOMPARE(editor->toPlainText(), QString::fromStdString(original));
    QCOMPARE(s.session().attempts.size(), attempts + 1);  // history only grows
    QVERIFY(s.action(ActionId::Redo)->isEnabled());
    s.action(ActionId::Redo)->trigger();
    QCOMPARE(s.session().description, original + " The basket is empty.");

    // The goal: each submitted goal is an edit of its own.
    QLineEdit* goal = s.window.goalDock()->lineEdit();
    // (Enter also starts the next stage on it: waited for.)
    goal->setText(QStringLiteral("first goal"));
    QTest::keyClick(goal, Qt::Key_Return);
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller().isBusy(), nesy::test::kGuiStageTimeoutMs);
    goal->setText(QStringLiteral("second goal"));
    QTest::keyClick(goal, Qt::Key_Return);
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller().isBusy(), nesy::test::kGuiStageTimeoutMs);
    s.action(ActionId::Undo)->trigger();
    QCOMPARE(goal->text(), QStringLiteral("first goal"));
    QCOMPARE(s.controller().goal(), QStringLiteral("first goal"));
  }

  // A section recalibrated in the sections dock, by keyboard: the cell moves in the pipeline,
  // the 3D view and the dock; undo moves it back. A move out of the arms' reach is refused
  // with its reason and leaves nothing to undo.
  void sectionMovesAreUndoable() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.window.goalDock()->lineEdit()->setText(QString::fromLatin1(kGoal));
    s.click(ActionId::Describe);
    nesy::widgets::SectionsDock* dock = s.window.sectionsDock();
    dock->show();
    dock->raise();
    QTableWidget* table = dock->table();
    const nesy::world::World& world = s.controller().pipeline().world();
    QCOMPARE(table->rowCount(), static_cast<int>(world.cell.sections.size()));
    // The row of the section the tower stands on lists its blocks, bottom to top.
    int row = -1;
    for (int r = 0; r < table->rowCount(); ++r)
      if (!world.tower(table->item(r, 0)->text().toStdString()).empty()) row = r;
    QVERIFY(row >= 0);
    const std::string section = table->item(row, 0)->text().toStdString();
    const std::vector<std::string> tower = world.tower(section);
    QVERIFY(table->item(row, nesy::widgets::SectionsDock::BlocksColumn)
                ->text()
                .startsWith(QString::fromStdString(tower.front())));
    const double x0 = world.cell.section(section)->pose.position.x;
    const double y0 = world.cell.section(section)->pose.position.y;

    // Type the new x into the cell's editor: F2, select all, type, Return.
    const auto typeInto = [&](int r, int column, const QString& value) {
      table->setFocus();
      table->setCurrentCell(r, column);
      QTest::keyClick(table, Qt::Key_F2);
      QWidget* editor = QApplication::focusWidget();
      QVERIFY(editor != nullptr && editor->objectName() == QStringLiteral("sectionPositionEditor"));
      QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
      QTest::keyClicks(editor, value);
      QTest::keyClick(editor, Qt::Key_Return);
    };
    const double x1 = x0 - 0.02;
    typeInto(row, nesy::widgets::SectionsDock::XColumn, QString::number(x1, 'f', 3));
    // The delegate commits an editor's value once the event loop runs again.
    QTRY_COMPARE(s.controller().pipeline().world().cell.section(section)->pose.position.x, x1);
    QCOMPARE(s.controller().pipeline().world().cell.section(section)->pose.position.y, y0);
    QCOMPARE(s.window.sceneView()->world().cell.section(section)->pose.position.x, x1);
    QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Perceive);
    QVERIFY(s.session().attempts.back().edited_by_operator);
    QVERIFY(s.action(ActionId::Undo)->text().contains(QStringLiteral("Move section")));
    QVERIFY(!dock->messageLabel()->isVisible());

    // Out of both arms' reach: refused, said, set back; the undo step is still the move.
    const std::size_t attempts = s.session().attempts.size();
    table->item(row, nesy::widgets::SectionsDock::XColumn)->setData(Qt::EditRole, 2.0);
    QCOMPARE(s.session().attempts.size(), attempts);
    QVERIFY(dock->messageLabel()->isVisible());
    QVERIFY2(dock->messageLabel()->text().contains(QStringLiteral("reach")), qPrintable(dock->messageLabel()->text()));
    QCOMPARE(table->item(row, nesy::widgets::SectionsDock::XColumn)->data(Qt::EditRole).toDouble(), x1);
    QCOMPARE(table->item(row, nesy::widgets::SectionsDock::YColumn)->data(Qt::EditRole).toDouble(), y0);
    QCOMPARE(s.controller().pipeline().world().cell.section(section)->pose.position.x, x1);

    // Undo: back where it stood, in the pipeline, the dock and the 3D view; redo again.
    s.activate();
    QTest::keyClick(&s.window, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(s.controller().pipeline().world().cell.section(section)->pose.position.x, x0);
    QCOMPARE(table->item(row, nesy::widgets::SectionsDock::XColumn)->data(Qt::EditRole).toDouble(), x0);
    QCOMPARE(s.window.sceneView()->world().cell.section(section)->pose.position.x, x0);
    s.action(ActionId::Redo)->trigger();
    QCOMPARE(s.controller().pipeline().world().cell.section(section)->pose.position.x, x1);
    // Saved with the session (a reopened pipeline's cell: tst_pipeline_resume).
    QCOMPARE(s.session().scene.world.cell.section(section)->pose.position.x, x1);
  }

  // The docks act on each other: the pending feedback is edited before Replan; an earlier
  // problem is reverted to (and the revert undone); a detection is deleted (and undone); a
  // timeline action previews its end state in the 3D view, whose playback marks the
  // timeline and the program line.
  void docksWorkTogether() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    s.window.goalDock()->lineEdit()->setText(QString::fromLatin1(kGoal));
    s.click(ActionId::Describe);
    s.click(ActionId::Formulate);
    QCOMPARE(s.session().attempts.back().failure, std::string("problem.syntax"));
    int broken = 0;
    for (const session::Attempt& a : s.session().attempts)
      if (a.stage == nesy::session::Stage::Formulate) broken = a.number;
    const std::string brokenText = s.session().problem;

    // Feedback: shown before it is sent, edited, sent.
    nesy::widgets::AttemptsDock* attempts = s.window.attemptsDock();
    QVERIFY(attempts->hasPendingFeedback());
    QCOMPARE(attempts->pendingFeedback(), s.controller().pendingFeedback(session::Stage::Formulate));
    const QString mine = QStringLiteral("Count the parentheses of :init again; one is missing.");
    attempts->pendingFeedbackEditor()->setPlainText(mine);
    QVERIFY(attempts->useFeedbackButton()->isEnabled());
    // click(), not a mouse event at its place: the bottom dock may put it under the window's edge.
    attempts->useFeedbackButton()->click();
    QCOMPARE(s.controller().pendingFeedback(session::Stage::Formulate), mine);
    s.click(ActionId::Replan);
    const auto& all = s.session().attempts;
    QCOMPARE(all[all.size() - 2].stage, nesy::session::Stage::Formulate);
    QCOMPARE(QString::fromStdString(all[all.size() - 2].feedback), mine);
    QVERIFY(all.back().failure.empty());
    const std::string repaired = s.session().problem;

    // Revert to the broken problem from the history, then undo it.
    attempts->selectAttempt(broken);
    QVERIFY(attempts->revertAction()->isEnabled());
    attempts->revertAction()->trigger();
    QCOMPARE(s.session().problem, brokenText);
    QVERIFY(s.session().attempts.back().edited_by_operator);
    QVERIFY(!s.controller().pipeline().problem_checked());
    QVERIFY(s.action(ActionId::Plan)->isEnabled());  // the reverted text is checked first
    s.action(ActionId::Undo)->trigger();
    QCOMPARE(s.session().problem, repaired);
    // The undo is an edit too: check and plan it.
    s.click(ActionId::Plan);
    QVERIFY(s.controller().pipeline().current_plan().has_value());

    // Delete the first detection in the camera dock, then undo.
    const std::size_t seen = s.controller().pipeline().perception()->detections.size();
    // The dock shows the images the worker made of the perception.
    const nesy::widgets::CameraFrameView* frame = s.window.cameraDock()->frameView();
    QVERIFY(!frame->frame().isNull());
    QCOMPARE(static_cast<std::size_t>(frame->boxes().size()), seen);
    const QString second = frame->boxes().at(1).label;
    emit s.window.cameraDock()->detectionDeleted(0);
    QCOMPARE(s.controller().pipeline().perception()->detections.size(), seen - 1);
    QCOMPARE(static_cast<std::size_t>(frame->boxes().size()), seen - 1);
    QCOMPARE(frame->boxes().at(0).label, second);
    QCOMPARE(s.session().attempts.back().stage, nesy::session::Stage::Perceive);
    QVERIFY(s.action(ActionId::Undo)->text().contains(QStringLiteral("Delete detection")));
    s.action(ActionId::Undo)->trigger();
    QCOMPARE(s.controller().pipeline().perception()->detections.size(), seen);
    QCOMPARE(static_cast<std::size_t>(frame->boxes().size()), seen);

    // Plan again (the detection edit wanted a new check), translate, dry-run.
    s.click(ActionId::Plan);
    s.click(ActionId::Translate);
    s.click(ActionId::DryRun);
    QVERIFY(s.session().attempts.back().failure.empty());
    nesy::widgets::SceneView3d* view = s.window.sceneView();
    QVERIFY(view->hasTrace());
    nesy::widgets::PlanTimelineView* timeline = s.window.planTimelineDock()->view();
    int index = -1;
    for (int i = 0; i < timeline->actions().size(); ++i)
      if (timeline->actions().at(i).step == 2) index = i;
    QVERIFY(index >= 0);
    QTest::mouseClick(timeline, Qt::LeftButton, {}, timeline->blockRect(index).center());
    QCOMPARE(timeline->highlightedStep(), 2);
    const auto& trace = *s.controller().pipeline().dry_run_trace();
    QVERIFY(view->stepIndex() >= 0);
    const auto& step = trace.steps[static_cast<std::size_t>(view->stepIndex())];
    QVERIFY(step.primitive == "pick_up_object" || step.primitive == "place_object");
    // The program view marks the line that called it.
    QVERIFY(step.line > 0);
    QCOMPARE(s.window.programDock()->codeEditor()->currentLine(), step.line);
    // Stepping the playback back moves the timeline's mark with it.
    const int firstPick = [&trace] {
      for (std::size_t i = 0; i < trace.steps.size(); ++i)
        if (trace.steps[i].primitive == "pick_up_object") return static_cast<int>(i);
      return -1;
    }();
    view->showStep(firstPick);
    QCOMPARE(timeline->highlightedStep(), 0);
  }

  // Up and Down walk the goals given before; the examples are the scene's catalogue.
  void goalHistoryAndExamples() {
    Station s(dir_.path());
    QVERIFY(s.document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(s.window);
    QLineEdit* goal = s.window.goalDock()->lineEdit();
    for (const char* g : {"one", "two", "three"}) {
      goal->setText(QString::fromLatin1(g));
      QTest::keyClick(goal, Qt::Key_Return);
      QTRY_VERIFY_WITH_TIMEOUT(!s.controller().isBusy(),
                               nesy::test::kGuiStageTimeoutMs);  // Enter started the next stage
    }
    goal->setText(QStringLiteral("draft"));
    QTest::keyClick(goal, Qt::Key_Up);
    QCOMPARE(goal->text(), QStringLiteral("three"));
    QTest::keyClick(goal, Qt::Key_Up);
    QTest::keyClick(goal, Qt::Key_Up);
    QCOMPARE(goal->text(), QStringLiteral("one"));
    QTest::keyClick(goal, Qt::Key_Up);  // stays at the oldest
    QCOMPARE(goal->text(), QStringLiteral("one"));
    QTest::keyClick(goal, Qt::Key_Down);
    QTest::keyClick(goal, Qt::Key_Down);
    QTest::keyClick(goal, Qt::Key_Down);
    QCOMPARE(goal->text(), QStringLiteral("draft"));
    QToolButton* examples = s.window.goalDock()->examplesButton();
    QVERIFY(examples->isEnabled());
    const QList<QAction*> entries = examples->menu()->actions();
    QVERIFY(!entries.isEmpty());
    const auto& tasks = s.session().scene.tasks;
    QCOMPARE(entries.size(), static_cast<int>(tasks.size()));
    entries.constFirst()->trigger();
    QCOMPARE(goal->text(), QString::fromStdString(tasks.front().phrasings.front()));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(TestGuiOperatorSession)
#include "tst_gui_operator_session.moc"
