#include "widgets/pipeline_controller.h"

#include <QMetaObject>
#include <cstdint>
#include <exception>
#include <mutex>
#include <utility>

#include "llm/chat.h"
#include "session/attempt_queries.h"
#include "widgets/captured_images.h"

namespace nesy::widgets {

using session::Stage;

namespace {

// The number of the session's latest perceive attempt (a look or a detection edit), 0 = none.
int latestPerceiveAttempt(const pipeline::Pipeline& p) {
  return session::last_attempt_number(p.session(), Stage::Perceive);
}

}  // namespace

// The core observer: called on the worker thread, it copies what it is told and posts it to
// the controller's thread. Progress is coalesced (the planner reports thousands of times a
// second): at most one progress event is queued at a time, and it delivers the latest. So is
// a streamed reply (a server sends a piece per token): the pieces are gathered here, and at
// most one event is queued, delivering the reply as far as it has come when it is handled.
class PipelineController::Forwarder final : public pipeline::Observer {
 public:
  explicit Forwarder(PipelineController* controller) : controller_(controller) {}

  void stage_started(Stage stage, int round) override {
    {
      // A new attempt: its reply starts empty. An event still queued for the last one
      // delivers nothing (its generation is gone); the attempt's record follows it anyway.
      const std::lock_guard<std::mutex> lock(mutex_);
      stream_ = ReplyStream{stage, round, {}, {}, 0, 0, 0};
      ++streamGeneration_;
      streamPosted_ = false;
    }
    post([stage, round](PipelineController* c) { emit c->stageStarted(stage, round); });
  }
  void reply_streamed(Stage stage, const llm::StreamDelta& piece) override {
    std::uint64_t generation = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (stream_.pieces == 0) stream_.first_piece_seconds = piece.at_seconds;
      stream_.stage = stage;
      stream_.text += piece.text;
      stream_.reasoning += piece.reasoning;
      stream_.last_piece_seconds = piece.at_seconds;
      ++stream_.pieces;
      if (streamPosted_) return;
      streamPosted_ = true;
      generation = streamGeneration_;
    }
    post([this, generation](PipelineController* c) {
      ReplyStream latest;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (generation != streamGeneration_) return;
        latest = stream_;
        streamPosted_ = false;
      }
      emit c->replyStreamed(latest);
    });
  }
  void progress(Stage stage, double fraction, const std::string& text) override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      pending_ = Progress{stage, fraction, text};
      if (progressPosted_) return;
      progressPosted_ = true;
    }
    post([this](PipelineController* c) {
      Progress latest;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        latest = pending_;
        progressPosted_ = false;
      }
      emit c->progress(latest.stage, latest.fraction, QString::fromStdString(latest.text));
    });
  }
  void diagnostic(Stage stage, const session::Diagnostic& d) override {
    post([stage, d](PipelineController* c) { emit c->diagnostic(stage, d); });
  }
  void attempt_recorded(const session::Attempt& attempt) override {
    post([attempt](PipelineController* c) { emit c->attemptRecorded(attempt); });
  }
  void stage_finished(Stage stage, const session::Attempt& attempt) override {
    post([stage, attempt](PipelineController* c) { emit c->stageFinished(stage, attempt); });
  }
  void log(const session::LogEntry& entry) override {
    post([entry](PipelineController* c) { emit c->logEntry(entry); });
  }

 private:
  struct Progress {
    Stage stage = Stage::Perceive;
    double fraction = -1;
    std::string text;
  };

  template <typename F>
  void post(F f) {
    // Queued on the controller: dropped if it is gone by then (its events go with it).
    PipelineController* c = controller_;
    QMetaObject::invokeMethod(
        c, [c, f = std::move(f)] { f(c); }, Qt::QueuedConnection);
  }

  PipelineController* controller_;
  std::mutex mutex_;
  Progress pending_;
  bool progressPosted_ = false;
  ReplyStream stream_;
  std::uint64_t streamGeneration_ = 0;
  bool streamPosted_ = false;
};

void PipelineController::registerMetaTypes() {
  qRegisterMetaType<nesy::session::Stage>("nesy::session::Stage");
  qRegisterMetaType<nesy::session::Attempt>("nesy::session::Attempt");
  qRegisterMetaType<nesy::session::Diagnostic>("nesy::session::Diagnostic");
  qRegisterMetaType<nesy::session::LogEntry>("nesy::session::LogEntry");
  qRegisterMetaType<nesy::widgets::ReplyStream>("nesy::widgets::ReplyStream");
}

PipelineController::PipelineController(pipeline::PipelineInput input, QObject* parent)
    : QObject(parent), input_(std::move(input)), forwarder_(std::make_unique<Forwarder>(this)) {
  registerMetaTypes();
  pool_.setMaxThreadCount(1);
  // A worker that lives as long as the controller: no thread start per stage.
  pool_.setExpiryTimeout(-1);
  goal_ = input_.goal;
  rebuild();
}

PipelineController::~PipelineController() {
  if (pipeline_) pipeline_->cancel();
  pool_.waitForDone();
}

void PipelineController::rebuild() {
  Q_ASSERT(!busy_);
  pipeline::PipelineInput in = input_;
  in.goal = goal_;
  in.observer = forwarder_.get();
  pipeline_ = std::make_unique<pipeline::Pipeline>(std::move(in));
}

