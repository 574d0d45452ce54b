// Pipeline's two LLM loops (pipeline.h, "Replanning policy"): asking the model, one turn of a
// loop with its feedback and re-asks, the artifact taken from the answer, stuck detection,
// and the loops as run() runs them.
#include "pipeline/pipeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "llm/extract.h"
#include "llm/prompt_template.h"
#include "llm/prompt_values.h"
#include "llm/simulation_context.h"
#include "pipeline/shipped_text.h"
#include "script/translator.h"

namespace nesy::pipeline {
namespace {

// Failures no re-prompt can fix: the loop ends with them.
bool ends_loop(const std::string& failure) {
  return failure == kCancelledCode || failure == kStuck || failure == llm::kTransportError ||
         failure == llm::kNotUnderstood || failure == llm::kRefused || failure == llm::kNeedsVision ||
         failure == llm::kTruncated || failure.starts_with("pipeline.") || failure == "planner.error";
}

}  // namespace

std::optional<llm::Response> Pipeline::ask(AttemptRef a, std::vector<llm::Message> messages, const std::string& purpose,
                                           const pddl::Plan* plan, int max_tokens) {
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
  const Stage stage = a->stage;
  if (in_.observer != nullptr)
    request.on_stream = [this, stage](const llm::StreamDelta& piece) { in_.observer->reply_streamed(stage, piece); };
  a->prompt = request.messages.back().text;
  progress(stage, -1, "asking " + in_.llm->name() + " (" + purpose + ")");
  const llm::Result result = in_.llm->complete(request);
  if (!result.ok()) {
    a->failure = result.error.code == llm::kCancelled ? std::string(kCancelledCode) : result.error.code;
    a->failure_message = result.error.message;
    return std::nullopt;
  }
  const llm::Response& r = *result.response;
  a->reply = r.text;
  a->llm_seconds = r.latency_seconds;
  a->prompt_tokens = r.usage.prompt_tokens;
  a->completion_tokens = r.usage.completion_tokens;
  a->reasoning_tokens = r.usage.reasoning_tokens;
  a->tokens_reported = r.usage.reported;
  a->reasoning = r.reasoning;
  a->streamed = r.streamed;
  a->first_token_seconds = r.first_token_seconds;
  for (const std::string& note : r.notes) log("llm", note);
  a->model = r.model;
  a->backend = r.backend;
  a->simulated = r.simulated;
  a->injected_fault = r.injected_fault;
  return r;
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
    const AttemptRef a = begin(turn.stage, ++loop.round);
    std::vector<llm::Message> messages;
    if (loop.round == 0) {
      const llm::FilledPrompt prompt = llm::fill_prompt(turn.first_purpose, turn.first);
      if (!prompt.ok()) return finish(a, "pipeline.prompt", prompt.error);
      loop.first_prompt = prompt.text;
      messages.push_back({llm::Role::User, prompt.text, {}});
    } else {
      a->feedback = loop.feedback;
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
      return finish(a, a->failure, a->failure_message);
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
bool Pipeline::take_answer(Loop& loop, const LoopTurn& turn, AttemptRef a, const llm::Response& answer) {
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
  a->artifact = got.block->text;
  // The same text as the one that was rejected: asking again will not change it.
  const bool same = loop.round > 0 && !turn.target->empty() && a->artifact == *turn.target;
  *turn.target = a->artifact;
  invalidate_after(turn.stage);
  if (same)
    return finish(a, kStuck, fmt::format("the corrected {} is the same as the one that failed", turn.artifact_name));
  return finish(a);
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

std::optional<Stage> Pipeline::replan_stage() const {
  if (session_.attempts.empty()) return std::nullopt;
  const session::Attempt& last = session_.attempts.back();
  if (last.failure.empty() || ends_loop(last.failure)) return std::nullopt;
  const std::optional<Stage> loop = session::loop_of(last.stage);
  if (loop == Stage::Formulate && problem_loop_.round < in_.settings.replanning.max_replans) return Stage::Formulate;
  if (loop == Stage::Translate && plan_ && program_loop_.round < in_.settings.replanning.max_replans)
    return Stage::Translate;
  return std::nullopt;
}

bool Pipeline::run_problem_loop() {
  problem_loop_ = {};
  for (;;) {
    if (formulate() && check() && plan()) return true;
    if (ends_loop(session_.attempts.back().failure)) return false;
    if (problem_loop_.round >= in_.settings.replanning.max_replans) return false;
  }
}

bool Pipeline::run_program_loop() {
  program_loop_ = {};
  for (;;) {
    if (translate() && check_code() && dry_run()) return true;
    const std::string failure = session_.attempts.back().failure;
    if (failure == kStuck || program_loop_.round >= in_.settings.replanning.max_replans)
      break;  // to the fallback, if set
    if (ends_loop(failure)) return false;
  }
  if (!in_.settings.replanning.fallback_translator) return false;
  // The built-in translator writes the program the plan implies; it is checked and
  // dry-run like any other.
  const AttemptRef a = begin(Stage::Translate, ++program_loop_.round);
  const script::Translation t = script::translate_plan(world_, *plan_);
  if (!t.ok()) return finish(a, "code.translate", t.error);
  a->artifact = t.program;
  a->backend = "built-in translator";
  a->feedback = "the LLM's attempts are exhausted: the deterministic translator's program";
  session_.program = t.program;
  invalidate_after(Stage::Translate);
  finish(a);
  return check_code() && dry_run();
}

std::string Pipeline::pending_feedback(Stage loop) const {
  const Loop& l = loop == Stage::Translate ? program_loop_ : problem_loop_;
  return l.round < 0 ? std::string() : l.feedback;
}

void Pipeline::set_pending_feedback(Stage loop, std::string feedback) {
  (loop == Stage::Translate ? program_loop_ : problem_loop_).feedback = std::move(feedback);
}

}  // namespace nesy::pipeline
