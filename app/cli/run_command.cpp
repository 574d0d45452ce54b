// `nesyplan run` (README "Command line"): the whole pipeline on a scene file — perceive, describe,
// formulate, check, plan, translate, check code, dry-run, and with --execute sim approve
// and execute on the simulated cell — printing each attempt, writing the session file.

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "llm/backend_factory.h"
#include "pddl/writer.h"
#include "pipeline/pipeline.h"
#include "pipeline_options.h"
#include "robot/robot_model.h"
#include "session/session_file.h"
#include "world/scene_file.h"

namespace nesy::cli {
namespace {

struct RunOptions {
  std::string scene;
  std::string goal;
  std::string session;
  std::string execute = "none";
  bool json = false;
  PipelineOptions pipeline;
};

// Prints each attempt as it is recorded, compiler-style for failures.
class PrintingObserver final : public pipeline::Observer {
 public:
  explicit PrintingObserver(std::ostream& out) : out_(out) {}
  void attempt_recorded(const session::Attempt& a) override {
    std::string what = a.failure.empty() ? "ok" : a.failure;
    std::string tokens;
    if (!a.tokens_reported) {
      tokens = ", tokens unknown";
    } else if (a.prompt_tokens + a.completion_tokens > 0) {
      tokens = fmt::format(", {} tokens{}{}", a.prompt_tokens + a.completion_tokens,
                           a.reasoning_tokens > 0 ? fmt::format(" ({} reasoning)", a.reasoning_tokens) : std::string(),
                           a.simulated ? " (simulated)" : "");
    }
    if (a.streamed && !a.simulated) tokens += fmt::format(", first token {:.2f} s", a.first_token_seconds);
    out_ << fmt::format("#{:<3} {:<10} {:<2} {:<40} {:.2f} s{}\n", a.number, session::to_string(a.stage),
                        a.round > 0 ? fmt::format("r{}", a.round) : std::string(), what, a.seconds, tokens);
    if (!a.failure_message.empty()) out_ << "      " << a.failure_message << "\n";
    if (!a.injected_fault.empty()) out_ << "      (the simulator injected: " << a.injected_fault << ")\n";
  }
  void log(const session::LogEntry& e) override {
    if (e.kind != "perception") out_ << fmt::format("      [{}] {}\n", e.kind, e.text);
  }

 private:
  std::ostream& out_;
};

// Whether execution ran at all (it may have stopped part-way).
bool executed(const session::Session& s) {
  return std::any_of(s.attempts.begin(), s.attempts.end(), [](const session::Attempt& a) {
    return a.stage == session::Stage::Dispatch && a.failure != pipeline::kNotApproved;
  });
}

int run(const RunOptions& o) {
  const world::SceneLoad load = world::load_scene(o.scene);
  if (!load.ok()) {
    std::cerr << "nesyplan run: " << load.error << "\n";
    return kExitErrors;
  }
  // A session that cannot be written is found before the run, not after it.
  if (!o.session.empty()) {
    const std::filesystem::path parent = std::filesystem::absolute(o.session).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(parent, ec) || ::access(parent.c_str(), W_OK) != 0) {
      std::cerr << "nesyplan run: " << o.session << ": cannot write the session there (" << parent.string()
                << " is not a writable folder)\n";
      return kExitErrors;
    }
  }
  PipelineParts parts = make_pipeline_parts(o.pipeline);
  if (!parts.error.empty()) {
    std::cerr << "nesyplan run: " << parts.error << "\n";
    return kExitErrors;
  }
  // Human-readable progress goes to stdout, or to stderr when stdout carries the JSON.
  PrintingObserver printer(o.json ? std::cerr : std::cout);
  pipeline::PipelineInput input;
  input.scene = *load.scene;
  input.goal = o.goal;
  input.llm = parts.llm;
  input.robot = parts.robot;
  input.recorded = parts.recorded;
  input.recorded.execute = o.execute;
  input.settings = parts.settings;
  input.observer = &printer;
  std::optional<pipeline::Pipeline> built;
  try {
    built.emplace(std::move(input));
  } catch (const std::exception& e) {
    std::cerr << "nesyplan run: " << e.what() << "\n";
    return kExitErrors;
  }
  pipeline::Pipeline& p = *built;
  const std::string outcome =
      p.run(o.execute == "sim" ? pipeline::Execute::Simulated : pipeline::Execute::None, "cli --execute sim");

