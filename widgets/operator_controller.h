#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>
#include <string>
#include <vector>

#include "exec/plan_timeline.h"
#include "pipeline/operator_actions.h"
#include "session/session.h"
#include "session/stage.h"

class QPlainTextEdit;

namespace nesy::widgets {

class MainWindow;
class PipelineController;

// Connects the operator window to a PipelineController (docs/operator-window.md), so MainWindow stays
// free of pipeline logic: the action bar's stage actions start the controller's steps and are
// enabled only when their input exists; while a step runs every stage action is disabled and
// STOP cancels it; the docks show the session's artifacts, the last check's diagnostics and
// every attempt; the status bar shows backend, model, tokens and the last call's latency.
//
// Operator edits go through the pipeline: an edited scene description before Formulate
// (set_description), an edited problem before Plan (set_problem, check, plan), an edited
// program before Dry-run (set_program, check-code, dry-run). The goal dock's text is the goal.
class OperatorController : public QObject {
  Q_OBJECT

 public:
  // `undo`: the stack the operator's applied edits go onto, the session document's.
  OperatorController(MainWindow& window, PipelineController& controller, QUndoStack& undo, QObject* parent = nullptr);

  // The dock texts that differ from the session's artifacts (operator edits pending).
  [[nodiscard]] bool descriptionEdited() const;
  [[nodiscard]] bool problemEdited() const;
  [[nodiscard]] bool programEdited() const;
  // Any of the three, or a goal typed and not yet submitted: work the window alone holds.
  [[nodiscard]] bool hasUnappliedEdits() const;

  // Enables and disables the actions from the controller's state and the docks' texts.
  void updateActions();
  // Applies every dock text that differs from the session's artifact (the Edit action):
  // each one an undoable edit. False when there was nothing to apply or a stage runs.
  bool applyEdits();
  // Asked before Approve (with the approval summary) and before Dispatch (naming the
  // target); tests replace it. True: go.
  using Confirmation = std::function<bool(session::Stage stage, const QString& text)>;
  void setConfirmation(Confirmation confirm) { confirm_ = std::move(confirm); }
  // What Dispatch sends to, as the confirmation names it.
  [[nodiscard]] QString dispatchTarget() const;

 private:
  void runAction(session::Stage stage);
  void onStageDone(session::Stage stage, bool ok);
  // What the status bar says when the operator's step `stage` is over.
  [[nodiscard]] QString outcomeMessage(session::Stage stage, bool ok) const;
  void refreshFromSession();
  void showDiagnostics(const session::Attempt& attempt);
  void showProblemFindings();
  void showPlan();
  void appendAttempt(const session::Attempt& attempt);
  void updateStatusBar();
  // The status bar's first-token and rate field for LLM attempt `a`.
  void showCallFigures(const session::Attempt& a);
  void setEditorText(QPlainTextEdit* editor, QString& shown, const std::string& text);
  void pushEdit(int artifact, const QString& before, const QString& after);
  // The goal field's text and which editors hold text not applied yet, for core's can_run.
  [[nodiscard]] pipeline::UnappliedEdits unappliedEdits() const;
  void revertTo(int attemptNumber);
  void editDetections(int index, const QString& label, bool remove);
  void moveSection(const QString& section, double x, double y);
  void showPerception();
  void showScene();
  void previewPlanStep(int planStep);
  void onPlaybackStep(int traceStep);
  void commitGoal();
  bool confirmDispatch();
  bool confirmApproval();

  MainWindow& window_;
  PipelineController& controller_;
  // What each editor was last filled with from the session; a different text is an edit.
  QString shownDescription_;
  QString shownProblem_;
  QString shownProgram_;
  QUndoStack& undo_;
  QString committedGoal_;             // the goal as the undo stack last recorded it
  bool diagnosticsInProblem_ = true;  // whose findings the diagnostics dock lists
  // What the camera dock and the 3D view show, by the attempt that made it: a new
  // perceive (or a detection edit) or dry-run redraws them, nothing else does.
  int shownPerception_ = -1;
  int shownTrace_ = -1;
  world::World shownWorld_;  // what the sections dock (and, for its cell, the 3D view) last got
  bool shownExecuted_ = false;
  std::vector<exec::TimelineStep> shownTimeline_;  // the dry run's plan steps, as the 3D view plays them
  Confirmation confirm_;
};

}  // namespace nesy::widgets
