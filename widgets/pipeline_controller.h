#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "pipeline/operator_actions.h"
#include "pipeline/pipeline.h"
#include "session/session.h"
#include "session/stage.h"
#include "widgets/reply_stream.h"

Q_DECLARE_METATYPE(nesy::session::Stage)
Q_DECLARE_METATYPE(nesy::session::Attempt)
Q_DECLARE_METATYPE(nesy::session::Diagnostic)
Q_DECLARE_METATYPE(nesy::session::LogEntry)
Q_DECLARE_METATYPE(nesy::widgets::ReplyStream)

namespace nesy::widgets {

struct CapturedImages;

// Runs one pipeline::Pipeline for the operator window (README "Layout", §6): every stage on one
// worker thread, one at a time, so the UI thread never waits on the LLM, the planner or the
// motion planner. The pipeline's observer callbacks arrive here as queued Qt signals carrying
// copies of the session's plain structs, emitted on the controller's (the UI) thread.
//
// pipeline() may be read on the UI thread only while !isBusy(): the worker owns it meanwhile.
class PipelineController : public QObject {
  Q_OBJECT

 public:
  // `input.observer` is replaced by the controller's own.
  explicit PipelineController(pipeline::PipelineInput input, QObject* parent = nullptr);
  // Cancels what runs and waits for the worker.
  ~PipelineController() override;

  // qRegisterMetaType for the signal argument types; the constructor calls it.
  static void registerMetaTypes();

  // Starts the operator's action on the worker: its stages are core's to decide
  // (pipeline::stages_of — Describe perceives then describes, Plan checks an unchecked
  // problem first, Replan re-runs the failed loop with its feedback, …). False (nothing
  // started) while busy or when canRun(action) is false.
  bool run(pipeline::Action action);
  // A saved session reopened (Pipeline::resume) on the worker; stageDone(Perceive, ok)
  // when it is done. The controller must have been built on the session's scene.
  bool resume(session::Session saved);

  // Operator edits applied at once, on the UI thread, while idle (false while busy or for
  // an empty text): each is recorded as an attempt of its stage (Pipeline::set_*) and
  // invalidates what followed. The undo stack's commands are made of these.
  bool applyDescription(const QString& description);
  bool applyProblem(const QString& problem);
  bool applyProgram(const QString& program);
  bool applyDetections(std::vector<perception::Detection> detections);
  // A table section moved on the table (Pipeline::set_section_position): its reasons when
  // refused (one, "busy", while a stage runs), empty when applied.
  [[nodiscard]] world::Issues applySectionPosition(const QString& section, double x, double y);
  bool revertTo(int attemptNumber);
  // The feedback the next Replan of that loop sends (Stage::Formulate or Stage::Translate).
  [[nodiscard]] QString pendingFeedback(session::Stage loop) const;
  bool setPendingFeedback(session::Stage loop, const QString& feedback);

  // UI thread. Stops the running stage at its next check; it records itself cancelled.
  // The session goes on: the next job starts with the flag cleared.
  void cancel();

  // The operator's goal for the next Formulate (the goal dock's text). Applied when a job
  // next starts; see the .cpp for how a goal changed mid-session is carried over.
  void setGoal(const QString& goal);
  [[nodiscard]] QString goal() const { return QString::fromStdString(goal_); }

  // Whether run(action) would start: not busy, and pipeline::can_run says so with the goal
  // set here and the edits the operator typed (applied by the caller as the action starts).
  [[nodiscard]] bool canRun(pipeline::Action action, pipeline::UnappliedEdits edits = {}) const;
  // The loop run(Action::Replan) would repeat, if the last attempt failed in a way the LLM can fix.
  [[nodiscard]] std::optional<session::Stage> replanStage() const;
  [[nodiscard]] bool isBusy() const { return busy_; }
  // The index of the first attempt the last job recorded (its attempts are
  // session().attempts[jobFirstAttempt()…]).
  [[nodiscard]] std::size_t jobFirstAttempt() const { return jobFirstAttempt_; }
  // UI thread, while !isBusy() only.
  [[nodiscard]] const pipeline::Pipeline& pipeline() const { return *pipeline_; }
  // The camera dock's images of the current perception, made on the worker when a job
  // perceived (or here, for a detection edit); null without a perception. UI thread.
  [[nodiscard]] std::shared_ptr<const CapturedImages> capturedImages() const { return images_; }
  // The robot model the pipeline plans motions with (the 3D view draws it).
  [[nodiscard]] std::shared_ptr<const robot::RobotModel> robotModel() const { return input_.robot; }
  // The LLM backend's name ("sim", "http", "replay").
  [[nodiscard]] QString backendName() const;

 signals:
  void stageStarted(nesy::session::Stage stage, int round);
  // `fraction` in [0, 1], or < 0 when unknown. Coalesced: a burst delivers its latest.
  void progress(nesy::session::Stage stage, double fraction, const QString& text);
  void diagnostic(nesy::session::Stage stage, const nesy::session::Diagnostic& diagnostic);
  void attemptRecorded(const nesy::session::Attempt& attempt);
  void stageFinished(nesy::session::Stage stage, const nesy::session::Attempt& attempt);
  void logEntry(const nesy::session::LogEntry& entry);
  // The running attempt's reply as it streams in: all of it so far, not the latest piece.
  // Coalesced like progress: a burst of pieces is one signal with what they added. Each
  // attempt starts afresh (stageStarted comes first); the attempt's record, not the last
  // of these, is the answer — a stream that breaks off is recorded as a failure.
  void replyStreamed(const nesy::widgets::ReplyStream& stream);
  void busyChanged(bool busy);
  // The operator's action started by run() is over; `stage` is the one it reports as
  // (pipeline::reported_stage: Formulate for formulate + check). pipeline() is readable again.
  void stageDone(nesy::session::Stage stage, bool ok);
  // A stage threw (a bug in core, not a stage failure): the message.
  void failed(const QString& message);

 private:
  class Forwarder;
  using Job = std::function<bool(pipeline::Pipeline&)>;

  // `takesGoal`: the job reads the goal (describe, formulate, run), so a changed one applies.
  bool submit(session::Stage stage, Job job, bool takesGoal = false);
  // Builds the pipeline for `goal_` (at construction).
  void rebuild();
  // Applies a changed goal_ before a job: returns what the job must redo first.
  Job prepareGoal();

  pipeline::PipelineInput input_;  // what the pipeline is (re)built from
  std::unique_ptr<Forwarder> forwarder_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;
  std::string goal_;
  bool busy_ = false;
  std::size_t jobFirstAttempt_ = 0;
  std::shared_ptr<const CapturedImages> images_;
  QThreadPool pool_;  // one thread: stages run one at a time, in order
};

}  // namespace nesy::widgets
