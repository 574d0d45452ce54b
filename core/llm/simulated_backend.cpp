#include "llm/simulated_backend.h"

#include <cctype>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "llm/sim_describe.h"
#include "llm/sim_problem.h"
#include "llm/sim_program.h"
#include "llm/simulation_context.h"

namespace nesy::llm {

namespace {

struct Answer {
  std::string text;
  std::optional<FaultKind> fault;
};

std::string normalised(std::string_view s) {
  std::string out;
  for (char c : s) {
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (space && (out.empty() || out.back() == ' ')) continue;
    out += space ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '.' || out.back() == '!')) out.pop_back();
  return out;
}

std::string refusal(const SimulationContext& context) {
  if (context.tasks.empty()) {
    return "The simulated LLM (not a language model) has no tasks for this scene, so it cannot formulate any goal. "
           "Use a real model (--llm http).\n";
  }
  std::string out =
      "The simulated LLM (not a language model) understands only the goal phrasings of its scenarios, "
      "and \"" +
      context.goal_text + "\" is not one of them. It understands:\n";
  for (const world::Task& t : context.tasks) {
    for (const std::string& p : t.phrasings) out += "- " + p + "\n";
  }
  return out + "Type one of these, or use a real model (--llm http).\n";
}

// The analysis a fix answer gives: what was wrong with the answer it fixes.
std::string diagnosis(std::optional<FaultKind> previous) {
  if (!previous) return "I find nothing of mine to correct, so I write it again from the scene.";
  switch (*previous) {
    case FaultKind::DomainName:
      return "This is a syntax error: the problem names the wrong domain.";
    case FaultKind::UnbalancedParens:
      return "This is a syntax error: a parenthesis is missing in ':init'.";
    case FaultKind::ObjectName:
      return "This is a syntax error: the facts use object names that ':objects' does not declare.";
    case FaultKind::OnVsOnTable:
      return "This is a syntax error: 'on' relates two blocks and 'on-table' a block and a table; one fact mixes "
             "them up.";
    case FaultKind::InitialRelation:
      return "This is a semantic error: the initial state does not match the scene; two blocks are in each other's "
             "places.";
    case FaultKind::GoalOrder:
      return "This is a semantic error: the goal does not match the request; two blocks have swapped roles.";
    case FaultKind::PoseBeforeGrasp:
      return "The grasp pose is used before rw.get_grasp_pose computes it.";
    case FaultKind::MisspelledPrimitive:
      return "A primitive's name is misspelt.";
  }
  return {};
}

// The fault a fix answer keeps: the one it was asked to fix, unless it repairs it.
std::optional<FaultKind> kept_fault(const SimulationContext& context, FaultStage stage, double repair,
                                    world::SeededRandom& random) {
  const auto previous = parse_fault_kind(context.previous_fault);
  if (!previous || stage_of(*previous) != stage) return std::nullopt;
  return random.chance(repair) ? std::nullopt : previous;
}

// formulate (fix = false) and fix-problem (fix = true).
Answer answer_problem(const SimulationContext& context, bool fix, const SimulatedConfig& config,
                      world::SeededRandom& random) {
  const world::Task* task = match_task(context.tasks, context.goal_text);
  if (task == nullptr) return Answer{refusal(context), std::nullopt};
  const std::optional<FaultKind> fault =
      fix ? kept_fault(context, FaultStage::Problem, config.repair_probability, random)
          : config.rates.draw(FaultStage::Problem, random.real());
  const SimulatedText problem = simulated_problem(
      context.world, task->goal, world::ProblemOptions{context.problem_name, context.domain_name}, fault, random);
  const std::string block = "```pddl\n" + problem.text + "```\n";
  if (!fix) return Answer{"Here is the problem file for \"" + context.goal_text + "\":\n\n" + block, problem.fault};
  return Answer{
      "Let me analyse the planner output step by step.\n"
      "1. The problem file did not get through the checker and the planner.\n"
      "2. " +
          diagnosis(parse_fault_kind(context.previous_fault)) +
          "\n"
          "3. I correct that and keep the rest.\n\nThe corrected problem:\n\n" +
          block,
      problem.fault};
}

// translate (fix = false) and fix-program (fix = true).
Answer answer_program(const SimulationContext& context, bool fix, const SimulatedConfig& config,
                      world::SeededRandom& random) {
  const std::optional<FaultKind> fault =
      fix ? kept_fault(context, FaultStage::Program, config.repair_probability, random)
          : config.rates.draw(FaultStage::Program, random.real());
  const SimulatedProgram program = simulated_program(context.world, context.plan, fault, random);
  if (!program.program)
    return Answer{"The simulated LLM cannot translate this plan: " + program.error + ".\n", std::nullopt};
  const std::string block = "```python\n" + program.program->text + "```\n";
  if (!fix) {
    return Answer{
        "Here is the program for the " + std::to_string(context.plan.steps.size()) + "-step plan:\n\n" + block,
        program.program->fault};
  }
  return Answer{"Let me look at the error step by step.\n" + diagnosis(parse_fault_kind(context.previous_fault)) +
                    "\n\nThe corrected program:\n\n" + block,
                program.program->fault};
}

Result failure(const std::string& message) {
  Result r;
  r.error = Error{kTransportError, "simulated backend: " + message, 0, 1};
  return r;
}

}  // namespace

