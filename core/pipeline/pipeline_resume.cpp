// Pipeline::resume: a saved session picked up where it was left (the GUI's Open).
#include <fmt/format.h>
#include <algorithm>
#include <utility>

#include "llm/extract.h"
#include "pipeline/pipeline.h"
#include "session/attempt_queries.h"

namespace nesy::pipeline {
namespace {

// The attempt the stage's loop counts: an answer of the model (not cancelled, not lost in
// transport: those do not advance a loop's round, see take_turn).
bool counts_in_loop(const session::Attempt& a) {
  return !a.edited_by_operator && a.backend != "built-in translator" && !a.cancelled &&
         a.failure != llm::kTransportError && !a.reply.empty();
}

}  // namespace

void Pipeline::resume(session::Session saved) {
  Observer* const observer = std::exchange(in_.observer, nullptr);  // nothing new happens here
  session_ = std::move(saved);
  session_.settings = in_.recorded;  // how it runs from now on (each attempt names its own model)
  in_.scene = session_.scene;
  in_.goal = session_.goal;
  world_ = in_.scene.world;
  read_operator_goal();
  perception_.reset();
  problem_.reset();
  plan_.reset();
  schedule_.reset();
  program_checked_ = false;
  look_stale_ = false;
  trace_dispatched_ = false;
  trace_.reset();
  dry_run_world_.reset();
  open_attempts_.clear();
  rebuild_loops();
  try {
    derive_after_load();
  } catch (...) {
    in_.observer = observer;
    throw;
  }
  // The cell is where a dispatch left it. Without one it is the scene as it began: a run
  // without execution records its dry run's end as final_world, which no arm produced.
  const bool dispatched = std::any_of(session_.attempts.begin(), session_.attempts.end(),
                                      [](const session::Attempt& a) { return a.stage == Stage::Dispatch; });
  if (session_.final_world && dispatched) world_ = *session_.final_world;
  // The look derived above is of the scene as it began; a dispatch moved the cell since.
  look_stale_ = dispatched && world_ != in_.scene.world;
  // The session's clock goes on from its last event, so new attempts sort after the old.
  double last = 0;
  for (const session::Attempt& a : session_.attempts) last = std::max(last, a.started_at + a.seconds);
  for (const session::LogEntry& e : session_.log) last = std::max(last, e.time);
  started_ = std::chrono::steady_clock::now() -
             std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(last));
  in_.observer = observer;
}

// The two LLM loops' conversations as the attempts left them: the first prompt, the last
// reply, its simulated fault, whether it held an artifact, and the round reached. The
// pending feedback of a failed check is derived again with the check (derive_after_load);
// the planner's and the dry-run's are taken from their attempts.
void Pipeline::rebuild_loops() {
  problem_loop_ = {};
  program_loop_ = {};
  for (const session::Attempt& a : session_.attempts) {
    if (a.stage == Stage::Describe && a.edited_by_operator) problem_loop_ = {};
    const bool formulate = a.stage == Stage::Formulate, translate = a.stage == Stage::Translate;
    if (!formulate && !translate) continue;
    Loop& loop = formulate ? problem_loop_ : program_loop_;
    if (a.edited_by_operator) {
      loop.last_fault.clear();
      loop.unusable = false;
      continue;
    }
    if (!counts_in_loop(a)) continue;
    loop.round = a.round;
    if (a.round == 0) loop.first_prompt = a.prompt;
    loop.last_reply = a.reply;
    loop.last_fault = a.injected_fault;
    loop.unusable = a.artifact.empty();
    loop.unusable_reason = loop.unusable ? a.failure_message : std::string();
    if (loop.unusable)
      loop.feedback =
          fmt::format("the reply contained no {}: {}", formulate ? "problem file" : "program", a.failure_message);
  }
  // The last failure of each side, when it came after the loop's last answer.
  if (const session::Attempt* a = session::last_attempt_in_loop(session_, Stage::Formulate);
      a != nullptr && a->stage == Stage::Plan && !a->failure.empty())
    problem_loop_.feedback = a->failure == "problem.semantic.unreachable"
                                 ? "The planner proved that no plan reaches the goal:\n" + a->failure_message
                                 : "The planner stopped without a plan: " + a->failure_message;
  if (const session::Attempt* a = session::last_attempt_in_loop(session_, Stage::Translate);
      a != nullptr && a->stage == Stage::DryRun && !a->failure.empty())
    program_loop_.feedback = a->artifact;  // the steps done and the traceback, as sent then
}

// Runs the cheap stages again, quietly, to get back the pipeline's own products from the
// saved artifacts; the attempts and log entries they add are dropped again.
void Pipeline::derive_after_load() {
  const std::size_t attempts = session_.attempts.size();
  const std::size_t entries = session_.log.size();
  const std::string frame = session_.frame_png, saved_plan = session_.plan;
  const std::optional<std::vector<session::DetectionRecord>> edited = session_.edited_detections;
  const std::vector<session::Approval> approvals = session_.approvals;  // plan() would invalidate them
  const auto succeeded = [this, attempts](Stage stage) {
    for (std::size_t i = attempts; i-- > 0;)
      if (session_.attempts[i].stage == stage) return session_.attempts[i].failure.empty();
    return false;
  };
  // The simulated camera is deterministic: the same world gives the same detections.
  if (std::any_of(session_.attempts.begin(), session_.attempts.end(),
                  [](const session::Attempt& a) { return a.stage == Stage::Perceive && a.failure.empty(); }))
    perceive();
  // The operator's renames and deletes, over what the camera sees again.
  if (edited && perception_) {
    perception_->detections = detections_from_records(*edited, perception_->detections);
    perception_->atoms = perception::perceive_atoms(perception_->detections, world_.cell, &world_);
  }
  session_.edited_detections = edited;
  if (!session_.problem.empty()) check();
  if (problem_ && !saved_plan.empty() && succeeded(Stage::Plan)) {
    plan();
    if (session_.plan != saved_plan) {  // another plan than the one saved: the operator plans again
      plan_.reset();
      schedule_.reset();
    }
  }
  if (plan_ && !session_.program.empty()) check_code();
  session_.attempts.resize(attempts);
  session_.log.resize(entries);
  session_.frame_png = frame;
  session_.plan = saved_plan;
  session_.approvals = approvals;
}

}  // namespace nesy::pipeline
