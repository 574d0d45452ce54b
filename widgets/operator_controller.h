#pragma once

#include <QImage>
#include <QObject>
#include <QString>
#include <string>

#include "pipeline/stage.h"
#include "session/session.h"

class QPlainTextEdit;

namespace nesy::widgets {

class MainWindow;
class PipelineController;

// Connects the operator window to a PipelineController (DESIGN.md §6), so MainWindow stays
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
  OperatorController(MainWindow& window, PipelineController& controller, QObject* parent = nullptr);

  // The dock texts that differ from the session's artifacts (operator edits pending).
  [[nodiscard]] bool descriptionEdited() const;
  [[nodiscard]] bool problemEdited() const;
  [[nodiscard]] bool programEdited() const;

  // Enables and disables the actions from the controller's state and the docks' texts.
  void updateActions();

 private:
  void runAction(pipeline::Stage stage);
  void onStageDone(pipeline::Stage stage, bool ok);
  void refreshFromSession();
  void showDiagnostics(const session::Attempt& attempt);
  void showPlan();
  void showFrame();
  void appendAttempt(const session::Attempt& attempt);
  void updateStatusBar();
  void setEditorText(QPlainTextEdit* editor, QString& shown, const std::string& text);

  MainWindow& window_;
  PipelineController& controller_;
  // What each editor was last filled with from the session; a different text is an edit.
  QString shownDescription_;
  QString shownProblem_;
  QString shownProgram_;
  std::string shownFramePng_;  // the frame last decoded, and its image
  QImage shownFrame_;
};

}  // namespace nesy::widgets