const world::Task* match_task(const std::vector<world::Task>& tasks, std::string_view goal_text) {
  const std::string goal = normalised(goal_text);
  if (goal.empty()) return nullptr;
  for (const world::Task& t : tasks) {
    for (const std::string& p : t.phrasings) {
      if (normalised(p) == goal) return &t;
    }
  }
  return nullptr;
}

int estimate_tokens(std::string_view text) {
  return static_cast<int>((text.size() + 3) / 4);
}

SimulatedBackend::SimulatedBackend(SimulatedConfig config) : config_(std::move(config)), random_(config_.seed) {
  if (const std::string e = config_.rates.validate(); !e.empty()) throw std::invalid_argument(e);
  if (!(config_.repair_probability >= 0 && config_.repair_probability <= 1))
    throw std::invalid_argument("the repair probability must be in [0, 1]");
}

Result SimulatedBackend::complete(const Request& request) {
  const auto start = std::chrono::steady_clock::now();
  if (request.cancel != nullptr && request.cancel->load()) {
    Result r;
    r.error = Error{kCancelled, "cancelled", 0, 0};
    return r;
  }
  if (!request.simulation) {
    return failure("the '" + request.purpose +
                   "' request carries no simulation context (the simulator answers from the world and goal handed "
                   "beside the prompt, not from its text)");
  }
  const SimulationContext& context = *request.simulation;
  const std::string& purpose = request.purpose;
  const std::scoped_lock lock(mutex_);

  Answer answer;
  if (purpose == "describe")
    answer.text = describe_scene(context.world);
  else if (purpose == "formulate" || purpose == "fix-problem")
    answer = answer_problem(context, purpose == "fix-problem", config_, random_);
  else if (purpose == "translate" || purpose == "fix-program")
    answer = answer_program(context, purpose == "fix-program", config_, random_);
  else
    return failure("no answer for purpose '" + purpose +
                   "' (it answers describe, formulate, translate, fix-problem and fix-program)");

  Response response;
  response.text = std::move(answer.text);
  response.finish_reason = "stop";
  for (const Message& m : request.messages) {
    response.usage.prompt_tokens += estimate_tokens(m.text) + 85 * static_cast<int>(m.images.size());
  }
  response.usage.completion_tokens = estimate_tokens(response.text);
  response.model = kSimulatedModel;
  response.backend = kSimulatedBackend;
  response.simulated = true;
  response.injected_fault = answer.fault ? std::string(to_string(*answer.fault)) : std::string();
  response.latency_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Result result;
  result.response = std::move(response);
  return result;
}

}  // namespace nesy::llm
