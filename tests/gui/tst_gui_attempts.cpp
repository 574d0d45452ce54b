// The attempt history (issue 9): one row per attempt with its stage, round, outcome, tokens,
// latency and who answered; the selected attempt's prompt, feedback, reply and the diff of
// its artifact against the previous version; revert; the pending feedback the operator may
// rewrite before a replan; and the rows of a real replanning round on the simulated LLM.
#include <QAction>
#include <QLabel>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <string>
#include <vector>

#include "gui/gui_fixture.h"
#include "llm/fault.h"
#include "llm/simulated_backend.h"
#include "pipeline/pipeline.h"
#include "support/pipeline_test_helpers.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/views/attempt_detail_view.h"
#include "widgets/views/text_diff_view.h"

using nesy::test::column_texts;
using nesy::widgets::AttemptDetailView;
using nesy::widgets::AttemptsDock;
namespace llm = nesy::llm;
namespace pipeline = nesy::pipeline;
namespace session = nesy::session;

namespace {

const char* const kProblemV1 =
    "(define (problem p) (:domain blocksworld)\n"
    "  (:objects red green - block)\n"
    "  (:init (on-table red) (on-table green)\n"
    "  (:goal (on red green)))\n";
// The repair: line 3 closed, and a comment line added — one line removed, two added.
const char* const kProblemV2 =
    "(define (problem p) (:domain blocksworld)\n"
    "  (:objects red green - block)\n"
    "  (:init (on-table red) (on-table green))\n"
    "  ; repaired\n"
    "  (:goal (on red green)))\n";

session::Attempt attempt(int number, const std::string& stage, int round) {
  session::Attempt a;
  a.number = number;
  a.stage = *nesy::session::parse_stage(stage);
  a.round = round;
  a.seconds = 0.01 * number;
  return a;
}

session::Attempt llmAttempt(int number, const std::string& stage, int round, int promptTokens, int completionTokens,
                            double llmSeconds) {
  session::Attempt a = attempt(number, stage, round);
  a.prompt = "prompt of #" + std::to_string(number);
  a.reply = "reply of #" + std::to_string(number);
  a.prompt_tokens = promptTokens;
  a.completion_tokens = completionTokens;
  a.llm_seconds = llmSeconds;
  a.seconds = llmSeconds + 0.05;
  a.model = llm::kSimulatedModel;
  a.backend = "sim";
  a.simulated = true;
  return a;
}

// A problem loop with one replan, a cancelled search, an operator's program and an answer
// without an artifact.
std::vector<session::Attempt> handMadeHistory() {
  std::vector<session::Attempt> out;
  session::Attempt describe = llmAttempt(1, "describe", 0, 300, 40, 0.8);
  describe.artifact = "red and green on the table";
  out.push_back(describe);

  session::Attempt formulate = llmAttempt(2, "formulate", 0, 500, 120, 1.25);
  formulate.artifact = kProblemV1;
  formulate.injected_fault = "unbalanced-parens";
  out.push_back(formulate);

  session::Attempt check = attempt(3, "check", 0);
  check.artifact = "1 diagnostics; perception cross-check on; goal cross-check off";
  check.failure = "problem.syntax";
  check.failure_message = "unbalanced ')' at 3:3";
  check.diagnostics.push_back({"error", "pddl.syntax.unbalanced", 3, 3, 3, 40, "unbalanced ')'", "close (:init"});
  out.push_back(check);

  session::Attempt fix = llmAttempt(4, "formulate", 1, 700, 130, 0.5);
  fix.feedback = "error pddl.syntax.unbalanced at 3:3: unbalanced ')'";
  fix.artifact = kProblemV2;
  out.push_back(fix);

  session::Attempt recheck = attempt(5, "check", 1);
  recheck.artifact = "0 diagnostics";
  out.push_back(recheck);

  session::Attempt plan = attempt(6, "plan", 1);
  plan.failure = pipeline::kCancelledCode;
  plan.cancelled = true;
  out.push_back(plan);

  session::Attempt edit = attempt(7, "translate", 0);
  edit.artifact = "pick_object(red)\n";
  edit.backend = "operator";
  edit.edited_by_operator = true;
  out.push_back(edit);

  session::Attempt empty = llmAttempt(8, "translate", 1, 400, 20, 0.3);
  empty.failure = "llm.format";
  empty.failure_message = "no fenced block in the reply";
  out.push_back(empty);
  return out;
}

QString seconds(double s) {
  return QLocale().toString(s, 'f', 2) + QStringLiteral(" s");
}

}  // namespace