QString PipelineController::backendName() const {
  return input_.llm ? QString::fromStdString(input_.llm->name()) : QString();
}

void PipelineController::setGoal(const QString& goal) {
  goal_ = goal.trimmed().toStdString();
}

// A goal that differs from the session's restarts the problem loop (Pipeline::set_goal).
PipelineController::Job PipelineController::prepareGoal() {
  if (goal_ == pipeline_->session().goal) return {};
  return [goal = goal_](pipeline::Pipeline& p) {
    p.set_goal(goal);
    return true;
  };
}

bool PipelineController::submit(Stage stage, Job job, bool takesGoal) {
  if (busy_) return false;
  // After a Stop the session goes on: the next job starts with the flag cleared.
  pipeline_->clear_cancel();
  Job first = takesGoal ? prepareGoal() : Job();
  jobFirstAttempt_ = pipeline_->session().attempts.size();
  busy_ = true;
  emit busyChanged(true);
  pipeline::Pipeline* p = pipeline_.get();
  const int shownPerceive = images_ ? images_->perceiveAttempt : 0;
  pool_.start([this, p, stage, shownPerceive, first = std::move(first), job = std::move(job)] {
    bool ok = false;
    QString error;
    try {
      ok = (!first || first(*p)) && job(*p);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
      p->fail_open_attempts(e.what());  // on the worker, before the UI may read the session
    }
    // A new perception's images are made here, not at the end on the UI thread.
    const int perceived = latestPerceiveAttempt(*p);
    const bool imagesChanged = perceived != shownPerceive;
    std::shared_ptr<const CapturedImages> images;
    if (imagesChanged && p->perception())
      images = std::make_shared<const CapturedImages>(widgets::capturedImages(*p->perception(), perceived));
    QMetaObject::invokeMethod(
        this,
        [this, stage, ok, error, imagesChanged, images = std::move(images)] {
          // Idle first: slots of the signals below may read the session or start a job.
          if (imagesChanged) images_ = images;
          busy_ = false;
          emit busyChanged(false);
          if (!error.isEmpty()) emit failed(error);
          emit stageDone(stage, ok);
        },
        Qt::QueuedConnection);
  });
  return true;
}

bool PipelineController::run(pipeline::Action action) {
  if (!canRun(action)) return false;
  // Describe and Formulate read the goal: a changed one is applied first.
  const bool takesGoal = action == pipeline::Action::Describe || action == pipeline::Action::Formulate;
  return submit(
      pipeline::reported_stage(*pipeline_, action),
      [action](pipeline::Pipeline& p) { return pipeline::run(p, action); }, takesGoal);
}

bool PipelineController::resume(session::Session saved) {
  if (busy_) return false;
  goal_ = saved.goal;
  return submit(Stage::Perceive, [saved = std::move(saved)](pipeline::Pipeline& p) mutable {
    p.resume(std::move(saved));
    return true;
  });
}

bool PipelineController::applyDescription(const QString& description) {
  if (busy_ || description.trimmed().isEmpty()) return false;
  pipeline_->set_description(description.toStdString());
  return true;
}

bool PipelineController::applyProblem(const QString& problem) {
  if (busy_ || problem.trimmed().isEmpty()) return false;
  pipeline_->set_problem(problem.toStdString());
  return true;
}

bool PipelineController::applyProgram(const QString& program) {
  if (busy_ || program.trimmed().isEmpty()) return false;
  pipeline_->set_program(program.toStdString());
  return true;
}

bool PipelineController::applyDetections(std::vector<perception::Detection> detections) {
  if (busy_ || !pipeline_->set_detections(std::move(detections))) return false;
  // The frame stays; only the boxes and their masks' overlay are made again.
  const int perceived = latestPerceiveAttempt(*pipeline_);
  images_ = std::make_shared<const CapturedImages>(
      images_ ? withDetections(*images_, pipeline_->perception()->detections, perceived)
              : widgets::capturedImages(*pipeline_->perception(), perceived));
  return true;
}

world::Issues PipelineController::applySectionPosition(const QString& section, double x, double y) {
  if (busy_) return {{"busy", "a stage is running"}};
  return pipeline_->set_section_position(section.toStdString(), x, y);
}

bool PipelineController::revertTo(int attemptNumber) {
  return !busy_ && pipeline_->revert_to(attemptNumber);
}

QString PipelineController::pendingFeedback(Stage loop) const {
  return busy_ ? QString() : QString::fromStdString(pipeline_->pending_feedback(loop));
}

bool PipelineController::setPendingFeedback(Stage loop, const QString& feedback) {
  if (busy_) return false;
  pipeline_->set_pending_feedback(loop, feedback.toStdString());
  return true;
}

void PipelineController::cancel() {
  if (busy_) pipeline_->cancel();
}

bool PipelineController::canRun(pipeline::Action action, pipeline::UnappliedEdits edits) const {
  if (busy_) return false;
  // Formulate reads the goal typed in the window, applied when the action starts.
  edits.goal = goal_;
  return pipeline::can_run(*pipeline_, action, edits);
}

std::optional<Stage> PipelineController::replanStage() const {
  if (busy_) return std::nullopt;
  return pipeline_->replan_stage();
}

}  // namespace nesy::widgets
