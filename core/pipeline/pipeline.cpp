// Pipeline (pipeline.h): construction, how an attempt is begun and finished, the stages that
// ask nobody (perceive, check, plan, check-code) and describe, and run() with its policy.
// The LLM loops, execution, operator edits and approval have their own files
// (pipeline_llm_loop.cpp, pipeline_execution.cpp, pipeline_edits.cpp, pipeline_approval.cpp).
#include "pipeline/pipeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "llm/prompt_template.h"
#include "llm/prompt_values.h"
#include "pddl/diagnostic.h"
#include "pddl/parse.h"
#include "pipeline/pipeline_parts.h"
#include "pipeline/problem_check.h"
#include "pipeline/run_summary.h"
#include "pipeline/shipped_text.h"
#include "planner/planner_registry.h"
#include "script/error.h"
#include "script/program.h"
#include "world/atoms.h"

namespace nesy::pipeline {

Pipeline::Pipeline(PipelineInput input) : in_(std::move(input)), started_(std::chrono::steady_clock::now()) {
  session_.scene = in_.scene;
  session_.goal = in_.goal;
  session_.settings = in_.recorded;
  world_ = in_.scene.world;
  read_operator_goal();
  domain_source_ = {"blocksworld.pddl", read_resource("domains/blocksworld.pddl")};
  // The settings' controller addresses, and for arms they leave out the scene file's.
  if (in_.settings.ur_cell) add_scene_controllers(*in_.settings.ur_cell, world_.cell);
}

double Pipeline::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

AttemptRef Pipeline::begin(Stage stage, int round) {
  session::Attempt a;
  a.number = static_cast<int>(session_.attempts.size()) + 1;
  a.stage = stage;
  a.round = round;
  a.started_at = now();
  session_.attempts.push_back(std::move(a));
  open_attempts_.push_back(session_.attempts.size() - 1);
  if (in_.observer != nullptr) in_.observer->stage_started(stage, round);
  return {session_, session_.attempts.size() - 1};
}

bool Pipeline::finish(AttemptRef attempt, const std::string& failure, const std::string& message) {
  std::erase(open_attempts_, attempt.index());
  session::Attempt& a = *attempt;  // nothing below records an attempt
  a.seconds = now() - a.started_at;
  if (cancel_.load() && failure.empty() == false) a.cancelled = true;
  a.failure = a.cancelled ? std::string(kCancelledCode) : failure;
  // A stage's own word on what the stop left behind (a dispatch: where the arms are) stays;
  // a backend's bare "cancelled" says nothing more than the stop itself.
  const bool says_nothing = message.empty() || message == "stopped by the operator" || message == "cancelled" ||
                            message == "request cancelled";
  a.failure_message = !a.cancelled   ? message
                      : says_nothing ? std::string("stopped by the operator")
                                     : "stopped by the operator; " + message;
  if (in_.observer != nullptr) {
    const Stage stage = a.stage;
    for (const session::Diagnostic& d : a.diagnostics) in_.observer->diagnostic(stage, d);
    in_.observer->attempt_recorded(a);
    in_.observer->stage_finished(stage, a);
  }
  return a.failure.empty();
}

bool Pipeline::missing(Stage stage, const std::string& what) {
  const AttemptRef a = begin(stage);
  return finish(a, "pipeline.input", fmt::format("{}: {}", to_string(stage), what));
}

bool Pipeline::stale(Stage stage) {
  const AttemptRef a = begin(stage);
  return finish(a, kStaleLook,
                fmt::format("{}: the cell has changed since the camera last looked (a dispatch moved it); describe "
                            "the scene again to plan from where the blocks are now",
                            to_string(stage)));
}

bool Pipeline::can_run(Stage stage) const {
  switch (stage) {
    case Stage::Perceive:
    case Stage::Describe:
      return true;
    case Stage::Formulate:
      // The goal is the caller's to have: the operator window applies the typed one as the
      // step starts (formulate itself refuses an empty goal).
      return !look_stale_ && !session_.description.empty();
    case Stage::Check:
      return !look_stale_ && !session_.problem.empty();
    case Stage::Plan:
      return !look_stale_ && problem_checked();
    case Stage::Translate:
      return !look_stale_ && plan_.has_value();
    case Stage::CheckCode:
      return !session_.program.empty();
    case Stage::DryRun:
      return !look_stale_ && plan_.has_value() && program_checked_;
    case Stage::Approve:
      return trace_.has_value() && !trace_dispatched_;
    case Stage::Dispatch:
      return dispatch_approved();
  }
  return false;
}

void Pipeline::progress(Stage stage, double fraction, const std::string& text) {
  if (in_.observer != nullptr) in_.observer->progress(stage, fraction, text);
}

void Pipeline::log(const std::string& kind, const std::string& text, const std::string& arm) {
  session_.log.push_back({now(), kind, arm, text});
  if (in_.observer != nullptr) in_.observer->log(session_.log.back());
}

bool Pipeline::perceive() {
  const AttemptRef a = begin(Stage::Perceive);
  if (cancel_.load()) return finish(a, kCancelledCode);
  try {
    perception_ = perceive_world(world_, in_.settings.camera);
  } catch (const std::exception& e) {
    return finish(a, "perception.failed", e.what());
  }
  session_.frame_png = encode_png(perception_->frame);
  look_stale_ = false;
  session_.edited_detections.reset();  // a new look: the operator's edits were of the last one
  a->artifact = perception_->summary();
  for (const std::string& note : perception_->atoms.notes)
    a->diagnostics.push_back({"note", "perception.note", 0, 0, 0, 0, note, ""});
  return finish(a);
}

bool Pipeline::describe() {
  const AttemptRef a = begin(Stage::Describe);
  const llm::FilledPrompt prompt = llm::fill_prompt("describe", {{"sections", llm::sections_value(world_.cell)}});
  if (!prompt.ok()) return finish(a, "pipeline.prompt", prompt.error);
  llm::Message user{llm::Role::User, prompt.text, {}};
  if (!session_.frame_png.empty()) user.images.push_back({"image/png", session_.frame_png});
  const auto reply = ask(a, {user}, "describe", nullptr);
  if (!reply) return finish(a, a->failure, a->failure_message);
  // A description cut at the token limit would be taken for the scene: the operator decides.
  if (reply->finish_reason == "length")
    return finish(a, llm::kTruncated,
                  fmt::format("the description was cut at the token limit of {} tokens", in_.settings.llm_max_tokens));
  session_.description = trimmed(reply->text);
  a->artifact = session_.description;
  invalidate_after(Stage::Describe);
  return finish(a);
}

bool Pipeline::check() {
  if (look_stale_) return stale(Stage::Check);
  if (session_.problem.empty()) return missing(Stage::Check, "no problem; run formulate first");
  const AttemptRef a = begin(Stage::Check, std::max(0, problem_loop_.round));
  ProblemCheckInput input;
  input.domain = &domain_source_;
  input.problem_text = session_.problem;
  if (in_.settings.perception_check && perception_) input.perceived = &perception_->atoms;
  const OperatorGoal* expected = in_.settings.goal_check && operator_goal_ ? &*operator_goal_ : nullptr;
  if (expected != nullptr) input.expected_goal = &expected->goal;
  ProblemCheck result = check_problem(input);
  a->diagnostics = result.diagnostics;
  a->artifact = fmt::format(
      "{} diagnostics; perception cross-check {}; goal cross-check {}", result.diagnostics.size(),
      input.perceived ? "on" : "off",
      expected ? "against " + expected->source : std::string("off (the goal is neither catalogued nor read)"));
  problem_.reset();
  if (!result.ok()) {
    problem_loop_.feedback = result.feedback;
    return finish(a, result.failure, result.message);
  }
  domain_ = std::move(result.domain);
  problem_ = std::move(result.problem);
  return finish(a);
}

bool Pipeline::plan() {
  if (look_stale_) return stale(Stage::Plan);
  if (!problem_ || !domain_) return missing(Stage::Plan, "no checked problem; run formulate and check first");
  const AttemptRef a = begin(Stage::Plan, std::max(0, problem_loop_.round));
  planner::SearchLimits limits;
  limits.time_seconds = in_.settings.planner_time_limit;
  limits.memory_bytes = static_cast<std::size_t>(in_.settings.planner_memory_mb * 1024 * 1024);
  limits.cancel = &cancel_;
  planner::PlanResult details;
  progress(Stage::Plan, -1, "searching with " + in_.settings.planner);
  const planner::SearchResult r = planner::run_planner(
      in_.settings.planner, *domain_, *problem_, in_.settings.planner_options, limits, &details,
      [this](const planner::SearchProgress& p) {
        progress(Stage::Plan, -1, fmt::format("{} states expanded, f = {}, {:.1f} s", p.expanded, p.f, p.seconds));
      });
  plan_.reset();
  schedule_.reset();
  switch (r.status) {
    case planner::SearchStatus::Solved: {
      std::string text;
      for (const std::string& step : r.plan) text += step + "\n";
      text += fmt::format("; cost = {} (unit cost)\n", r.cost);
      pddl::Diagnostics diags;
      plan_ = pddl::parse_plan(text, "plan", diags);
      schedule_ = details.schedule;
      session_.plan = text;
      a->artifact = text;
      if (schedule_) a->artifact += describe_lanes(*schedule_, r.plan);
      a->artifact += fmt::format("; {} expanded, {}\n", r.stats.expanded, r.planner);
      invalidate_after(Stage::Plan);
      return finish(a);
    }
    case planner::SearchStatus::Unsolvable:
      problem_loop_.feedback = "The planner proved that no plan reaches the goal:\n" + r.explanation;
      return finish(a, "problem.semantic.unreachable", r.explanation);
    case planner::SearchStatus::Limit:
      if (r.limit == planner::LimitKind::Cancelled) return finish(a, kCancelledCode);
      problem_loop_.feedback = fmt::format(
          "The planner stopped at its {} limit after {} expansions without a plan: the problem may be much "
          "larger than it needs to be, or its goal may be unreachable.",
          planner::to_string(r.limit), r.stats.expanded);
      return finish(a, "planner.limit", r.explanation.empty() ? "limit reached" : r.explanation);
    case planner::SearchStatus::Error:
      return finish(a, "planner.error", r.explanation);
  }
  return finish(a, "planner.error", "unknown planner status");
}

bool Pipeline::check_code() {
  if (session_.program.empty()) return missing(Stage::CheckCode, "no program; run translate first");
  const AttemptRef a = begin(Stage::CheckCode, std::max(0, program_loop_.round));
  program_checked_ = false;
  const std::vector<script::ScriptError> errors = script::check_robot_program(session_.program, world_.cell);
  std::string feedback;
  for (const script::ScriptError& e : errors) {
    a->diagnostics.push_back({"error", e.failure_code(), e.line(), 0, e.line(), 0, e.headline(), ""});
    feedback += script::format_error(e, session_.program) + "\n";
  }
  a->artifact = errors.empty() ? "static check clean" : feedback;
  if (!errors.empty()) {
    program_loop_.feedback = feedback;
    return finish(a, errors.front().failure_code(), errors.front().headline());
  }
  program_checked_ = true;
  return finish(a);
}

std::string Pipeline::end(const std::string& outcome, const std::string& failure) {
  session_.outcome = outcome;
  session_.failure = outcome == "success" ? std::string() : failure;
  return outcome;
}

void Pipeline::fail_open_attempts(const std::string& why) {
  // Innermost first: a dispatch attempt stays open while its replan's attempts run.
  while (!open_attempts_.empty()) finish({session_, open_attempts_.back()}, "pipeline.internal", why);
}

std::string Pipeline::run(Execute execute_mode, const std::string& approved_by) {
  try {
    return run_stages(execute_mode, approved_by);
  } catch (const std::exception& e) {
    // A bug or a broken installation, not the model's fault: the record stays consistent.
    fail_open_attempts(e.what());
    return end("failure", "pipeline.internal");
  }
}

std::string Pipeline::run_stages(Execute execute_mode, const std::string& approved_by) {
  const auto failed = [this] {
    const std::string f = session_.attempts.empty() ? std::string("pipeline.input") : session_.attempts.back().failure;
    return end(f == kCancelledCode ? "cancelled" : "failure", f);
  };
  replan_approver_ = execute_mode == Execute::Simulated ? approved_by : std::string();
  if (!perceive() || !describe()) return failed();
  if (!run_problem_loop()) return failed();
  if (!run_program_loop()) return failed();
  // Without execution, the dry-run's world is what the run produced.
  session_.final_world = *dry_run_world_;
  session_.goal_reached = goal_satisfied(*dry_run_world_);
  if (execute_mode == Execute::None) return end("success", {});
  // Execute::Simulated is the simulated cell whatever the settings say: a run approves its
  // own dry run, and only an operator's approval may move the real arms (dispatch()).
  if (!approve(approved_by) || !(in_.settings.ur_cell ? execute() : dispatch())) return failed();
  return end(session_.goal_reached ? "success" : "failure", session_.goal_reached ? "" : "exec.goal-not-reached");
}

bool Pipeline::goal_satisfied(const world::World& w) const {
  // What the operator meant (a catalogued task, or the goal as read); else the problem's :goal.
  std::vector<pddl::Atom> wanted;
  if (operator_goal_)
    wanted = world::goal_atoms(operator_goal_->goal);
  else if (problem_)
    wanted = goal_atoms_of(problem_->goal);
  if (wanted.empty() || !world::check_world(w).empty()) return false;
  const world::AtomDiff diff = world::diff_atoms(wanted, world::to_atoms(w));
  return diff.missing.empty();
}

}  // namespace nesy::pipeline