class TestGuiAttempts : public QObject {
  Q_OBJECT

 private slots:
  void rowsMatchTheAttempts() {
    AttemptsDock dock;
    const std::vector<session::Attempt> history = handMadeHistory();
    dock.setAttempts(history);
    const QTreeWidget* list = dock.list();
    QCOMPARE(dock.count(), 8);
    QCOMPARE(list->topLevelItemCount(), 8);
    QCOMPARE(column_texts(list, AttemptsDock::NumberColumn), (QStringList{"1", "2", "3", "4", "5", "6", "7", "8"}));
    QCOMPARE(column_texts(list, AttemptsDock::StageColumn),
             (QStringList{"describe", "formulate", "check", "formulate", "check", "plan", "translate", "translate"}));
    QCOMPARE(column_texts(list, AttemptsDock::RoundColumn), (QStringList{"0", "0", "0", "1", "1", "1", "0", "1"}));
    QCOMPARE(column_texts(list, AttemptsDock::OutcomeColumn),
             (QStringList{"ok", "ok", "problem.syntax", "ok", "ok", "cancelled", "edited by operator", "llm.format"}));
    QCOMPARE(list->topLevelItem(2)->text(AttemptsDock::DetailColumn), QStringLiteral("unbalanced ')' at 3:3"));
    // Tokens are prompt + completion, blank for stages that asked no LLM.
    QCOMPARE(column_texts(list, AttemptsDock::TokensColumn), (QStringList{"340", "620", "", "830", "", "", "", "420"}));
    QVERIFY(list->topLevelItem(1)->toolTip(AttemptsDock::TokensColumn).contains(QStringLiteral("500")));
    // Latency: the LLM call's, else the stage's wall time.
    QCOMPARE(list->topLevelItem(1)->text(AttemptsDock::LatencyColumn), seconds(1.25));
    QCOMPARE(list->topLevelItem(2)->text(AttemptsDock::LatencyColumn), seconds(0.03));
    // Who answered; a simulated answer says so, its injected fault in the tooltip.
    const QTreeWidgetItem* faulty = list->topLevelItem(1);
    QVERIFY2(faulty->text(AttemptsDock::ModelColumn).contains(QString::fromLatin1(llm::kSimulatedModel)),
             qPrintable(faulty->text(AttemptsDock::ModelColumn)));
    QVERIFY(faulty->text(AttemptsDock::ModelColumn).contains(QStringLiteral("(simulated)")));
    QVERIFY(faulty->toolTip(AttemptsDock::ModelColumn).contains(QStringLiteral("unbalanced-parens")));
    QVERIFY(!list->topLevelItem(3)->toolTip(AttemptsDock::ModelColumn).contains(QStringLiteral("unbalanced-parens")));
    QCOMPARE(list->topLevelItem(6)->text(AttemptsDock::ModelColumn), QStringLiteral("operator"));
    QVERIFY(!list->topLevelItem(6)->text(AttemptsDock::ModelColumn).contains(QStringLiteral("simulated")));
    // Failures are tinted, successes are not.
    for (int row = 0; row < list->topLevelItemCount(); ++row) {
      const bool failed = row == 2 || row == 7;
      QCOMPARE(list->topLevelItem(row)->background(AttemptsDock::StageColumn).style() != Qt::NoBrush, failed);
    }
    // Live rows: appended once, a repeated number ignored.
    session::Attempt more = attempt(9, "check-code", 0);
    dock.appendAttempt(more);
    dock.appendAttempt(more);
    QCOMPARE(dock.count(), 9);
    QCOMPARE(list->topLevelItemCount(), 9);
    QCOMPARE(list->topLevelItem(8)->text(AttemptsDock::StageColumn), QStringLiteral("check-code"));
  }

