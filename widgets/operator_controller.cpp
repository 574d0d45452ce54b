#include "widgets/operator_controller.h"

#include <QAction>
#include <QImage>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QTreeWidget>
#include <QTreeWidgetItem>
#include <algorithm>
#include <array>
#include <utility>

#include "exec/plan_timeline.h"
#include "pddl/writer.h"
#include "pipeline/operator_actions.h"
#include "pipeline/run_summary.h"
#include "session/attempt_queries.h"
#include "widgets/action_registry.h"
#include "widgets/captured_images.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/docks/diagnostics_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/docks/plan_timeline_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/docks/program_dock.h"
#include "widgets/docks/scene_description_dock.h"
#include "widgets/docks/sections_dock.h"
#include "widgets/live_camera_feed.h"
#include "widgets/main_window.h"
#include "widgets/operator_confirmations.h"
#include "widgets/operator_edits.h"
#include "widgets/operator_status_bar.h"
#include "widgets/pipeline_controller.h"
#include "widgets/progress_panel.h"
#include "widgets/reply_stream.h"
#include "widgets/stage_names.h"
#include "widgets/views/camera_frame_view.h"
#include "widgets/views/code_editor.h"
#include "widgets/views/plan_timeline_view.h"
#include "widgets/views/scene_view_3d.h"
#include "world/section_move.h"