  const session::Session& s = p.session();
  std::string session_error;
  if (!o.session.empty()) session_error = session::save_session(s, o.session);

  if (o.json) {
    nlohmann::json attempts = nlohmann::json::array();
    for (const session::Attempt& a : s.attempts) {
      nlohmann::json j{
          {"stage", session::to_string(a.stage)}, {"round", a.round}, {"failure", nullptr}, {"seconds", a.seconds}};
      if (!a.failure.empty()) j["failure"] = a.failure;
      if (!a.failure_message.empty()) j["message"] = a.failure_message;
      if (a.prompt_tokens + a.completion_tokens > 0) j["tokens"] = a.prompt_tokens + a.completion_tokens;
      if (!a.tokens_reported) j["tokens"] = nullptr;  // unknown, not zero
      if (a.reasoning_tokens > 0) j["reasoning_tokens"] = a.reasoning_tokens;
      if (a.streamed) j["first_token_seconds"] = a.first_token_seconds;
      if (!a.injected_fault.empty()) j["injected_fault"] = a.injected_fault;
      attempts.push_back(std::move(j));
    }
    nlohmann::json plan = nlohmann::json::array();
    if (const auto& pl = p.current_plan())
      for (const pddl::PlanStep& step : pl->steps) plan.push_back(pddl::to_pddl(step));
    nlohmann::json out{
        {"outcome", outcome},
        {"failure", s.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.failure)},
        {"attempts", attempts},
        {"plan", plan},
        {"goal_reached", s.goal_reached},
        {"executed", executed(s)},
        {"simulated_llm", parts.recorded.llm_backend == "sim"},
        {"session", o.session.empty() || !session_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.session)}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format("outcome: {}{}\n", outcome, s.failure.empty() ? "" : " (" + s.failure + ")");
    if (const auto& pl = p.current_plan()) {
      std::cout << fmt::format("plan ({} steps):\n", pl->steps.size());
      for (const pddl::PlanStep& step : pl->steps) std::cout << "  " << pddl::to_pddl(step) << "\n";
    }
    std::cout << fmt::format("goal reached: {} ({})\n", s.goal_reached ? "yes" : "no",
                             o.execute == "sim" ? "the simulated cell after execution" : "the dry-run's world");
    if (!o.session.empty() && session_error.empty()) std::cout << "session: " << o.session << "\n";
  }
  if (!session_error.empty()) {
    std::cerr << "nesyplan run: " << session_error << "\n";
    return kExitErrors;
  }
  return outcome == "success" ? kExitOk : kExitErrors;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Run the whole pipeline on a scene: perceive … dry-run (… execute)");
  sub->add_option("--scene", o->scene, "scene file (*.scene.json)")->required()->check(CLI::ExistingFile);
  sub->add_option("--goal", o->goal, "the operator's goal, as typed")->required();
  sub->add_option("--session", o->session, "write the session here (*.nesy)");
  sub->add_option("--execute", o->execute,
                  "none: stop after the dry-run; sim: approve and execute on the simulated cell")
      ->check(CLI::IsMember({"none", "sim"}))
      ->capture_default_str();
  sub->add_flag("--json", o->json, "print one JSON object (progress goes to stderr)");
  add_pipeline_options(*sub, o->pipeline);
  sub->add_flag("--open-loop", o->pipeline.open_loop, "do not look at the cell after each primitive while executing");
  sub->footer(
      "Exit status: 0 success, 1 failure or input error, 2 usage. With --llm sim every LLM answer is\n"
      "simulated (docs/llm-simulator.md) and labelled so.");
  return [o] { return run(*o); };
}

}  // namespace nesy::cli