  void selectingARowShowsItsPromptFeedbackAndReply() {
    AttemptsDock dock;
    dock.setAttempts(handMadeHistory());
    dock.resize(1200, 300);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    const AttemptDetailView* detail = dock.detailView();
    QCOMPARE(detail->attemptNumber(), 0);
    QCOMPARE(dock.selectedAttempt(), 0);

    // By the mouse, as the operator does.
    QSignalSpy selected(&dock, &AttemptsDock::selectedAttemptChanged);
    QTreeWidget* list = dock.list();
    const QRect row = list->visualItemRect(list->topLevelItem(3));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, row.center());
    QCOMPARE(dock.selectedAttempt(), 4);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.first().first().toInt(), 4);
    QCOMPARE(detail->attemptNumber(), 4);
    QCOMPARE(detail->promptView()->toPlainText(), QStringLiteral("prompt of #4"));
    QCOMPARE(detail->replyView()->toPlainText(), QStringLiteral("reply of #4"));
    QCOMPARE(detail->feedbackView()->toPlainText(),
             QStringLiteral("error pddl.syntax.unbalanced at 3:3: unbalanced ')'"));
    QCOMPARE(detail->artifactView()->toPlainText(), QString::fromLatin1(kProblemV2));

    // The failed check: no prompt (a placeholder says why), its diagnostics listed.
    dock.selectAttempt(3);
    QCOMPARE(detail->attemptNumber(), 3);
    QVERIFY(detail->promptView()->toPlainText().isEmpty());
    QVERIFY(!detail->promptView()->placeholderText().isEmpty());
    QCOMPARE(detail->diagnosticsList()->topLevelItemCount(), 1);
    QCOMPARE(detail->diagnosticsList()->topLevelItem(0)->text(AttemptDetailView::CodeColumn),
             QStringLiteral("pddl.syntax.unbalanced"));
    QCOMPARE(detail->diagnosticsList()->topLevelItem(0)->text(AttemptDetailView::LocationColumn),
             QStringLiteral("3:3"));
    QCOMPARE(detail->tabText(AttemptDetailView::DiagnosticsTab), QStringLiteral("Diagnostics (1)"));

    dock.selectAttempt(0);
    QCOMPARE(dock.selectedAttempt(), 0);
    QCOMPARE(detail->attemptNumber(), 0);
    QVERIFY(detail->replyView()->toPlainText().isEmpty());
  }

  void diffComparesTheProblemWithItsPreviousVersion() {
    AttemptsDock dock;
    dock.setAttempts(handMadeHistory());
    const AttemptDetailView* detail = dock.detailView();
    const nesy::widgets::TextDiffView* diff = detail->diffView();

    // The repair (#4) against the faulty problem (#2): one line replaced, one added.
    dock.selectAttempt(4);
    QCOMPARE(diff->removedLines(), 1);
    QCOMPARE(diff->addedLines(), 2);
    QVERIFY2(detail->diffCaption()->text().contains(QStringLiteral("#4")) &&
                 detail->diffCaption()->text().contains(QStringLiteral("#2")),
             qPrintable(detail->diffCaption()->text()));
    QCOMPARE(detail->tabText(AttemptDetailView::DiffTab), QStringLiteral("Diff (+2 −1)"));
    // The check after it compares the problem it checked: the same two versions.
    dock.selectAttempt(5);
    QCOMPARE(diff->addedLines(), 2);
    QCOMPARE(diff->removedLines(), 1);
    // The first problem, and the check of it, have no earlier version.
    dock.selectAttempt(3);
    QVERIFY(!diff->hasChanges());
    QVERIFY2(detail->diffCaption()->text().contains(QStringLiteral("#2")), qPrintable(detail->diffCaption()->text()));
    QCOMPARE(detail->tabText(AttemptDetailView::DiffTab), QStringLiteral("Diff"));
    // A translate answer without a program compares nothing (not the operator's program before it).
    dock.selectAttempt(8);
    QVERIFY(!diff->hasChanges());
    QVERIFY(!detail->diffCaption()->text().contains(QStringLiteral("#7")));
  }

  void revertEmitsTheSelectedAttemptAndNeedsAnArtifact() {
    AttemptsDock dock;
    dock.setAttempts(handMadeHistory());
    QSignalSpy reverts(&dock, &AttemptsDock::revertRequested);
    QAction* revert = dock.revertAction();
    QVERIFY(!revert->isEnabled());  // nothing selected

    dock.selectAttempt(2);
    QVERIFY(revert->isEnabled());
    // The corner button carries the same action.
    const auto* button = dock.detailView()->findChild<QToolButton*>(QStringLiteral("revertAttemptButton"));
    QVERIFY(button != nullptr);
    QCOMPARE(button->defaultAction(), revert);
    QVERIFY(dock.list()->actions().contains(revert));  // and the list's context menu
    revert->trigger();
    QCOMPARE(reverts.count(), 1);
    QCOMPARE(reverts.takeFirst().first().toInt(), 2);

    dock.selectAttempt(7);  // the operator's program
    QVERIFY(revert->isEnabled());
    revert->trigger();
    QCOMPARE(reverts.takeFirst().first().toInt(), 7);

    for (const int without : {3, 5, 6, 8}) {  // checks, a cancelled plan, an answer without a program
      dock.selectAttempt(without);
      QVERIFY2(!revert->isEnabled(), qPrintable(QString::number(without)));
      revert->trigger();
      QCOMPARE(reverts.count(), 0);
    }
  }

  void pendingFeedbackIsEditedAndUsed() {
    AttemptsDock dock;
    QSignalSpy used(&dock, &AttemptsDock::pendingFeedbackEdited);
    QVERIFY(dock.pendingFeedbackPanel()->isHidden());
    QVERIFY(!dock.hasPendingFeedback());

    const QString sent = QStringLiteral("error pddl.syntax.unbalanced at 3:3");
    dock.setPendingFeedback(QStringLiteral("formulate"), sent);
    QVERIFY(!dock.pendingFeedbackPanel()->isHidden());
    QCOMPARE(dock.pendingFeedbackStage(), QStringLiteral("formulate"));
    QPlainTextEdit* editor = dock.pendingFeedbackEditor();
    QCOMPARE(editor->toPlainText(), sent);
    QVERIFY(!dock.useFeedbackButton()->isEnabled());  // nothing edited yet

    editor->moveCursor(QTextCursor::End);
    QTest::keyClicks(editor, QStringLiteral("; close the (:init list"));
    const QString edited = sent + QStringLiteral("; close the (:init list");
    QVERIFY(dock.useFeedbackButton()->isEnabled());
    QVERIFY(dock.discardFeedbackButton()->isEnabled());
    // A refresh with the same pending text keeps the unsent edit.
    dock.setPendingFeedback(QStringLiteral("formulate"), sent);
    QCOMPARE(dock.pendingFeedback(), edited);

    QTest::mouseClick(dock.useFeedbackButton(), Qt::LeftButton);
    QCOMPARE(used.count(), 1);
    QCOMPARE(used.takeFirst().first().toString(), edited);
    QVERIFY(!dock.useFeedbackButton()->isEnabled());  // used: nothing new to send

    // Ctrl+Return in the editor does the same; Discard puts back the text in use.
    QTest::keyClicks(editor, QStringLiteral(" now"));
    QTest::keyClick(editor, Qt::Key_Return, Qt::ControlModifier);
    QCOMPARE(used.count(), 1);
    QCOMPARE(used.takeFirst().first().toString(), edited + QStringLiteral(" now"));
    QVERIFY(!editor->toPlainText().contains(QLatin1Char('\n')));  // the key did not type a newline
    QTest::keyClicks(editor, QStringLiteral(" typo"));
    QTest::mouseClick(dock.discardFeedbackButton(), Qt::LeftButton);
    QCOMPARE(editor->toPlainText(), edited + QStringLiteral(" now"));
    QCOMPARE(used.count(), 0);

    // A new pending feedback replaces it; an empty one hides the panel, as clear does.
    dock.setPendingFeedback(QStringLiteral("translate"), QStringLiteral("code.name: no block 'purple'"));
    QCOMPARE(dock.pendingFeedback(), QStringLiteral("code.name: no block 'purple'"));
    dock.setPendingFeedback(QStringLiteral("translate"), QString());
    QVERIFY(dock.pendingFeedbackPanel()->isHidden());
    QVERIFY(!dock.hasPendingFeedback());
    dock.setPendingFeedback(QStringLiteral("formulate"), sent);
    dock.clearPendingFeedback();
    QVERIFY(dock.pendingFeedbackPanel()->isHidden());
    QVERIFY(dock.pendingFeedback().isEmpty());
  }

  void setAttemptsKeepsTheSelection() {
    AttemptsDock dock;
    std::vector<session::Attempt> history = handMadeHistory();
    dock.setAttempts(history);
    dock.selectAttempt(4);
    QSignalSpy selected(&dock, &AttemptsDock::selectedAttemptChanged);

    // The session's rebuild after a stage: more attempts, and #4 as it was.
    history.push_back(attempt(9, "check-code", 0));
    history[3].reply = "reply of #4, as saved";
    dock.setAttempts(history);
    QCOMPARE(dock.count(), 9);
    QCOMPARE(dock.selectedAttempt(), 4);
    QCOMPARE(dock.detailView()->replyView()->toPlainText(), QStringLiteral("reply of #4, as saved"));
    QCOMPARE(selected.count(), 0);

    // Live rows follow the run only while the last row is the one selected.
    dock.appendAttempt(attempt(10, "dry-run", 0));
    QCOMPARE(dock.selectedAttempt(), 4);
    dock.selectAttempt(10);
    dock.appendAttempt(attempt(11, "approve", 0));
    QCOMPARE(dock.selectedAttempt(), 11);
    QCOMPARE(dock.detailView()->attemptNumber(), 11);

    // A new session without that attempt: nothing selected.
    history.resize(3);
    dock.setAttempts(history);
    QCOMPARE(dock.count(), 3);
    QCOMPARE(dock.selectedAttempt(), 0);
    QCOMPARE(dock.detailView()->attemptNumber(), 0);
    QVERIFY(!dock.revertAction()->isEnabled());
  }

  // A real replanning round: the simulated LLM puts an unbalanced ')' in the first problem,
  // the check rejects it, and the fix request (repair probability 1) corrects it.
  void aPipelineReplanRoundIsListed() {
    llm::SimulatedConfig config;
    config.seed = 1;
    config.rates = llm::FaultRates();
    config.rates.set(llm::FaultKind::UnbalancedParens, 1.0);
    config.repair_probability = 1.0;
    pipeline::PipelineInput in = nesy::test::pipeline_input("stack", nesy::test::kStackRedGreenBlue,
                                                            std::make_shared<llm::SimulatedBackend>(config));
    in.settings.camera.width = 640;
    in.settings.camera.height = 360;
    pipeline::Pipeline p(std::move(in));
    QVERIFY(p.perceive() && p.describe() && p.formulate());
    QVERIFY(!p.check());
    QVERIFY(p.formulate() && p.check());
    const std::vector<session::Attempt>& attempts = p.session().attempts;
    QCOMPARE(attempts.size(), std::size_t{6});

    AttemptsDock dock;
    dock.setAttempts(attempts);
    const QTreeWidget* list = dock.list();
    QCOMPARE(dock.count(), 6);
    QCOMPARE(column_texts(list, AttemptsDock::StageColumn),
             (QStringList{"perceive", "describe", "formulate", "check", "formulate", "check"}));
    QCOMPARE(column_texts(list, AttemptsDock::OutcomeColumn),
             (QStringList{"ok", "ok", "ok", "problem.syntax", "ok", "ok"}));
    QCOMPARE(column_texts(list, AttemptsDock::RoundColumn), (QStringList{"0", "0", "0", "0", "1", "1"}));
    QVERIFY(!list->topLevelItem(4)->text(AttemptsDock::TokensColumn).isEmpty());
    QVERIFY(list->topLevelItem(2)->text(AttemptsDock::ModelColumn).contains(QStringLiteral("(simulated)")));
    QVERIFY(list->topLevelItem(2)->toolTip(AttemptsDock::ModelColumn).contains(QStringLiteral("unbalanced-parens")));

    // The replan: the feedback it sent, what came back, and what it changed.
    const session::Attempt& fix = attempts[4];
    dock.selectAttempt(fix.number);
    const AttemptDetailView* detail = dock.detailView();
    QVERIFY(!fix.feedback.empty());
    QCOMPARE(detail->feedbackView()->toPlainText(), QString::fromStdString(fix.feedback));
    QVERIFY(detail->feedbackView()->toPlainText().contains(QStringLiteral("unbalanced")) ||
            detail->feedbackView()->toPlainText().contains(QStringLiteral("')'")));
    QCOMPARE(detail->promptView()->toPlainText(), QString::fromStdString(fix.prompt));
    QCOMPARE(detail->replyView()->toPlainText(), QString::fromStdString(fix.reply));
    QVERIFY(detail->diffView()->hasChanges());
    QVERIFY2(detail->diffCaption()->text().contains(QStringLiteral("#%1").arg(attempts[2].number)),
             qPrintable(detail->diffCaption()->text()));
    QVERIFY(dock.revertAction()->isEnabled());
    dock.selectAttempt(attempts[3].number);
    QVERIFY(!dock.revertAction()->isEnabled());
    QVERIFY(detail->diagnosticsList()->topLevelItemCount() > 0);
  }
};

QTEST_MAIN(TestGuiAttempts)
#include "tst_gui_attempts.moc"