namespace nesy::widgets {

using session::Stage;

namespace {

constexpr std::array<std::pair<ActionId, Stage>, 7> kStageActions{{{ActionId::Describe, Stage::Describe},
                                                                   {ActionId::Formulate, Stage::Formulate},
                                                                   {ActionId::Plan, Stage::Plan},
                                                                   {ActionId::Translate, Stage::Translate},
                                                                   {ActionId::DryRun, Stage::DryRun},
                                                                   {ActionId::Approve, Stage::Approve},
                                                                   {ActionId::Dispatch, Stage::Dispatch}}};

bool fromLlm(const session::Attempt& a) {
  return session::asks_llm(a.stage) && !a.edited_by_operator && !a.model.empty();
}

}  // namespace

OperatorController::OperatorController(MainWindow& window, PipelineController& controller, QUndoStack& undo,
                                       QObject* parent)
    : QObject(parent), window_(window), controller_(controller), undo_(undo) {
  ActionRegistry& registry = window_.actionRegistry();
  for (const auto& [id, stage] : kStageActions) {
    QAction* action = registry.action(id);
    // The registry's tooltips say the stage is not wired yet; it is now.
    action->setToolTip(action->statusTip());
    connect(action, &QAction::triggered, this, [this, stage = stage] { runAction(stage); });
  }
  QAction* replan = registry.action(ActionId::Replan);
  replan->setToolTip(replan->statusTip());
  connect(replan, &QAction::triggered, this, [this] {
    controller_.setGoal(window_.goalDock()->lineEdit()->text());
    if (!controller_.run(pipeline::Action::Replan)) window_.operatorStatusBar()->showMessage(tr("Nothing to replan."));
  });
  // STOP stops whatever moves: the running stage (the arms, in a dispatch) and the 3D
  // view's playback of the dry run.
  connect(registry.action(ActionId::Stop), &QAction::triggered, this, [this] {
    const bool playing = window_.sceneView()->playing();
    if (playing) window_.sceneView()->pause();
    if (controller_.isBusy()) {
      controller_.cancel();
      window_.operatorStatusBar()->showMessage(tr("Stopping: the running stage stops at its next check."));
    } else if (playing) {
      window_.operatorStatusBar()->showMessage(tr("Playback stopped (a dry run's replay: no arm moved)."));
    } else {
      window_.operatorStatusBar()->showMessage(tr("Stop: nothing is running."));
    }
  });

  connect(window_.goalDock()->lineEdit(), &QLineEdit::textChanged, this, [this](const QString& goal) {
    controller_.setGoal(goal);
    updateActions();
  });
  connect(window_.goalDock(), &GoalDock::goalSubmitted, this, &OperatorController::commitGoal);
  // Enter in the goal field goes on with the goal: a look first when there is no current
  // one (none yet, or a dispatch moved the cell since), else Formulate.
  connect(window_.goalDock(), &GoalDock::nextStageRequested, this, [this] {
    if (controller_.isBusy()) return;
    const bool formulate =
        pipeline::next_for_goal(controller_.pipeline(), unappliedEdits()) == pipeline::Action::Formulate;
    const ActionId id = formulate ? ActionId::Formulate : ActionId::Describe;
    if (window_.actionRegistry().action(id)->isEnabled()) runAction(formulate ? Stage::Formulate : Stage::Describe);
  });
  connect(registry.action(ActionId::Edit), &QAction::triggered, this, [this] {
    if (!applyEdits()) window_.operatorStatusBar()->showMessage(tr("No edits to apply."));
  });
  registry.action(ActionId::Edit)->setToolTip(registry.action(ActionId::Edit)->statusTip());
  connect(registry.action(ActionId::Undo), &QAction::triggered, this, [this] {
    if (!controller_.isBusy()) undo_.undo();
  });
  connect(registry.action(ActionId::Redo), &QAction::triggered, this, [this] {
    if (!controller_.isBusy()) undo_.redo();
  });
  connect(&undo_, &QUndoStack::indexChanged, this, &OperatorController::updateActions);
  for (QPlainTextEdit* editor :
       std::initializer_list<QPlainTextEdit*>{window_.sceneDescriptionDock()->editor(),
                                              window_.problemPddlDock()->editor(), window_.programDock()->editor()})
    connect(editor, &QPlainTextEdit::textChanged, this, &OperatorController::updateActions);

  connect(&controller_, &PipelineController::stageStarted, this, [this](Stage stage, int round) {
    // An operator's edit records an attempt on the UI thread, and its "started" arrives
    // queued after it: only a stage the worker runs is shown as running.
    if (!controller_.isBusy()) return;
    window_.operatorStatusBar()->showMessage(round > 0
                                                 ? tr("Running %1 (replan %2)…").arg(stageDisplayName(stage)).arg(round)
                                                 : tr("Running %1…").arg(stageDisplayName(stage)));
    window_.operatorStatusBar()->progressPanel()->start(stageDisplayName(stage));
    // A new attempt: a reply that was streaming is over (its record came before this).
    window_.attemptsDock()->clearLiveReply();
    // Where a small screen tabs the timeline with the attempts, what runs now is on it.
    if (stage == Stage::Plan || stage == Stage::DryRun || stage == Stage::Dispatch)
      window_.bringToFront(window_.planTimelineDock());
  });
  // The reply as it streams in: in the attempts dock and, with its figures, the status bar.
  connect(&controller_, &PipelineController::replyStreamed, this, [this](const ReplyStream& stream) {
    if (!controller_.isBusy()) return;
    if (!window_.attemptsDock()->hasLiveReply()) window_.bringToFront(window_.attemptsDock());
    window_.attemptsDock()->showLiveReply(stream);
    window_.operatorStatusBar()->showStreaming(stream.first_piece_seconds, estimatedTokensPerSecond(stream));
  });
  connect(&controller_, &PipelineController::progress, this, [this](Stage stage, double fraction, const QString& text) {
    if (!controller_.isBusy()) return;
    // The panel shows it (the status bar's message keeps "Running …").
    window_.operatorStatusBar()->progressPanel()->setProgress(fraction, text);
    // The running action, while the program runs in the dry run or on the cell: the
    // fraction counts plan steps done.
    if ((stage == Stage::DryRun || stage == Stage::Dispatch) && fraction >= 0) {
      const int steps = static_cast<int>(window_.planTimelineDock()->view()->actions().size());
      window_.planTimelineDock()->view()->setHighlightedStep(std::min(steps - 1, static_cast<int>(fraction * steps)));
    }
  });
  connect(&controller_, &PipelineController::attemptRecorded, this, &OperatorController::appendAttempt);
  connect(&controller_, &PipelineController::stageFinished, this, [this](Stage, const session::Attempt& attempt) {
    if (session::checks_an_artifact(attempt.stage)) showDiagnostics(attempt);
  });
  connect(window_.problemPddlDock(), &ProblemPddlDock::findingsChanged, this, &OperatorController::showProblemFindings);
  connect(window_.diagnosticsDock(), &DiagnosticsDock::diagnosticActivated, this, [this](int line, int column) {
    QDockWidget* dock = diagnosticsInProblem_ ? static_cast<QDockWidget*>(window_.problemPddlDock())
                                              : static_cast<QDockWidget*>(window_.programDock());
    dock->show();
    dock->raise();
    (diagnosticsInProblem_ ? window_.problemPddlDock()->codeEditor() : window_.programDock()->codeEditor())
        ->goTo(line, std::max(1, column));
  });
  connect(window_.attemptsDock(), &AttemptsDock::revertRequested, this, &OperatorController::revertTo);
  connect(window_.attemptsDock(), &AttemptsDock::pendingFeedbackEdited, this, [this](const QString& text) {
    if (const std::optional<Stage> loop = controller_.replanStage()) controller_.setPendingFeedback(*loop, text);
  });
  connect(window_.cameraDock(), &CameraDock::detectionRenamed, this,
          [this](int index, const QString& label) { editDetections(index, label, false); });
  connect(window_.cameraDock(), &CameraDock::detectionDeleted, this,
          [this](int index) { editDetections(index, {}, true); });
  connect(window_.sectionsDock(), &SectionsDock::sectionMoveRequested, this, &OperatorController::moveSection);
  window_.sceneView()->setRobotModel(controller_.robotModel());
  connect(window_.planTimelineDock()->view(), &PlanTimelineView::stepClicked, this,
          &OperatorController::previewPlanStep);
  connect(window_.sceneView(), &SceneView3d::stepChanged, this, &OperatorController::onPlaybackStep);
  connect(&controller_, &PipelineController::busyChanged, this, [this](bool busy) {
    if (!busy) {
      window_.operatorStatusBar()->progressPanel()->finish();
      // A step that ended without recording its streaming attempt (it threw) leaves no preview.
      window_.attemptsDock()->clearLiveReply();
    }
    updateActions();
  });
  // The panel's Cancel is STOP: the same cancel path and message.
  connect(window_.operatorStatusBar()->progressPanel(), &ProgressPanel::cancelRequested,
          registry.action(ActionId::Stop), &QAction::trigger);
  connect(&controller_, &PipelineController::stageDone, this, &OperatorController::onStageDone);
  connect(&controller_, &PipelineController::failed, this, [this](const QString& message) {
    window_.operatorStatusBar()->showMessage(tr("Internal error: %1").arg(message));
  });

  // A new controller is a new session (New, Open, a changed setting): every dock shows its
  // session and nothing of the one before — the goal, the editors, the camera, the checks.
  window_.goalDock()->lineEdit()->setText(controller_.goal());
  committedGoal_ = controller_.goal();
  const session::Session& s = controller_.pipeline().session();
  shownDescription_ = QString::fromStdString(s.description);
  shownProblem_ = QString::fromStdString(s.problem);
  shownProgram_ = QString::fromStdString(s.program);
  window_.sceneDescriptionDock()->editor()->setPlainText(shownDescription_);
  window_.problemPddlDock()->editor()->setPlainText(shownProblem_);
  window_.programDock()->editor()->setPlainText(shownProgram_);
  window_.programDock()->clearResults();
  window_.cameraDock()->clearCaptured();
  refreshFromSession();
  updateActions();
}

QString OperatorController::dispatchTarget() const {
  return dispatchTargetText(controller_.pipeline().settings());
}

bool OperatorController::confirmApproval() {
  // docs/operator-window.md: one summary — plan, program, dry-run result, which arm does what,
  // duration, warnings — before the operator's go locks them.
  const pipeline::Pipeline& p = controller_.pipeline();
  if (!p.current_plan() || !p.dry_run_trace()) return false;
  const QString summary =
      QString::fromStdString(pipeline::approval_summary(*p.current_plan(), p.session().program, *p.dry_run_trace()));
  return confirm_ ? confirm_(Stage::Approve, summary) : askApproval(&window_, summary);
}

bool OperatorController::confirmDispatch() {
  const QString target = dispatchTarget();
  return confirm_ ? confirm_(Stage::Dispatch, target) : askDispatch(&window_, target);
}

void OperatorController::pushEdit(int artifact, const QString& before, const QString& after) {
  if (before.trimmed().isEmpty()) {
    // Nothing to go back to (the pipeline has no empty artifact): applied, not undoable.
    ArtifactEditCommand(controller_, static_cast<EditedArtifact>(artifact), before, after, {}).redo();
    refreshFromSession();
    return;
  }
  undo_.push(new ArtifactEditCommand(controller_, static_cast<EditedArtifact>(artifact), before, after,
                                     [this] { refreshFromSession(); }));
}

void OperatorController::commitGoal() {
  const QString goal = window_.goalDock()->lineEdit()->text().trimmed();
  if (goal == committedGoal_ || goal.isEmpty()) return;
  undo_.push(new GoalEditCommand(committedGoal_, goal, [this](const QString& value) {
    committedGoal_ = value;
    if (window_.goalDock()->lineEdit()->text().trimmed() != value) window_.goalDock()->lineEdit()->setText(value);
    controller_.setGoal(value);
    updateActions();
  }));
}

bool OperatorController::applyEdits() {
  if (controller_.isBusy()) return false;
  bool applied = false;
  // Copied first: each apply refreshes the editors from the session.
  const QString description = window_.sceneDescriptionDock()->editor()->toPlainText();
  const QString problem = window_.problemPddlDock()->editor()->toPlainText();
  const QString program = window_.programDock()->editor()->toPlainText();
  const bool d = descriptionEdited(), p = problemEdited(), g = programEdited();
  const QString shownDescription = shownDescription_, shownProblem = shownProblem_, shownProgram = shownProgram_;
  if (d) pushEdit(static_cast<int>(EditedArtifact::Description), shownDescription, description);
  if (p) pushEdit(static_cast<int>(EditedArtifact::Problem), shownProblem, problem);
  if (g) pushEdit(static_cast<int>(EditedArtifact::Program), shownProgram, program);
  applied = d || p || g;
  commitGoal();
  return applied;
}

bool OperatorController::hasUnappliedEdits() const {
  const QString goal = window_.goalDock()->lineEdit()->text().trimmed();
  return descriptionEdited() || problemEdited() || programEdited() || (!goal.isEmpty() && goal != committedGoal_);
}

bool OperatorController::descriptionEdited() const {
  const QString text = window_.sceneDescriptionDock()->editor()->toPlainText();
  return text != shownDescription_ && !text.trimmed().isEmpty();
}

bool OperatorController::problemEdited() const {
  const QString text = window_.problemPddlDock()->editor()->toPlainText();
  return text != shownProblem_ && !text.trimmed().isEmpty();
}

bool OperatorController::programEdited() const {
  const QString text = window_.programDock()->editor()->toPlainText();
  return text != shownProgram_ && !text.trimmed().isEmpty();
}

void OperatorController::updateActions() {
  ActionRegistry& registry = window_.actionRegistry();
  const bool busy = controller_.isBusy();
  const pipeline::UnappliedEdits edits = busy ? pipeline::UnappliedEdits{} : unappliedEdits();
  for (const auto& [id, stage] : kStageActions)
    registry.action(id)->setEnabled(controller_.canRun(pipeline::action_of(stage), edits));
  registry.action(ActionId::Replan)->setEnabled(controller_.canRun(pipeline::Action::Replan));
  registry.action(ActionId::Edit)->setEnabled(!busy && (descriptionEdited() || problemEdited() || programEdited()));
  registry.action(ActionId::Undo)->setEnabled(!busy && undo_.canUndo());
  registry.action(ActionId::Redo)->setEnabled(!busy && undo_.canRedo());
  const QString undoText = undo_.undoText(), redoText = undo_.redoText();
  registry.action(ActionId::Undo)->setText(undoText.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(undoText));
  registry.action(ActionId::Redo)->setText(redoText.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(redoText));
  registry.action(ActionId::Stop)->setEnabled(true);  // always: it is the operator's way out
  window_.sectionsDock()->setEditable(!busy);
}

pipeline::UnappliedEdits OperatorController::unappliedEdits() const {
  return {window_.goalDock()->lineEdit()->text().trimmed().toStdString(), descriptionEdited(), problemEdited(),
          programEdited()};
}

void OperatorController::runAction(Stage stage) {
  if (controller_.isBusy()) return;
  commitGoal();
  controller_.setGoal(window_.goalDock()->lineEdit()->text());
  if (stage == Stage::Approve && !confirmApproval()) {
    window_.operatorStatusBar()->showMessage(tr("Not approved."));
    return;
  }
  if (stage == Stage::Dispatch && !confirmDispatch()) {
    window_.operatorStatusBar()->showMessage(tr("Dispatch cancelled: nothing was sent."));
    return;
  }
  // The input the action reads, edited in its dock, is applied first (an undoable edit);
  // which stages then run on it (a check before Plan or Dry-run) is core's to say.
  if (stage == Stage::Formulate && descriptionEdited()) {
    pushEdit(static_cast<int>(EditedArtifact::Description), shownDescription_,
             window_.sceneDescriptionDock()->editor()->toPlainText());
  } else if (stage == Stage::Plan && problemEdited()) {
    pushEdit(static_cast<int>(EditedArtifact::Problem), shownProblem_,
             window_.problemPddlDock()->editor()->toPlainText());
  } else if (stage == Stage::DryRun && programEdited()) {
    pushEdit(static_cast<int>(EditedArtifact::Program), shownProgram_, window_.programDock()->editor()->toPlainText());
  }
  if (!controller_.run(pipeline::action_of(stage)))
    window_.operatorStatusBar()->showMessage(tr("Cannot run %1 now.").arg(stageDisplayName(stage)));
}

void OperatorController::onStageDone(Stage stage, bool ok) {
  if (controller_.isBusy()) return;  // a slot before this one started the next job
  // The timeline lit the running step; nothing runs now.
  window_.planTimelineDock()->view()->setHighlightedStep(-1);
  refreshFromSession();
  window_.operatorStatusBar()->showMessage(outcomeMessage(stage, ok));
}

QString OperatorController::outcomeMessage(Stage stage, bool ok) const {
  const pipeline::Pipeline& p = controller_.pipeline();
  const auto& attempts = p.session().attempts;
  if (ok && stage == Stage::Dispatch) {
    return p.session().goal_reached ? tr("Dispatch done: the goal is reached.")
                                    : tr("Dispatch done, but the goal does not hold in the cell.");
  }
  if (ok) return tr("%1 done.").arg(stageDisplayName(stage));
  // The job's first failure (by when it began): a check after formulate, the fault of a
  // dispatch that then replanned. It carries the reason; a stage without one says its code.
  const session::Attempt* failed = nullptr;
  for (std::size_t i = controller_.jobFirstAttempt(); i < attempts.size() && failed == nullptr; ++i)
    if (!attempts[i].failure.empty()) failed = &attempts[i];
  if (failed == nullptr) return tr("%1 could not run.").arg(stageDisplayName(stage));
  QString reason = QString::fromStdString(failed->failure_message);
  if (reason.isEmpty() && !failed->diagnostics.empty())
    reason = QString::fromStdString(failed->diagnostics.front().message);
  const QString code = QString::fromStdString(failed->failure);
  const QString name = stageDisplayName(failed->stage);
  if (failed->failure == pipeline::kCancelledCode)
    return reason.isEmpty() || reason == QLatin1String("stopped by the operator")
               ? tr("%1 stopped by the operator.").arg(name)
               : tr("%1 stopped by the operator: %2").arg(name, reason);
  if (reason.isEmpty()) return tr("%1 failed (%2).").arg(name, code);
  return tr("%1 failed (%2): %3").arg(name, code, reason);
}

void OperatorController::setEditorText(QPlainTextEdit* editor, QString& shown, const std::string& text) {
  // Only a new artifact replaces what is in the editor: text the operator typed and has not
  // applied yet survives every other refresh.
  const QString value = QString::fromStdString(text);
  if (value == shown) return;
  shown = value;
  editor->setPlainText(value);
}

void OperatorController::refreshFromSession() {
  if (controller_.isBusy()) return;
  const session::Session& s = controller_.pipeline().session();
  setEditorText(window_.sceneDescriptionDock()->editor(), shownDescription_, s.description);
  setEditorText(window_.problemPddlDock()->editor(), shownProblem_, s.problem);
  setEditorText(window_.programDock()->editor(), shownProgram_, s.program);
  showPlan();
  QStringList examples;
  for (const world::Task& task : s.scene.tasks)
    if (!task.phrasings.empty()) examples << QString::fromStdString(task.phrasings.front());
  window_.goalDock()->setExamples(examples);

  AttemptsDock* attempts = window_.attemptsDock();
  attempts->setAttempts(s.attempts);
  // What the next Replan will send, editable before it goes.
  if (const std::optional<Stage> loop = controller_.replanStage()) {
    attempts->setPendingFeedback(stageDisplayName(*loop), controller_.pendingFeedback(*loop));
  } else {
    attempts->clearPendingFeedback();
  }
  // The problem's diff: against the version before the current one.
  QString previous;
  for (auto it = s.attempts.rbegin(); it != s.attempts.rend(); ++it) {
    if (it->stage != session::Stage::Formulate || it->artifact.empty() || it->artifact == s.problem) continue;
    previous = QString::fromStdString(it->artifact);
    break;
  }
  window_.problemPddlDock()->setPreviousVersion(previous);
  showPerception();
  showScene();

  // The last check's findings; without one, the problem editor's own (its live check).
  diagnosticsInProblem_ = true;
  window_.problemPddlDock()->setCheckDiagnostics({});
  for (auto it = s.attempts.rbegin(); it != s.attempts.rend(); ++it) {
    if (session::checks_an_artifact(it->stage)) {
      showDiagnostics(*it);
      break;
    }
  }
  showProblemFindings();
  updateStatusBar();
  updateActions();
}

void OperatorController::showPlan() {
  // Which arm does a step is decided when the program runs, so only a dry run can place a
  // step on an arm's lane: there, each step sits on the lane of the arm that executes it,
  // at its times in the dry run (seconds); a dispatched one stays, as what the arms did.
  // Before one, the plan is shown in order on one lane that says the arms are not chosen.
  const pipeline::Pipeline& p = controller_.pipeline();
  PlanTimelineView* view = window_.planTimelineDock()->view();
  QList<PlanTimelineView::Action> actions;
  const auto& plan = p.current_plan();
  if (!plan) {
    view->setLanes({tr("left arm"), tr("right arm")});
    view->setActions({}, 0);
    return;
  }
  const auto text = [&plan](std::size_t step) {
    return step < plan->steps.size() ? QString::fromStdString(pddl::to_pddl(plan->steps[step])) : QString();
  };
  // A dispatched dry run stays on the lanes: it is what the arms did.
  const auto& trace = p.dry_run_trace();
  if (trace) {
    view->setLanes({tr("left arm"), tr("right arm")});
    double makespan = 0;
    for (const exec::TimelineStep& t : exec::executed_timeline(*plan, *trace)) {
      actions.push_back({t.arm == "right" ? 1 : 0, t.start, t.end, text(t.plan_step), static_cast<int>(t.plan_step)});
      makespan = std::max(makespan, t.end);
    }
    view->setActions(std::move(actions), makespan);
    return;
  }
  view->setLanes({tr("plan (arms chosen at the dry run)")});
  for (std::size_t i = 0; i < plan->steps.size(); ++i)
    actions.push_back({0, static_cast<double>(i), static_cast<double>(i + 1), text(i), static_cast<int>(i)});
  view->setActions(std::move(actions), static_cast<double>(plan->steps.size()));
}

void OperatorController::showDiagnostics(const session::Attempt& attempt) {
  // The Diagnostics dock lists the findings of the artifact checked last (its title says
  // which); for the problem they are the editor's own list (ProblemPddlDock::findings), so
  // the list, the editor's underlines and its footer count are one thing.
  const bool problem = attempt.stage == session::Stage::Check;
  diagnosticsInProblem_ = problem;
  if (problem) {
    window_.problemPddlDock()->setCheckDiagnostics(attempt.diagnostics);
    showProblemFindings();
    return;
  }
  window_.diagnosticsDock()->setSubject(tr("program"));
  window_.diagnosticsDock()->setDiagnostics(attempt.diagnostics);
  CodeEditor* editor = window_.programDock()->codeEditor();
  QList<CodeEditor::Mark> marks;
  for (const session::Diagnostic& d : attempt.diagnostics)
    if (d.line > 0) marks.append(CodeEditor::markFromDiagnostic(d, editor->toPlainText()));
  ProgramDock* program = window_.programDock();
  if (attempt.stage == session::Stage::CheckCode) {
    program->setStaticCheck(marks);
  } else if (attempt.stage == session::Stage::DryRun) {
    // The dry run checks the effect symbolically first; a motion failure means it passed.
    const bool motion = attempt.failure.starts_with("motion.");
    QString text = tr("The program does what the plan says; dry-run clean.");
    if (motion) {
      text = tr("Effect check passed; motion failed: %1").arg(QString::fromStdString(attempt.failure_message));
    } else if (!attempt.failure.empty()) {
      text = QString::fromStdString(attempt.failure_message);
    }
    program->setEffectCheck(attempt.failure.empty() || motion, text);
    program->setFailingLine(attempt.failure.empty() || marks.isEmpty() ? 0 : marks.constFirst().line);
    editor->setMarks(marks);
  }
}

void OperatorController::showProblemFindings() {
  if (!diagnosticsInProblem_) return;
  window_.diagnosticsDock()->setSubject(tr("problem PDDL"));
  window_.diagnosticsDock()->setDiagnostics(window_.problemPddlDock()->findings());
}

void OperatorController::appendAttempt(const session::Attempt& a) {
  // Live rows arrive while the stage runs; stageDone sets the list from the session.
  window_.attemptsDock()->appendAttempt(a);
  // A streamed reply's figures become the server's as soon as its record is in (the rest
  // of the bar waits for the step's end: the session is the worker's meanwhile).
  if (fromLlm(a)) showCallFigures(a);
  updateStatusBar();
}

void OperatorController::showCallFigures(const session::Attempt& a) {
  OperatorStatusBar* bar = window_.operatorStatusBar();
  if (a.streamed) {
    bar->showStreamedCall(a.first_token_seconds, tokensPerSecond(a), a.tokens_reported);
  } else {
    bar->clearStreamFigures();
  }
}

void OperatorController::revertTo(int attemptNumber) {
  if (controller_.isBusy()) return;
  const auto& attempts = controller_.pipeline().session().attempts;
  if (attemptNumber < 1 || attemptNumber > static_cast<int>(attempts.size())) return;
  const Stage stage = attempts[static_cast<std::size_t>(attemptNumber - 1)].stage;
  EditedArtifact artifact = EditedArtifact::Description;
  QString before = shownDescription_;
  if (stage == Stage::Formulate) {
    artifact = EditedArtifact::Problem;
    before = shownProblem_;
  } else if (stage == Stage::Translate) {
    artifact = EditedArtifact::Program;
    before = shownProgram_;
  } else if (stage != Stage::Describe) {
    return;
  }
  undo_.push(new RevertCommand(controller_, attemptNumber, artifact, before, [this] { refreshFromSession(); }));
}

void OperatorController::editDetections(int index, const QString& label, bool remove) {
  if (controller_.isBusy()) return;
  const auto& seen = controller_.pipeline().perception();
  if (!seen || index < 0 || index >= static_cast<int>(seen->detections.size())) return;
  std::vector<perception::Detection> before = seen->detections, after = before;
  const QString old = QString::fromStdString(after[static_cast<std::size_t>(index)].label);
  QString text;
  if (remove) {
    after.erase(after.begin() + index);
    text = tr("Delete detection '%1'").arg(old);
  } else {
    after[static_cast<std::size_t>(index)].label = label.trimmed().toStdString();
    text = tr("Rename detection '%1' to '%2'").arg(old, label.trimmed());
  }
  undo_.push(new DetectionsEditCommand(controller_, std::move(before), std::move(after), text,
                                       [this] { refreshFromSession(); }));
}

void OperatorController::moveSection(const QString& section, double x, double y) {
  SectionsDock* dock = window_.sectionsDock();
  // While a stage runs the worker owns the pipeline: the dock goes back to what it was shown.
  if (controller_.isBusy()) {
    dock->setWorld(shownWorld_);
    return;
  }
  const world::Cell& cell = controller_.pipeline().world().cell;
  const world::TableSection* s = cell.section(section.toStdString());
  if (s == nullptr) {
    dock->setWorld(controller_.pipeline().world());
    return;
  }
  const SectionMoveCommand::Position before{s->pose.position.x, s->pose.position.y}, after{x, y};
  if (before.x == after.x && before.y == after.y) return;
  // Checked here, before the undo stack sees it: a refused move is no step to undo.
  const world::Issues issues = world::check_section_move(cell, s->id, x, y);
  if (!issues.empty()) {
    QStringList reasons;
    for (const world::Issue& issue : issues) reasons << QString::fromStdString(issue.message);
    const QString message = tr("%1 not moved: %2").arg(section, reasons.join(QStringLiteral("; ")));
    dock->setMessage(message);
    window_.operatorStatusBar()->showMessage(message);
    dock->setWorld(controller_.pipeline().world());  // back to where it stands
    return;
  }
  dock->setMessage({});
  undo_.push(new SectionMoveCommand(
      controller_, section, before, after,
      tr("Move section %1 to (%2, %3)").arg(section, QLocale().toString(x, 'f', 3), QLocale().toString(y, 'f', 3)),
      [this] { refreshFromSession(); }));
}

void OperatorController::showPerception() {
  const pipeline::Pipeline& p = controller_.pipeline();
  CameraDock* dock = window_.cameraDock();
  dock->liveFeed()->setWorld(p.world());
  // Made on the worker (PipelineController::capturedImages): here they are only assigned.
  // A section move re-derives the atoms on the UI thread without a job: the same frame's
  // images, the new atoms. So the latest perceive attempt decides, not the images' own.
  const std::shared_ptr<const CapturedImages> images = controller_.capturedImages();
  const auto& seen = p.perception();
  const int latest = session::last_attempt_number(p.session(), Stage::Perceive);
  dock->setStale(p.look_stale() ? tr("The camera took this before the last dispatch moved the cell: it is not "
                                     "the cell now. Describe to look again before planning.")
                                : QString());
  if (!images || !seen || latest == shownPerception_) return;
  shownPerception_ = latest;
  dock->setCapturedImages(*images, seen->atoms);
}

void OperatorController::showScene() {
  // The 3D view shows the cell as the pipeline knows it now, or the dry run that waits to be
  // approved and dispatched (played from that cell). A dispatched dry run is history: its
  // trajectories start where the arms no longer stand, so the view shows the cell after it.
  const pipeline::Pipeline& p = controller_.pipeline();
  SceneView3d* view = window_.sceneView();
  const int latest = session::last_attempt_number(p.session(), Stage::DryRun);
  const auto& trace = p.dry_run_trace();
  const bool showTrace = trace.has_value() && !p.trace_dispatched();
  if (p.world() != shownWorld_) window_.sectionsDock()->setWorld(p.world());
  // Compared with what the view holds, not with what was last sent: nothing it shows can
  // drift from the pipeline's world.
  const bool same = showTrace ? view->hasTrace() && latest == shownTrace_ && view->world() == p.world()
                              : !view->hasTrace() && view->world() == p.world();
  shownWorld_ = p.world();
  if (same) return;
  shownTrace_ = latest;
  shownTimeline_.clear();
  if (showTrace) {
    if (p.current_plan()) shownTimeline_ = exec::executed_timeline(*p.current_plan(), *trace);
    view->setTrace(*trace, p.world());
  } else {
    view->clearTrace();
    view->setWorld(p.world());
  }
}

void OperatorController::previewPlanStep(int planStep) {
  if (controller_.isBusy()) return;
  const int traceStep = exec::trace_step_of(shownTimeline_, planStep);
  if (traceStep < 0) {
    window_.operatorStatusBar()->showMessage(tr("Dry-run first: the 3D view previews the states the dry run reached."));
    return;
  }
  window_.sceneView()->showStep(traceStep);
}

void OperatorController::onPlaybackStep(int traceStep) {
  window_.planTimelineDock()->view()->setHighlightedStep(exec::plan_step_at(shownTimeline_, traceStep));
  if (controller_.isBusy()) return;
  const auto& trace = controller_.pipeline().dry_run_trace();
  const int line = trace && traceStep >= 0 && traceStep < static_cast<int>(trace->steps.size())
                       ? trace->steps[static_cast<std::size_t>(traceStep)].line
                       : 0;
  window_.programDock()->setRunningLine(line);
}

void OperatorController::updateStatusBar() {
  // Only while idle the session may be read; live attempts update the bar on stageDone.
  if (controller_.isBusy()) return;
  const session::Session& s = controller_.pipeline().session();
  qint64 tokens = 0;
  bool someUnknown = false;
  const session::Attempt* lastCall = nullptr;
  for (const session::Attempt& a : s.attempts) {
    tokens += a.prompt_tokens + a.completion_tokens;
    if (fromLlm(a)) {
      lastCall = &a;
      someUnknown = someUnknown || !a.tokens_reported;
    }
  }
  OperatorStatusBar* bar = window_.operatorStatusBar();
  QString backend = controller_.backendName();
  if (lastCall != nullptr) {
    backend =
        QString::fromStdString(lastCall->backend) + QStringLiteral(" · ") + QString::fromStdString(lastCall->model);
    if (lastCall->simulated) backend = tr("%1 (simulated)").arg(backend);
    bar->setLastCallSeconds(lastCall->llm_seconds);
    showCallFigures(*lastCall);
  } else {
    bar->clearStreamFigures();
  }
  bar->setBackend(backend);
  bar->setTokens(tokens, someUnknown);
}

}  // namespace nesy::widgets
