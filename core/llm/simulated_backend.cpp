#include "llm/simulated_backend.h"

#include <cctype>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include "llm/sim_describe.h"
#include "llm/sim_goal_reader.h"
#include "llm/sim_problem.h"
#include "llm/sim_program.h"
#include "llm/simulation_context.h"
#include "world/phrasing.h"

namespace nesy::llm {

namespace {

struct Answer {
  std::string text;
  std::optional<FaultKind> fault;
  std::string not_understood = {};  // the goal did not read: kNotUnderstood with this message, no reply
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

// Goals it reads, to say beside what it did not understand: the scene's tasks' first
// phrasings, or for a scene without tasks a pick-and-place and a stack of its own blocks.
std::vector<std::string> example_goals(const SimulationContext& context) {
  std::vector<std::string> out;
  for (const world::Task& t : context.tasks) {
    if (!t.phrasings.empty() && out.size() < 3) out.push_back(t.phrasings.front());
  }
  const world::World& w = context.world;
  if (!out.empty() || w.blocks.empty()) return out;
  const std::vector<std::string> into = world::phrase_goal(
      w, world::TaskKind::PickPlace, {{{w.blocks.front().id, world::Support::table(w.cell.basket.id)}}});
  if (!into.empty()) out.push_back(into.front());
  const std::vector<std::string> free = w.free_sections();
  if (w.blocks.size() >= 2 && !free.empty()) {
    const std::vector<std::string> stack =
        world::phrase_goal(w, world::TaskKind::Stack,
                           {{{w.blocks[0].id, world::Support::table(free.back())},
                             {w.blocks[1].id, world::Support::block(w.blocks[0].id)}}});
    if (!stack.empty()) out.push_back(stack.front());
  }
  return out;
}

// One line: what it could not read, and goals it does read.
std::string not_understood(const SimulationContext& context, const std::string& problem) {
  std::string out = "the simulated LLM did not understand the goal: " + problem;
  const std::vector<std::string> examples = example_goals(context);
  for (std::size_t i = 0; i < examples.size(); ++i) {
    out += i == 0 ? ". It reads goals such as \"" : i + 1 == examples.size() ? "\" or \"" : "\", \"";
    out += examples[i];
  }
  return examples.empty() ? out : out + "\"";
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
  // A scene's own phrasing first, so catalogued goals (and the seeded benchmarks) read
  // exactly as they always have; then the goal language. A goal it cannot read draws no
  // random number: the answers after it stay those of the same seed.
  const world::Task* task = match_task(context.tasks, context.goal_text);
  GoalReading reading;
  if (task == nullptr) {
    reading = read_goal(context.world, context.goal_text);
    if (!reading.ok()) return Answer{{}, std::nullopt, not_understood(context, reading.problem)};
  }
  const world::StructuredGoal& goal = task != nullptr ? task->goal : *reading.goal;
  const std::optional<FaultKind> fault =
      fix ? kept_fault(context, FaultStage::Problem, config.repair_probability, random)
          : config.rates.draw(FaultStage::Problem, random.real());
  const SimulatedText problem = simulated_problem(
      context.world, goal, world::ProblemOptions{context.problem_name, context.domain_name}, fault, random);
  const std::string block = "```pddl\n" + problem.text + "```\n";
  // Slips it read through are said, so the operator sees the goal it took them for.
  std::string slips;
  for (const std::string& c : reading.corrections) slips += (slips.empty() ? " (I read " : " and ") + c;
  if (!slips.empty()) slips += ")";
  if (!fix)
    return Answer{"Here is the problem file for \"" + context.goal_text + "\"" + slips + ":\n\n" + block,
                  problem.fault};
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

  if (!answer.not_understood.empty()) {
    Result r;
    r.error = Error{kNotUnderstood, std::move(answer.not_understood), 0, 1};
    return r;
  }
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
  if (config_.stream && request.on_stream && !stream_answer(request, response, start)) {
    Result r;
    r.error = Error{kCancelled, "cancelled", 0, 1};
    return r;
  }
  response.latency_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Result result;
  result.response = std::move(response);
  return result;
}

bool SimulatedBackend::stream_answer(const Request& request, Response& response,
                                     std::chrono::steady_clock::time_point start) const {
  const auto since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const std::string& text = response.text;
  const std::size_t piece = static_cast<std::size_t>(std::max(1, config_.stream_piece_chars));
  std::size_t from = 0;
  while (from < text.size()) {
    // The piece ends after the first space past its length (or at the end), so no UTF-8
    // character is split.
    std::size_t to = std::min(text.size(), from + piece);
    while (to < text.size() && text[to - 1] != ' ' && text[to - 1] != '\n') ++to;
    if (from > 0 && config_.stream_interval_seconds > 0) {
      const auto until =
          std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 std::chrono::duration<double>(config_.stream_interval_seconds));
      while (std::chrono::steady_clock::now() < until) {
        if (request.cancel != nullptr && request.cancel->load()) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    if (request.cancel != nullptr && request.cancel->load()) return false;
    StreamDelta delta{since_start(), text.substr(from, to - from), {}};
    if (from == 0) response.first_token_seconds = delta.at_seconds;
    request.on_stream(delta);
    response.stream.push_back(std::move(delta));
    from = to;
  }
  response.streamed = true;
  return true;
}

}  // namespace nesy::llm
