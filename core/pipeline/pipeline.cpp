#include "pipeline/pipeline.h"

#include <absl/strings/ascii.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "about/resource_path.h"
#include "exec/dispatch_steps.h"
#include "exec/workspace_box.h"
#include "llm/extract.h"
#include "llm/fingerprint.h"
#include "llm/prompt_template.h"
#include "llm/prompt_values.h"
#include "llm/sim_goal_reader.h"
#include "llm/simulated_backend.h"  // match_task: the scene catalogue's task for a goal
#include "llm/simulation_context.h"
#include "pddl/diagnostic.h"
#include "pddl/parse.h"
#include "pddl/writer.h"
#include "pipeline/pipeline_parts.h"
#include "pipeline/problem_check.h"
#include "pipeline/run_summary.h"
#include "planner/planner_registry.h"
#include "script/effect_check.h"
#include "script/error.h"
#include "script/program.h"
#include "script/translator.h"
#include "world/atoms.h"
#include "world/problem.h"
#include "world/section_move.h"

namespace nesy::pipeline {
namespace {

// Shipped files the pipeline cannot work without: a missing one is a broken installation,
// said as such, not an empty prompt or an empty domain the LLM is then blamed for.
std::string read_resource(const std::string& relative) {
  const std::string path = about::resource_path(relative);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " (a file NeSyPlan ships; is the installation complete?)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// (Debian's abseil has its own string_view, hence the conversion.)
std::string trimmed(std::string_view text) {
  return std::string(absl::StripAsciiWhitespace(absl::string_view(text.data(), text.size())));
}

// Failures no re-prompt can fix: the loop ends with them.
bool ends_loop(const std::string& failure) {
  return failure == kCancelledCode || failure == kStuck || failure == llm::kTransportError ||
         failure == llm::kNotUnderstood || failure == llm::kRefused || failure == llm::kNeedsVision ||
         failure == llm::kTruncated || failure.starts_with("pipeline.") || failure == "planner.error";
}

// The sandbox's budgets for a run that plans motions as it goes: the wall-clock bound is
// for runaway programs, not for the motion planner's honest work.
script::Budgets execution_budgets() {
  script::Budgets b;
  b.max_seconds = 600;
  return b;
}

}  // namespace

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

session::Attempt& Pipeline::begin(Stage stage, int round) {
  session::Attempt a;
  a.number = static_cast<int>(session_.attempts.size()) + 1;
  a.stage = std::string(to_string(stage));
  a.round = round;
  a.started_at = now();
  session_.attempts.push_back(std::move(a));
  open_attempts_.push_back(session_.attempts.size() - 1);
  if (in_.observer != nullptr) in_.observer->stage_started(stage, round);
  return session_.attempts.back();
}

bool Pipeline::finish(session::Attempt& a, const std::string& failure, const std::string& message) {
  std::erase(open_attempts_, static_cast<std::size_t>(a.number - 1));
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
    const Stage stage = *parse_stage(a.stage);
    for (const session::Diagnostic& d : a.diagnostics) in_.observer->diagnostic(stage, d);
    in_.observer->attempt_recorded(a);
    in_.observer->stage_finished(stage, a);
  }
  return a.failure.empty();
}

bool Pipeline::missing(Stage stage, const std::string& what) {
  session::Attempt& a = begin(stage);
  return finish(a, "pipeline.input", fmt::format("{}: {}", to_string(stage), what));
}

bool Pipeline::stale(Stage stage) {
  session::Attempt& a = begin(stage);
  return finish(a, kStaleLook,
                fmt::format("{}: the cell has changed since the camera last looked (a dispatch moved it); describe "
                            "the scene again to plan from where the blocks are now",
                            to_string(stage)));
}

void Pipeline::after_moving_dispatch() {
  // The trace stays for what was done (the 3D view, the session), but it is spent; the
  // problem and plan stay readable, but no stage may build on them until the camera looks.
  for (session::Approval& ap : session_.approvals) ap.valid = false;
  trace_dispatched_ = true;
  look_stale_ = true;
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

std::optional<llm::Response> Pipeline::ask(session::Attempt& a, std::vector<llm::Message> messages,
                                           const std::string& purpose, const pddl::Plan* plan, int max_tokens) {
  llm::Request request;
  request.messages = std::move(messages);
  request.purpose = purpose;
  request.timeout_seconds = in_.settings.llm_timeout_seconds;
  request.max_tokens = max_tokens > 0 ? max_tokens : in_.settings.llm_max_tokens;
  request.cancel = &cancel_;
  auto context = std::make_shared<llm::SimulationContext>();
  context->world = world_;
  context->tasks = in_.scene.tasks;
  context->goal_text = session_.goal;
  if (plan != nullptr) context->plan = *plan;
  const bool fix = purpose.rfind("fix-", 0) == 0;
  if (fix) context->previous_fault = purpose == "fix-problem" ? problem_loop_.last_fault : program_loop_.last_fault;
  request.simulation = std::move(context);
  const Stage stage = *parse_stage(a.stage);
  if (in_.observer != nullptr)
    request.on_stream = [this, stage](const llm::StreamDelta& piece) { in_.observer->reply_streamed(stage, piece); };
  a.prompt = request.messages.back().text;
  progress(stage, -1, "asking " + in_.llm->name() + " (" + purpose + ")");
  const llm::Result result = in_.llm->complete(request);
  if (!result.ok()) {
    a.failure = result.error.code == llm::kCancelled ? std::string(kCancelledCode) : result.error.code;
    a.failure_message = result.error.message;
    return std::nullopt;
  }
  const llm::Response& r = *result.response;
  a.reply = r.text;
  a.llm_seconds = r.latency_seconds;
  a.prompt_tokens = r.usage.prompt_tokens;
  a.completion_tokens = r.usage.completion_tokens;
  a.reasoning_tokens = r.usage.reasoning_tokens;
  a.tokens_reported = r.usage.reported;
  a.reasoning = r.reasoning;
  a.streamed = r.streamed;
  a.first_token_seconds = r.first_token_seconds;
  for (const std::string& note : r.notes) log("llm", note);
  a.model = r.model;
  a.backend = r.backend;
  a.simulated = r.simulated;
  a.injected_fault = r.injected_fault;
  return r;
}

// ---- stages -------------------------------------------------------------------------

bool Pipeline::perceive() {
  session::Attempt& a = begin(Stage::Perceive);
  if (cancel_.load()) return finish(a, kCancelledCode);
  try {
    perception_ = perceive_world(world_, in_.settings.camera);
  } catch (const std::exception& e) {
    return finish(a, "perception.failed", e.what());
  }
  session_.frame_png = encode_png(perception_->frame);
  look_stale_ = false;
  session_.edited_detections.reset();  // a new look: the operator's edits were of the last one
  a.artifact = perception_->summary();
  for (const std::string& note : perception_->atoms.notes)
    a.diagnostics.push_back({"note", "perception.note", 0, 0, 0, 0, note, ""});
  return finish(a);
}

bool Pipeline::describe() {
  session::Attempt& a = begin(Stage::Describe);
  const llm::FilledPrompt prompt = llm::fill_prompt("describe", {{"sections", llm::sections_value(world_.cell)}});
  if (!prompt.ok()) return finish(a, "pipeline.prompt", prompt.error);
  llm::Message user{llm::Role::User, prompt.text, {}};
  if (!session_.frame_png.empty()) user.images.push_back({"image/png", session_.frame_png});
  const auto reply = ask(a, {user}, "describe", nullptr);
  if (!reply) return finish(a, a.failure, a.failure_message);
  // A description cut at the token limit would be taken for the scene: the operator decides.
  if (reply->finish_reason == "length")
    return finish(a, llm::kTruncated,
                  fmt::format("the description was cut at the token limit of {} tokens", in_.settings.llm_max_tokens));
  session_.description = trimmed(reply->text);
  a.artifact = session_.description;
  invalidate_after(Stage::Describe);
  return finish(a);
}

bool Pipeline::formulate() {
  if (look_stale_) return stale(Stage::Formulate);
  if (session_.description.empty()) return missing(Stage::Formulate, "no scene description; run describe first");
  if (session_.goal.empty()) return missing(Stage::Formulate, "no goal");
  LoopTurn turn{Stage::Formulate,
                "formulate",
                "fix-problem",
                llm::Artifact::Problem,
                "problem file",
                "pddl",
                &session_.problem,
                nullptr,
                {},
                {}};
  if (problem_loop_.round < 0) {
    turn.first = {{"domain", domain_source_.text},
                  {"domain_name", "blocksworld"},
                  {"sections", llm::sections_value(world_.cell)},
                  {"example_description", trimmed(read_resource("prompts/example/description.txt"))},
                  {"example_goal", trimmed(read_resource("prompts/example/goal.txt"))},
                  {"example_problem", trimmed(read_resource("prompts/example/problem.pddl"))},
                  {"description", session_.description},
                  {"goal", session_.goal}};
  } else {
    // The text that was rejected: the model's, or the operator's edit of it.
    turn.fix = {{"problem", trimmed(session_.problem)},
                {"feedback", trimmed(problem_loop_.feedback)},
                {"domain_name", "blocksworld"},
                {"description", session_.description},
                {"goal", session_.goal}};
  }
  return take_turn(problem_loop_, turn);
}

// One answer of an LLM loop: the first prompt, or — in the same conversation — the fix
// prompt or the re-ask after a reply without an artifact; then the artifact taken from the
// reply, refused as llm.format when there is none and as llm.stuck when it repeats itself.
bool Pipeline::take_turn(Loop& loop, const LoopTurn& turn) {
  const int ceiling = std::max(in_.settings.llm_max_tokens_ceiling, in_.settings.llm_max_tokens);
  for (int budget = in_.settings.llm_max_tokens;;) {
    session::Attempt& a = begin(turn.stage, ++loop.round);
    std::vector<llm::Message> messages;
    if (loop.round == 0) {
      const llm::FilledPrompt prompt = llm::fill_prompt(turn.first_purpose, turn.first);
      if (!prompt.ok()) return finish(a, "pipeline.prompt", prompt.error);
      loop.first_prompt = prompt.text;
      messages.push_back({llm::Role::User, prompt.text, {}});
    } else {
      a.feedback = loop.feedback;
      // The last reply had no artifact in it: ask for one, not for a correction of nothing.
      const llm::FilledPrompt prompt = loop.unusable ? llm::fill_prompt("ask-again", {{"error", loop.unusable_reason},
                                                                                      {"artifact", turn.artifact_name},
                                                                                      {"fence", turn.fence}})
                                                     : llm::fill_prompt(turn.fix_purpose, turn.fix);
      if (!prompt.ok()) return finish(a, "pipeline.prompt", prompt.error);
      // The same conversation: the model sees what it was asked and what it answered.
      messages = {{llm::Role::User, loop.first_prompt, {}},
                  {llm::Role::Assistant, loop.last_reply, {}},
                  {llm::Role::User, prompt.text, {}}};
    }
    const auto reply =
        ask(a, std::move(messages), loop.round == 0 ? turn.first_purpose : turn.fix_purpose, turn.plan, budget);
    if (!reply) {
      --loop.round;  // no answer (cancelled, transport): the next try asks the same again
      return finish(a, a.failure, a.failure_message);
    }
    if (reply->finish_reason == "length") {
      // Cut at the token limit: not the model's answer, and nothing for it to fix. The same
      // question again, with room for the answer, is its own attempt (the operator sees it).
      --loop.round;
      const std::string reasoning = reply->usage.reasoning_tokens > 0
                                        ? fmt::format(", {} of them reasoning", reply->usage.reasoning_tokens)
                                        : std::string();
      if (budget >= ceiling) {
        return finish(a, llm::kTruncated,
                      fmt::format("the reply was cut at the token limit of {} tokens{}, the ceiling: the answer does "
                                  "not fit (raise llm_max_tokens_ceiling, or give a smaller task)",
                                  budget, reasoning));
      }
      const int next = std::min(ceiling, 2 * budget);
      finish(a, llm::kTruncated,
             fmt::format("the reply was cut at the token limit of {} tokens{}; asking again with {}", budget, reasoning,
                         next));
      budget = next;
      continue;
    }
    return take_answer(loop, turn, a, *reply);
  }
}

// The artifact of an answer that came whole.
bool Pipeline::take_answer(Loop& loop, const LoopTurn& turn, session::Attempt& a, const llm::Response& answer) {
  const bool same_reply = loop.round > 0 && answer.text == loop.last_reply;
  loop.last_reply = answer.text;
  loop.last_fault = answer.injected_fault;
  const llm::ExtractResult got = llm::extract(answer.text, turn.artifact);
  if (!got.ok()) {
    loop.unusable = true;
    loop.unusable_reason = got.error;
    loop.feedback = fmt::format("the reply contained no {}: {}", turn.artifact_name, got.error);
    if (same_reply) return finish(a, kStuck, "the same reply again, still without an artifact: " + got.error);
    return finish(a, llm::kFormatError, got.error);
  }
  loop.unusable = false;
  a.artifact = got.block->text;
  // The same text as the one that was rejected: asking again will not change it.
  const bool same = loop.round > 0 && !turn.target->empty() && a.artifact == *turn.target;
  *turn.target = a.artifact;
  invalidate_after(turn.stage);
  if (same)
    return finish(a, kStuck, fmt::format("the corrected {} is the same as the one that failed", turn.artifact_name));
  return finish(a);
}

bool Pipeline::check() {
  if (look_stale_) return stale(Stage::Check);
  if (session_.problem.empty()) return missing(Stage::Check, "no problem; run formulate first");
  session::Attempt& a = begin(Stage::Check, std::max(0, problem_loop_.round));
  ProblemCheckInput input;
  input.domain = &domain_source_;
  input.problem_text = session_.problem;
  if (in_.settings.perception_check && perception_) input.perceived = &perception_->atoms;
  const OperatorGoal* expected = in_.settings.goal_check && operator_goal_ ? &*operator_goal_ : nullptr;
  if (expected != nullptr) input.expected_goal = &expected->goal;
  ProblemCheck result = check_problem(input);
  a.diagnostics = result.diagnostics;
  a.artifact = fmt::format(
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
  session::Attempt& a = begin(Stage::Plan, std::max(0, problem_loop_.round));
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
      a.artifact = text;
      if (schedule_) a.artifact += describe_lanes(*schedule_, r.plan);
      a.artifact += fmt::format("; {} expanded, {}\n", r.stats.expanded, r.planner);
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

bool Pipeline::translate() {
  if (look_stale_) return stale(Stage::Translate);
  if (!plan_) return missing(Stage::Translate, "no plan; run plan first");
  LoopTurn turn{Stage::Translate,
                "translate",
                "fix-program",
                llm::Artifact::Program,
                "program",
                "python",
                &session_.program,
                &*plan_,
                {},
                {}};
  if (program_loop_.round < 0) {
    turn.first = {{"arms", llm::arms_value(world_.cell)},
                  {"section_poses", llm::section_poses_value(world_.cell)},
                  {"plan", llm::plan_value(*plan_)}};
  } else {
    turn.fix = {{"program", trimmed(session_.program)},
                {"exception", trimmed(program_loop_.feedback)},
                {"plan", llm::plan_value(*plan_)}};
  }
  return take_turn(program_loop_, turn);
}

bool Pipeline::check_code() {
  if (session_.program.empty()) return missing(Stage::CheckCode, "no program; run translate first");
  session::Attempt& a = begin(Stage::CheckCode, std::max(0, program_loop_.round));
  program_checked_ = false;
  const std::vector<script::ScriptError> errors = script::check_robot_program(session_.program, world_.cell);
  std::string feedback;
  for (const script::ScriptError& e : errors) {
    a.diagnostics.push_back({"error", e.failure_code(), e.line(), 0, e.line(), 0, e.headline(), ""});
    feedback += script::format_error(e, session_.program) + "\n";
  }
  a.artifact = errors.empty() ? "static check clean" : feedback;
  if (!errors.empty()) {
    program_loop_.feedback = feedback;
    return finish(a, errors.front().failure_code(), errors.front().headline());
  }
  program_checked_ = true;
  return finish(a);
}

bool Pipeline::dry_run() {
  if (look_stale_) return stale(Stage::DryRun);
  if (!program_checked_ || !plan_ || !problem_)
    return missing(Stage::DryRun, "no checked program; run check-code first");
  session::Attempt& a = begin(Stage::DryRun, std::max(0, program_loop_.round));
  trace_.reset();
  trace_dispatched_ = false;
  dry_run_world_.reset();
  // The effect first, symbolically: fast, and it names the block that ends up wrong.
  const script::EffectCheck effect = script::check_effect(session_.program, world_, *domain_, *plan_);
  if (!effect.ok()) {
    std::string code = script::kEffectMismatchCode, message, feedback;
    if (effect.error) {
      code = effect.error->failure_code();
      message = effect.error->headline();
      feedback = script::format_error(*effect.error, session_.program);
    } else if (!effect.plan_error.empty()) {
      message = feedback = "the plan does not apply to the scene: " + effect.plan_error;
    } else {
      message = effect.mismatches.front();
      feedback = effect.mismatch_text();
    }
    a.diagnostics.push_back({"error", code, effect.error ? effect.error->line() : 0, 0, 0, 0, message, ""});
    a.artifact = feedback;
    program_loop_.feedback = feedback;
    return finish(a, code, message);
  }
  // Then with motions: every primitive planned with OMPL and checked with FCL.
  std::string error;
  std::vector<std::vector<pddl::Atom>> predicted = predicted_states(*domain_, problem_->init, *plan_, error);
  if (!error.empty()) return finish(a, "pipeline.input", "the plan does not apply to the problem: " + error);
  read_arm_positions();
  exec::SimulatedExecutor executor(world_, *in_.robot, in_.settings.executor, arm_joints_);
  std::string steps;
  const double total = static_cast<double>(plan_->steps.size());
  WatchedExecution watch(executor, std::move(predicted), in_.settings.camera, false, &cancel_, {},
                         [this, &steps, total](const std::string&, int step, const std::string& text) {
                           steps += text + "\n";
                           progress(Stage::DryRun, total > 0 ? std::min(1.0, step / total) : -1.0, text);
                         });
  const script::RunResult run = script::run_robot_program(session_.program, watch, world_.cell, execution_budgets());
  if (!run.ok()) {
    const std::string code = run.error->failure_code();
    const std::string feedback = script::format_error(*run.error, session_.program);
    a.diagnostics.push_back({"error", code, run.error->line(), 0, run.error->line(), 0, run.error->headline(), ""});
    a.artifact = steps + feedback;
    program_loop_.feedback = feedback;
    return finish(a, cancel_.load() ? kCancelledCode : code, run.error->headline());
  }
  trace_ = executor.trace();
  dry_run_world_ = executor.world();
  a.artifact = steps + dry_run_summary(*trace_);
  return finish(a);
}

bool Pipeline::approve(const std::string& by) {
  if (!trace_) return missing(Stage::Approve, "no successful dry-run to approve");
  if (trace_dispatched_)
    return missing(Stage::Approve,
                   "this dry run was dispatched already; its trajectories start where the arms no "
                   "longer stand (describe, plan and dry-run again)");
  session::Attempt& a = begin(Stage::Approve);
  session::Approval approval;
  approval.by = by;
  approval.at = now();
  approval.artifact_hash = approval_hash();
  approval.summary = approval_summary(*plan_, session_.program, *trace_);
  a.artifact = approval.summary;
  session_.approvals.push_back(std::move(approval));
  return finish(a);
}

bool Pipeline::dispatch_approved() const {
  return !session_.approvals.empty() && session_.approvals.back().valid && trace_ &&
         session_.approvals.back().artifact_hash == approval_hash();
}

std::optional<Stage> Pipeline::replan_stage() const {
  if (session_.attempts.empty()) return std::nullopt;
  const session::Attempt& last = session_.attempts.back();
  if (last.failure.empty() || ends_loop(last.failure)) return std::nullopt;
  const bool problem_side = last.stage == "formulate" || last.stage == "check" || last.stage == "plan";
  const bool program_side = last.stage == "translate" || last.stage == "check-code" || last.stage == "dry-run";
  if (problem_side && problem_loop_.round < in_.settings.max_replans) return Stage::Formulate;
  if (program_side && plan_ && program_loop_.round < in_.settings.max_replans) return Stage::Translate;
  return std::nullopt;
}

bool Pipeline::dispatch() {
  if (!dispatch_approved()) {
    session::Attempt& a = begin(Stage::Dispatch);
    return finish(a, kNotApproved, "nothing is dispatched without an approved dry-run of exactly these artifacts");
  }
  return in_.settings.ur_cell ? execute_on_ur() : execute();
}

bool Pipeline::execute_on_ur() {
  const PipelineSettings::UrCell& cell = *in_.settings.ur_cell;
  // By index: replanning after a fault appends attempts while this one is open.
  const std::size_t index = session_.attempts.size();
  session::Attempt& a = begin(Stage::Dispatch);
  std::string target = "target: UR controllers";
  for (const auto& [arm, endpoint] : cell.arms)
    target += fmt::format(" {}={}:{} (RTDE {})", arm, endpoint.host, endpoint.script_port, endpoint.rtde_port);
  a.artifact = target + "\n";
  log("dispatch", target);
  // Every arm of the cell must be reachable: a fault on one halts both.
  if (const auto missing = arms_without_controller(cell, world_.cell); !missing.empty())
    return finish(a, exec::kDispatchFaultCode,
                  fmt::format("no controller address for the {} arm{} (Settings → Execution, or the scene file's "
                              "arms[].controller): nothing was sent",
                              fmt::join(missing, " and "), missing.size() > 1 ? "s" : ""));
  const exec::ExecutionTrace& trace = *trace_;  // the approved dry run: dispatch_approved() checked its hash
  const std::vector<exec::DispatchStep> order = exec::dispatch_steps(trace);
  const std::size_t steps = order.size();
  std::size_t done = 0;
  exec::UrDispatchSettings settings = cell.dispatch;
  if (!settings.workspace)
    settings.workspace = exec::workspace_check(*in_.robot, world_.cell, exec::cell_workspace(world_.cell));
  exec::UrDispatcher dispatcher(cell.arms, settings);
  const exec::DispatchResult result =
      dispatcher.dispatch(trace, &cancel_, [this, steps, &done](const exec::DispatchLogEntry& entry) {
        using Kind = exec::DispatchLogEntry::Kind;
        // Every script whole (what the arm was told); the rest one line each.
        const bool script = entry.kind == Kind::Sent || entry.kind == Kind::Stop;
        log(exec::to_string(entry.kind),
            script ? fmt::format("[{:8.3f}] {}{}\n{}", entry.seconds, entry.delivered ? "" : "(not delivered) ",
                                 entry.kind == Kind::Sent ? "sent" : "stop", entry.text)
                   : exec::format_log_entry(entry),
            entry.arm);
        if (entry.kind == Kind::Confirmed)
          progress(Stage::Dispatch, static_cast<double>(++done) / static_cast<double>(steps), entry.text);
      });
  // Where the cell stands now: the blocks as far as the confirmed gripper events moved
  // them, the arms where RTDE last saw them.
  last_dispatch_ = result;
  const exec::DispatchObservation seen = exec::observe_dispatch(world_, trace, result);
  // Refused at the gate or never connected: nothing was sent, the session was not executed.
  // (A program delivered; a halt's stopj alone moved nothing.)
  const bool sent = std::any_of(result.log.begin(), result.log.end(), [](const exec::DispatchLogEntry& e) {
    return e.kind == exec::DispatchLogEntry::Kind::Sent && e.delivered;
  });
  if (result.ok || sent) {
    // The approval is spent: its trajectories start where the arms no longer stand (a plan
    // that starts and ends at the park poses would otherwise replay on moved blocks).
    for (session::Approval& ap : session_.approvals) ap.valid = false;
    trace_dispatched_ = true;
    // After a success the camera must look before anything is planned; after a fault
    // after_partial_dispatch looks itself (or says to).
    if (result.ok) look_stale_ = true;
    world_ = seen.world;
    for (const auto& [arm, q] : seen.joints) arm_joints_[arm] = q;
    session_.final_world = world_;
  }
  // A dispatch that sent nothing changed nothing, the goal's state included.
  if (result.ok || sent) session_.goal_reached = result.ok && goal_satisfied(world_);
  a.artifact += fmt::format("{} of {} steps confirmed\n", result.steps_confirmed, steps);
  if (result.ok) return finish(a);
  for (const auto& [arm, q] : seen.joints)
    log("state", fmt::format("{} arm last seen at [{:.4f}]", arm, fmt::join(q, ", ")), arm);
  if (!sent) return finish(a, result.code, result.message);
  return after_partial_dispatch(index, result, seen);
}

void Pipeline::read_arm_positions() {
  if (!in_.settings.ur_cell) return;
  const exec::UrDispatcher reader(in_.settings.ur_cell->arms, in_.settings.ur_cell->dispatch);
  for (const auto& [arm, reading] : reader.read_arms()) {
    if (world_.cell.arm(arm) == nullptr) continue;  // an endpoint for an arm this cell lacks
    if (reading.state) {
      arm_joints_[arm] = reading.state->actual_q;
      log("state",
          fmt::format("the {} arm stands at [{:.4f}] (read from its controller)", arm,
                      fmt::join(reading.state->actual_q, ", ")),
          arm);
    } else {
      const auto known = arm_joints_.find(arm);
      log("state",
          fmt::format("the {} arm's position could not be read ({}); the dry run starts from {}", arm, reading.error,
                      known != arm_joints_.end()
                          ? fmt::format("where it was last seen, [{:.4f}]", fmt::join(known->second, ", "))
                          : std::string("its park pose")),
          arm);
    }
  }
}

bool Pipeline::after_partial_dispatch(std::size_t index, const exec::DispatchResult& result,
                                      const exec::DispatchObservation& seen) {
  const auto attempt = [this, index]() -> session::Attempt& { return session_.attempts[index]; };
  const bool cancelled = result.fault == exec::DispatchFault::Cancelled;
  const std::string code = cancelled ? std::string(kCancelledCode) : result.code;
  attempt().artifact += fmt::format("stopped after {} of {} primitives\n", seen.primitives_done, trace_->steps.size());
  // The approved trajectories start where the arms no longer are, and the problem's :init
  // is no longer the cell: neither may be used again.
  if (cancelled || !seen.certain()) {
    invalidate_after(Stage::Perceive);
    look_stale_ = true;
    const std::string why =
        cancelled ? std::string("the operator stopped the arms")
                  : fmt::format("where the blocks are is not known ({})", fmt::join(seen.uncertain, "; "));
    log("fault", why + "; perceive the cell again to plan from where it is");
    return finish(attempt(), code,
                  cancelled
                      ? std::string("the arms stopped part-way: perceive the cell again to plan from where it is")
                      : fmt::format("{}; {}: perceive the cell again to plan from where it is", result.message, why));
  }
  // The old plan, trajectories and approval describe a start the cell has left, whatever
  // becomes of the replan (the checked problem stays: its goal is the replan's). The camera
  // looks at the cell as the arms left it; the pipeline replans from what it sees and what
  // the grippers hold, and the new dry run (from the arms' joints) waits for the operator's
  // approval.
  invalidate_after(Stage::Check);
  if (!perceive()) return finish(attempt(), code, result.message + "; the camera could not look at the cell again");
  Deviation deviation;
  deviation.step = static_cast<int>(seen.primitives_done);
  deviation.disagreements = {result.message};
  deviation.seen = *perception_;
  log("replan", fmt::format("the dispatch stopped after step {}: replanning from the observed state", deviation.step));
  const bool replanned = replan_from(
      deviation, world_, fmt::format("the dispatch stopped after step {}: {}", deviation.step, result.message));
  const session::Attempt& last = session_.attempts.back();
  const std::string next = replanned || last.failure == kNotApproved
                               ? std::string("a new dry run from the observed state waits for approval")
                               : fmt::format("replanning from the observed state failed: {}", last.failure_message);
  return finish(attempt(), code, fmt::format("{}; {}", result.message, next));
}

// ---- policy -------------------------------------------------------------------------

bool Pipeline::run_problem_loop() {
  problem_loop_ = {};
  for (;;) {
    if (formulate() && check() && plan()) return true;
    if (ends_loop(session_.attempts.back().failure)) return false;
    if (problem_loop_.round >= in_.settings.max_replans) return false;
  }
}

bool Pipeline::run_program_loop() {
  program_loop_ = {};
  for (;;) {
    if (translate() && check_code() && dry_run()) return true;
    const std::string failure = session_.attempts.back().failure;
    if (failure == kStuck || program_loop_.round >= in_.settings.max_replans) break;  // to the fallback, if set
    if (ends_loop(failure)) return false;
  }
  if (!in_.settings.fallback_translator) return false;
  // The built-in translator writes the program the plan implies; it is checked and
  // dry-run like any other.
  session::Attempt& a = begin(Stage::Translate, ++program_loop_.round);
  const script::Translation t = script::translate_plan(world_, *plan_);
  if (!t.ok()) return finish(a, "code.translate", t.error);
  a.artifact = t.program;
  a.backend = "built-in translator";
  a.feedback = "the LLM's attempts are exhausted: the deterministic translator's program";
  session_.program = t.program;
  invalidate_after(Stage::Translate);
  finish(a);
  return check_code() && dry_run();
}

std::string Pipeline::end(const std::string& outcome, const std::string& failure) {
  session_.outcome = outcome;
  session_.failure = outcome == "success" ? std::string() : failure;
  return outcome;
}

void Pipeline::fail_open_attempts(const std::string& why) {
  // Innermost first: a dispatch attempt stays open while its replan's attempts run.
  while (!open_attempts_.empty()) finish(session_.attempts[open_attempts_.back()], "pipeline.internal", why);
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

// ---- execution ----------------------------------------------------------------------

bool Pipeline::execute() {
  // By index: replanning appends attempts while this one runs.
  const std::size_t index = session_.attempts.size();
  begin(Stage::Dispatch).artifact = "target: simulated cell (no real arm moves)\n";
  const auto attempt = [this, index]() -> session::Attempt& { return session_.attempts[index]; };
  exec::SimulatedExecutor executor(world_, *in_.robot, in_.settings.executor, arm_joints_);
  int steps_before = 0;
  std::string failure, message;
  for (int replans = 0;; ++replans) {
    std::string error;
    auto predicted = predicted_states(*domain_, problem_->init, *plan_, error);
    if (!error.empty()) {
      failure = "pipeline.input";
      message = "the plan does not apply to the problem: " + error;
      break;
    }
    WatchedExecution::Disturbance disturbance;
    if (disturbance_)
      disturbance = [this, steps_before](int step, world::World& w) { return disturbance_(steps_before + step, w); };
    WatchedExecution watch(executor, std::move(predicted), in_.settings.camera, in_.settings.closed_loop, &cancel_,
                           disturbance, [this](const std::string& kind, int, const std::string& text) {
                             log(kind, text);
                             if (kind == "primitive") progress(Stage::Dispatch, -1, text);
                           });
    const script::RunResult run = script::run_robot_program(session_.program, watch, world_.cell, execution_budgets());
    steps_before += watch.steps_done();
    if (run.ok()) break;
    failure = cancel_.load() ? std::string(kCancelledCode) : run.error->failure_code();
    message = run.error->headline();
    if (!watch.deviation() || cancel_.load()) break;
    if (replans >= in_.settings.max_execution_replans) {
      message = "the cell keeps disagreeing with the plan; replan limit reached: " + message;
      break;
    }
    attempt().artifact += fmt::format("step {}: {}\n", steps_before, message);
    const Deviation deviation = *watch.deviation();
    if (!replan_from(deviation, executor.world(),
                     fmt::format("the cell differs from the plan after step {}: {}", deviation.step,
                                 fmt::join(deviation.disagreements, "; ")))) {
      world_ = executor.world();
      session_.final_world = world_;
      session_.goal_reached = goal_satisfied(world_);
      // The replan looked at the cell again (or said why it could not); what it left — a
      // new dry run waiting for the operator, or nothing — is current, not spent.
      const session::Attempt& failed = session_.attempts.back();
      const std::string code = failed.failure, why = failed.failure_message;
      return finish(attempt(), code, "replanning from the observed state failed: " + why);
    }
    failure.clear();
    message.clear();
  }
  world_ = executor.world();
  session_.final_world = world_;
  session_.goal_reached = goal_satisfied(world_);
  // Stopped before any arm moved: nothing happened, and the approval still holds.
  if (!executor.trace().segments.empty()) {
    for (const world::Arm& arm : world_.cell.arms) arm_joints_[arm.id] = executor.joints(arm.id);
    after_moving_dispatch();
  }
  attempt().artifact += dry_run_summary(executor.trace());
  return finish(attempt(), failure, message);
}

bool Pipeline::replan_from(const Deviation& deviation, const world::World& actual, const std::string& feedback) {
  // What the camera sees, plus what the grippers hold (the robot knows that without looking).
  std::vector<pddl::Atom> atoms = deviation.seen.atoms.plain();
  bool holding = false;
  for (const world::Arm& arm : actual.cell.arms)
    if (const world::Block* b = actual.held_by(arm.id)) {
      atoms.push_back(world::make_atom("holding", {b->id}));
      holding = true;
    }
  if (!holding) atoms.push_back(world::make_atom("arm-empty", {}));
  world::AtomsToWorld observed = world::from_atoms(actual, atoms);
  if (!observed.ok()) {
    std::string why;
    for (const world::Issue& i : observed.issues) why += i.message + "; ";
    log("fault", "cannot replan: what the camera sees is not a consistent state: " + why);
    session::Attempt& a = begin(Stage::Formulate, 0);
    return finish(a, "problem.semantic.perception-mismatch", "the observed state is inconsistent: " + why);
  }
  // The domain's `holding` names no arm; the executor knows which gripper holds what.
  for (world::Block& b : observed.world->blocks)
    if (b.on.kind == world::Support::Kind::Held)
      for (const world::Arm& arm : actual.cell.arms)
        if (const world::Block* held = actual.held_by(arm.id); held && held->id == b.id) b.on.id = arm.id;
  log("replan", fmt::format("replanning from the observed state after step {}", deviation.step));

  // The new problem: :init as seen now, the goal unchanged. Written by the pipeline, not
  // the LLM: the observation is already structured, and the LLM's goal was checked.
  pddl::Problem problem = world::make_problem(*observed.world, {}, {"replan", "blocksworld"});
  problem.goal = problem_->goal;
  problem_loop_ = {};
  problem_loop_.round = 0;
  session::Attempt& a = begin(Stage::Formulate, 0);
  a.feedback = feedback;
  a.backend = "pipeline (observed state)";
  a.artifact = pddl::write_problem(problem);
  session_.problem = a.artifact;
  world_ = *observed.world;
  perception_ = deviation.seen;
  session_.edited_detections.reset();
  invalidate_after(Stage::Formulate);
  finish(a);
  if (!check() || !plan() || !run_program_loop()) return false;
  // Nothing moves on a program nobody approved: run(Simulated) was told who approves (the
  // CLI's --execute sim, the benchmark); a dispatch from the GUI stops here for the operator.
  if (replan_approver_.empty()) {
    session::Attempt& wait = begin(Stage::Approve);
    return finish(wait, kNotApproved, "the replanned program waits for the operator's approval");
  }
  return approve(replan_approver_ + " (replan)");
}

// ---- edits and bookkeeping ------------------------------------------------------------

void Pipeline::invalidate_after(Stage stage) {
  // Each product goes when a stage before the one that makes it produced something new.
  const auto before = [stage](Stage maker) { return static_cast<int>(stage) < static_cast<int>(maker); };
  if (before(Stage::Check)) problem_.reset();
  if (before(Stage::Plan)) {
    plan_.reset();
    schedule_.reset();
  }
  if (before(Stage::CheckCode)) program_checked_ = false;
  if (before(Stage::DryRun)) {
    trace_.reset();
    dry_run_world_.reset();
  }
  if (before(Stage::Approve))
    for (session::Approval& ap : session_.approvals) ap.valid = false;
}

void Pipeline::record_edit(Stage stage, const std::string& text) {
  session::Attempt& a = begin(stage, 0);
  a.artifact = text;
  a.backend = "operator";
  a.edited_by_operator = true;
  finish(a);
}

void Pipeline::set_description(std::string text) {
  session_.description = std::move(text);
  problem_loop_ = {};  // a new description is a new question, not a fix of the old answer
  record_edit(Stage::Describe, session_.description);
  invalidate_after(Stage::Describe);
}

void Pipeline::read_operator_goal() {
  // The catalogue's task when the goal is one of its phrasings; else the goal language's
  // reading, taken against the cell as it is when the goal is given ("the block closest to
  // the basket" names a block now, not after the arms have moved it).
  operator_goal_.reset();
  if (const world::Task* task = llm::match_task(in_.scene.tasks, session_.goal))
    operator_goal_ = OperatorGoal{task->goal, "task '" + task->id + "'"};
  else if (llm::GoalReading r = llm::read_goal(world_, session_.goal); r.ok())
    operator_goal_ = OperatorGoal{*r.goal, "the goal as read"};
}

void Pipeline::set_goal(std::string goal) {
  session_.goal = std::move(goal);
  read_operator_goal();
  problem_loop_ = {};
  invalidate_after(Stage::Describe);
}

void Pipeline::set_problem(std::string pddl) {
  session_.problem = std::move(pddl);
  problem_loop_.last_fault.clear();  // the operator's text carries no simulated fault
  problem_loop_.unusable = false;
  record_edit(Stage::Formulate, session_.problem);
  invalidate_after(Stage::Formulate);
}

void Pipeline::set_program(std::string program) {
  session_.program = std::move(program);
  program_loop_.last_fault.clear();
  program_loop_.unusable = false;
  record_edit(Stage::Translate, session_.program);
  invalidate_after(Stage::Translate);
}

bool Pipeline::set_detections(std::vector<perception::Detection> detections) {
  if (!perception_) return false;
  perception_->detections = std::move(detections);
  perception_->atoms = perception::perceive_atoms(perception_->detections, world_.cell, &world_);
  session_.edited_detections = detection_records(perception_->detections);  // a reopened session keeps them
  record_edit(Stage::Perceive, perception_->summary());
  invalidate_after(Stage::Perceive);
  return true;
}

world::Issues Pipeline::set_section_position(const std::string& section, double x, double y) {
  world::Issues issues = world::check_section_move(world_.cell, section, x, y);
  if (!issues.empty()) return issues;
  const world::TableSection& before = *world_.cell.section(section);
  std::string change = fmt::format("moved {} ({}) from ({:.3f}, {:.3f}) to ({:.3f}, {:.3f})\n", before.id, before.label,
                                   before.pose.position.x, before.pose.position.y, x, y);
  world_.cell = world::with_section_moved(std::move(world_.cell), section, x, y);
  in_.scene.world.cell = world_.cell;
  session_.scene.world.cell = world_.cell;
  if (session_.final_world) session_.final_world->cell = world_.cell;  // a reopen starts from it
  if (perception_) {
    perception_->atoms = perception::perceive_atoms(perception_->detections, world_.cell, &world_);
    change += perception_->summary();
  }
  record_edit(Stage::Perceive, change);
  invalidate_after(Stage::Perceive);
  return issues;
}

std::string Pipeline::pending_feedback(Stage loop) const {
  const Loop& l = loop == Stage::Translate ? program_loop_ : problem_loop_;
  return l.round < 0 ? std::string() : l.feedback;
}

void Pipeline::set_pending_feedback(Stage loop, std::string feedback) {
  (loop == Stage::Translate ? program_loop_ : problem_loop_).feedback = std::move(feedback);
}

bool Pipeline::revert_to(int number) {
  if (number < 1 || number > static_cast<int>(session_.attempts.size())) return false;
  const session::Attempt& a = session_.attempts[static_cast<std::size_t>(number - 1)];
  if (a.artifact.empty()) return false;
  std::string artifact = a.artifact;  // copied: the edit appends an attempt
  if (a.stage == "describe") {
    set_description(std::move(artifact));
  } else if (a.stage == "formulate") {
    set_problem(std::move(artifact));
  } else if (a.stage == "translate") {
    set_program(std::move(artifact));
  } else {
    return false;
  }
  return true;
}

std::string Pipeline::approval_hash() const {
  std::string text = session_.problem + "\n--\n" + session_.plan + "\n--\n" + session_.program + "\n--\n";
  if (trace_)
    for (const exec::TimedSegment& s : trace_->segments) {
      text += fmt::format("{} {:.17g}", s.arm, s.start);
      for (const robot::Joints& q : s.motion.waypoints)
        for (double v : q) text += fmt::format(" {:.17g}", v);
      text += "\n";
    }
  return llm::sha256_hex(text);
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
