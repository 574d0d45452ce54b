// The simulated LLM: answers from the ground truth handed beside the prompt, injects each
// fault kind of docs/llm-simulator.md at its configured rate (checked over thousands of seeded
// answers against a 4-sigma binomial bound), really puts each fault into the text, repairs
// on request with the configured probability, refuses goals it cannot read, and is
// deterministic by seed. With every rate at zero, its problems check clean and are solved
// by the real planner, and its programs are exactly the plan's primitive calls.

#include <QtTest>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "llm/extract.h"
#include "llm/sim_describe.h"
#include "llm/simulated_backend.h"
#include "llm/simulation_context.h"
#include "pddl/analysis.h"
#include "pddl/parse.h"
#include "pddl/writer.h"
#include "script/effect_check.h"
#include "script/program.h"
#include "support/planner_test_helpers.h"
#include "world/atoms.h"
#include "world/problem.h"
#include "world/scenario.h"
#include "world/scene_file.h"

using namespace nesy;
using namespace nesy::llm;

namespace {

world::Scene load(const std::string& name) {
  const world::SceneLoad l = world::load_scene(test::resource_path("scenes/" + name + ".scene.json"));
  if (!l.ok()) qFatal("%s", l.error.c_str());
  return *l.scene;
}

std::string domain_text() {
  static const std::string text = test::read_file(test::resource_path("domains/blocksworld.pddl"));
  return text;
}

std::shared_ptr<SimulationContext> context(const world::Scene& scene, const std::string& goal) {
  auto c = std::make_shared<SimulationContext>();
  c->world = scene.world;
  c->tasks = scene.tasks;
  c->goal_text = goal;
  c->problem_name = scene.name;
  return c;
}

Request request(const std::string& purpose, std::shared_ptr<const SimulationContext> c) {
  Request r;
  r.purpose = purpose;
  r.messages.push_back(Message{Role::User, "The prompt text, which the simulator does not read.", {}});
  r.simulation = std::move(c);
  return r;
}

Response ask(SimulatedBackend& sim, const Request& r) {
  Result result = sim.complete(r);
  if (!result.ok()) qFatal("sim failed: %s", result.error.message.c_str());
  return *result.response;
}

SimulatedConfig zero_rates(std::uint64_t seed = 1) {
  SimulatedConfig c;
  c.seed = seed;
  c.rates = FaultRates();
  return c;
}

SimulatedConfig only(FaultKind kind, std::uint64_t seed = 1) {
  SimulatedConfig c = zero_rates(seed);
  c.rates.set(kind, 1.0);
  return c;
}

pddl::Analysis analyze_reply(const std::string& reply) {
  const ExtractResult e = extract(reply, Artifact::Problem);
  if (!e.ok()) qFatal("no problem in the reply: %s\n%s", e.error.c_str(), reply.c_str());
  const pddl::SourceText d{"blocksworld.pddl", domain_text()};
  const pddl::SourceText p{"problem.pddl", e.block->text};
  return pddl::analyze(d, &p);
}

std::set<std::string> strings(const std::vector<pddl::Atom>& atoms) {
  std::set<std::string> out;
  for (const pddl::Atom& a : atoms) out.insert(pddl::to_pddl(a));
  return out;
}

std::vector<pddl::Atom> goal_atoms_of(const pddl::Condition& c) {
  if (c.kind == pddl::Condition::Kind::Atom) return {c.atom};
  std::vector<pddl::Atom> out;
  for (const pddl::Condition& child : c.children) {
    for (pddl::Atom& a : goal_atoms_of(child)) out.push_back(std::move(a));
  }
  return out;
}

// A program run for real: the sandbox (core/script) executes it against the symbolic
// tracker from the scene's world, and the effect check compares where it leaves each
// block with the plan's final state. "" when it runs and matches; else the first error.
struct ProgramRun {
  std::string error;  // "" when it runs and matches; else the first error's text
  std::string code;   // its failure code (code.name, code.primitive, ...)
};
ProgramRun run(const std::string& program, const world::World& world, const pddl::Plan& plan) {
  pddl::Diagnostics d;
  const auto domain = pddl::parse_domain(domain_text(), "blocksworld.pddl", d);
  if (!domain) qFatal("domain does not parse");
  for (const script::ScriptError& e : script::check_robot_program(program, world.cell)) {
    return {e.headline(), e.failure_code()};
  }
  const script::EffectCheck check = script::check_effect(program, world, *domain, plan);
  if (check.error) return {check.error->headline(), check.error->failure_code()};
  if (!check.plan_error.empty()) return {check.plan_error, "plan"};
  if (!check.ok()) return {check.mismatch_text(), script::kEffectMismatchCode};
  return {};
}
std::string run_program(const std::string& program, const world::World& world, const pddl::Plan& plan) {
  return run(program, world, plan).error;
}

pddl::Plan to_plan(const std::vector<std::string>& steps) {
  std::string text;
  for (const std::string& s : steps) text += s + "\n";
  pddl::Diagnostics d;
  auto plan = pddl::parse_plan(text, "plan", d);
  if (!plan) qFatal("bad plan");
  return *plan;
}

// |observed - n p| within 4 standard deviations of the binomial (plus one for p near 0).
bool within_sampling_error(std::size_t observed, std::size_t n, double p) {
  const double mean = static_cast<double>(n) * p;
  const double sigma = std::sqrt(static_cast<double>(n) * p * (1 - p));
  return std::abs(static_cast<double>(observed) - mean) <= 4 * sigma + 1;
}

const std::string kStackGoal = "stack red at the bottom, green in the middle, blue on top, on the right side";

pddl::Plan stack_plan() {
  const world::Scene s = load("stack");
  const auto l = test::load_texts(domain_text(), world::problem_pddl(s.world, s.tasks.front().goal));
  planner::SearchOptions o;
  o.limits.time_seconds = 120;
  return to_plan(planner::plan(l.domain, l.problem, o).search.plan);
}

}  // namespace

class TestLlmSim : public QObject {
  Q_OBJECT

 private slots:
  void everyAnswerIsMarkedSimulated() {
    SimulatedBackend sim;
    auto c = context(load("stack"), kStackGoal);
    c->plan = stack_plan();
    for (const char* purpose : {"describe", "formulate", "translate", "fix-problem", "fix-program"}) {
      const Request r = request(purpose, c);
      const Response a = ask(sim, r);
      QVERIFY(a.simulated);
      QCOMPARE(a.backend, std::string("sim"));
      QCOMPARE(a.model, std::string("nesyplan-sim"));
      QCOMPARE(a.finish_reason, std::string("stop"));
      QCOMPARE(a.usage.prompt_tokens, static_cast<int>((r.messages.front().text.size() + 3) / 4));
      QCOMPARE(a.usage.completion_tokens, static_cast<int>((a.text.size() + 3) / 4));
      QVERIFY(a.latency_seconds >= 0);
    }
    Request with_image = request("describe", c);
    with_image.messages.front().images.push_back(Image{"image/png", "png bytes"});
    QCOMPARE(ask(sim, with_image).usage.prompt_tokens, estimate_tokens(with_image.messages.front().text) + 85);
  }

  void describeSaysWhereEachBlockIs() {
    SimulatedBackend sim;
    const std::string text = ask(sim, request("describe", context(load("stack"), ""))).text;
    QCOMPARE(text, std::string("- The green block is on section t2 (back centre).\n"
                               "- The red block is on the green block.\n"
                               "- The blue block is on the red block.\n"
                               "- Sections t1, t3, t4, t5 and t6 are empty.\n"
                               "- The basket is empty.\n"));
    const std::string letters = describe_scene(load("rearrange").world);
    QVERIFY2(letters.find("- Block Y (a white letter block) is on the blue block.\n") != std::string::npos,
             letters.c_str());
  }

  void faultFrequenciesMatchTheConfiguredRates_data() {
    QTest::addColumn<bool>("paper");
    QTest::newRow("paper defaults") << true;
    QTest::newRow("raised rates") << false;
  }

  void faultFrequenciesMatchTheConfiguredRates() {
    QFETCH(bool, paper);
    SimulatedConfig config;
    config.seed = 2024;
    if (!paper) {
      for (FaultKind k : fault_kinds(FaultStage::Problem)) config.rates.set(k, 0.1);
      for (FaultKind k : fault_kinds(FaultStage::Program)) config.rates.set(k, 0.2);
    }
    SimulatedBackend sim(config);
    const std::size_t n = 3000;
    std::map<std::string, std::size_t> problem_faults, program_faults;
    auto c = context(load("stack"), kStackGoal);
    c->plan = stack_plan();
    const Request formulate = request("formulate", c);
    const Request translate = request("translate", c);
    for (std::size_t i = 0; i < n; ++i) {
      ++problem_faults[ask(sim, formulate).injected_fault];
      ++program_faults[ask(sim, translate).injected_fault];
    }
    for (const auto& [stage, counts] :
         {std::pair{FaultStage::Problem, problem_faults}, std::pair{FaultStage::Program, program_faults}}) {
      std::size_t faulty = 0;
      for (FaultKind k : fault_kinds(stage)) {
        const auto it = counts.find(std::string(to_string(k)));
        const std::size_t observed = it == counts.end() ? 0 : it->second;
        faulty += observed;
        QVERIFY2(within_sampling_error(observed, n, config.rates.rate(k)),
                 (std::string(to_string(k)) + ": " + std::to_string(observed) + " of " + std::to_string(n)).c_str());
      }
      QVERIFY(within_sampling_error(faulty, n, config.rates.total(stage)));
      QCOMPARE(faulty + (counts.count("") != 0 ? counts.at("") : 0), n);  // nothing else was injected
    }
    if (paper) {  // Table 1's columns
      std::size_t syntax = 0, semantic = 0;
      for (FaultKind k : fault_kinds(FaultStage::Problem)) {
        const std::size_t c_k = problem_faults[std::string(to_string(k))];
        (category_of(k) == FaultCategory::Syntax ? syntax : semantic) += c_k;
      }
      QVERIFY(within_sampling_error(syntax, n, 0.066));
      QVERIFY(within_sampling_error(semantic, n, 0.167));
      QVERIFY(within_sampling_error(program_faults["pose-before-grasp"] + program_faults["misspelled-primitive"], n,
                                    0.033));
    }
  }

  void withRatesZeroProblemsCheckCleanAndSolveAndProgramsFollowThePlan() {
    SimulatedBackend sim(zero_rates());
    std::vector<world::Scene> scenes = {load("pickplace"), load("stack"), load("rearrange")};
    for (world::TaskKind kind : {world::TaskKind::PickPlace, world::TaskKind::Stack, world::TaskKind::Rearrange}) {
      for (std::uint64_t seed = 1; seed <= 8; ++seed) scenes.push_back(world::generate_scenario(kind, seed).scene);
    }
    planner::SearchOptions options;
    options.limits.time_seconds = 120;
    std::size_t answers = 0;
    for (const world::Scene& scene : scenes) {
      for (const world::Task& task : scene.tasks) {
        for (const std::string& phrasing : task.phrasings) {
          auto c = context(scene, phrasing);
          const Response a = ask(sim, request("formulate", c));
          QCOMPARE(a.injected_fault, std::string());
          const pddl::Analysis analysis = analyze_reply(a.text);
          QVERIFY2(analysis.ok(), (scene.name + ": " + phrasing + "\n" + test::dump(analysis.diagnostics)).c_str());
          QCOMPARE(strings(analysis.problem->init), strings(world::to_atoms(scene.world)));
          QCOMPARE(strings(goal_atoms_of(analysis.problem->goal)), strings(world::goal_atoms(task.goal)));
          const planner::PlanResult r = planner::plan(*analysis.domain, *analysis.problem, options);
          QVERIFY2(r.search.status == planner::SearchStatus::Solved, phrasing.c_str());
          const test::Loaded loaded{*analysis.domain, *analysis.problem};
          QVERIFY(test::validated_cost(loaded, r.search.plan).has_value());

          c->plan = to_plan(r.search.plan);
          const Response t = ask(sim, request("translate", c));
          QCOMPARE(t.injected_fault, std::string());
          const ExtractResult program = extract(t.text, Artifact::Program);
          QVERIFY2(program.ok(), t.text.c_str());
          const std::string error = run_program(program.block->text, scene.world, c->plan);
          QVERIFY2(error.empty(), (error + "\n" + program.block->text).c_str());
          ++answers;
        }
      }
    }
    QVERIFY(answers > 100);
  }

  void eachMoveGoesToTheArmThatReachesBothEnds() {
    // Columns t1/t4 are the left arm's, t3/t6 and the basket the right arm's; a move from
    // the middle column goes to the arm on the side of its destination.
    SimulatedBackend sim(zero_rates());
    auto c = context(load("pickplace"), "put the blue block in the basket");
    c->plan = to_plan({"(pickup blue t6)", "(putdown blue basket)", "(pickup red t4)", "(putdown red t1)",
                       "(pickup green t5)", "(putdown green t3)"});
    const std::string program = extract(ask(sim, request("translate", c)).text, Artifact::Program).block->text;
    std::vector<std::string> arms;
    static const std::regex pick(R"re(rw\.pick_up_object\(grasp_pose, arm="(\w+)"\))re");
    for (auto it = std::sregex_iterator(program.begin(), program.end(), pick); it != std::sregex_iterator(); ++it)
      arms.push_back((*it)[1]);
    QCOMPARE(arms, (std::vector<std::string>{"right", "left", "right"}));
  }

  void eachFaultIsReallyInTheText_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("evidence");
    QTest::newRow("domain-name") << "domain-name"
                                 << "pddl.check.domain-mismatch";
    QTest::newRow("unbalanced-parens") << "unbalanced-parens"
                                       << "pddl.syntax.unbalanced";
    QTest::newRow("object-name") << "object-name"
                                 << "pddl.check.unknown-object";
    QTest::newRow("on-vs-on-table") << "on-vs-on-table"
                                    << "pddl.check.type-mismatch";
    QTest::newRow("initial-relation") << "initial-relation"
                                      << "init differs";
    QTest::newRow("goal-order") << "goal-order"
                                << "goal differs";
    // What the sandbox's static check says, as the LLM will read it.
    QTest::newRow("pose-before-grasp") << "pose-before-grasp"
                                       << "NameError: name 'grasp_pose' is";
    QTest::newRow("misspelled-primitive") << "misspelled-primitive"
                                          << "AttributeError: module 'rw' has no attribute";
  }

  void eachFaultIsReallyInTheText() {
    QFETCH(QString, kind);
    QFETCH(QString, evidence);
    const FaultKind k = *parse_fault_kind(kind.toStdString());
    const std::string want = evidence.toStdString();
    for (const char* name : {"pickplace", "stack", "rearrange"}) {
      const world::Scene scene = load(name);
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        SimulatedBackend sim(only(k, seed));
        auto c = context(scene, scene.tasks.front().phrasings.front());
        const std::string row = std::string(name) + " seed " + std::to_string(seed);
        if (stage_of(k) == FaultStage::Program) {
          const world::StructuredGoal& g = scene.tasks.front().goal;
          const auto l = test::load_texts(domain_text(), world::problem_pddl(scene.world, g));
          planner::SearchOptions o;
          o.limits.time_seconds = 120;
          c->plan = to_plan(planner::plan(l.domain, l.problem, o).search.plan);
          const Response a = ask(sim, request("translate", c));
          QCOMPARE(a.injected_fault, kind.toStdString());
          const ProgramRun r = run(extract(a.text, Artifact::Program).block->text, scene.world, c->plan);
          QVERIFY2(r.error.find(want) != std::string::npos, (row + ": " + r.error).c_str());
          QCOMPARE(r.code, std::string(expected_failure(k)));  // the sandbox classifies it as promised
          continue;
        }
        const Response a = ask(sim, request("formulate", c));
        QCOMPARE(a.injected_fault, kind.toStdString());
        const pddl::Analysis analysis = analyze_reply(a.text);
        if (want.rfind("pddl.", 0) == 0) {
          QVERIFY2(!analysis.ok() && test::find_code(analysis.diagnostics, want) != nullptr,
                   (row + "\n" + test::dump(analysis.diagnostics)).c_str());
          continue;
        }
        // Semantic faults: the file checks clean and is solvable, but says the wrong thing.
        QVERIFY2(analysis.ok(), (row + "\n" + test::dump(analysis.diagnostics)).c_str());
        const auto truth_init = world::to_atoms(scene.world);
        const auto truth_goal = world::goal_atoms(scene.tasks.front().goal);
        if (k == FaultKind::InitialRelation) {
          QVERIFY(!world::diff_atoms(truth_init, analysis.problem->init).empty());
          // A consistent state, so only the comparison with perception can catch it.
          QVERIFY(world::from_atoms(scene.world, analysis.problem->init).ok());
          QCOMPARE(strings(goal_atoms_of(analysis.problem->goal)), strings(truth_goal));
        } else {
          QCOMPARE(strings(analysis.problem->init), strings(truth_init));
          QVERIFY(strings(goal_atoms_of(analysis.problem->goal)) != strings(truth_goal));
          QVERIFY(world::check_goal(scene.world, scene.tasks.front().goal).empty());
        }
        planner::SearchOptions o;
        o.limits.time_seconds = 120;
        QCOMPARE(planner::plan(*analysis.domain, *analysis.problem, o).search.status, planner::SearchStatus::Solved);
      }
    }
  }

  void repairProbabilityOneFixes() {
    const world::Scene scene = load("stack");
    const pddl::Plan plan = stack_plan();
    for (std::size_t i = 0; i < kFaultKindCount; ++i) {
      const FaultKind k = static_cast<FaultKind>(i);
      SimulatedConfig config = only(k, 7);
      config.repair_probability = 1;
      SimulatedBackend sim(config);
      auto c = context(scene, kStackGoal);
      c->plan = plan;
      const bool problem = stage_of(k) == FaultStage::Problem;
      const Response first = ask(sim, request(problem ? "formulate" : "translate", c));
      QCOMPARE(first.injected_fault, std::string(to_string(k)));
      c->previous_fault = first.injected_fault;
      const Response fixed = ask(sim, request(problem ? "fix-problem" : "fix-program", c));
      QCOMPARE(fixed.injected_fault, std::string());
      if (problem) {
        QVERIFY(fixed.text.find("step by step") != std::string::npos);
        const pddl::Analysis a = analyze_reply(fixed.text);
        QVERIFY2(a.ok(), test::dump(a.diagnostics).c_str());
        QCOMPARE(strings(a.problem->init), strings(world::to_atoms(scene.world)));
        QCOMPARE(strings(goal_atoms_of(a.problem->goal)), strings(world::goal_atoms(scene.tasks.front().goal)));
      } else {
        const std::string error = run_program(extract(fixed.text, Artifact::Program).block->text, scene.world, plan);
        QVERIFY2(error.empty(), error.c_str());
      }
    }
  }

  void repairProbabilityZeroKeepsTheFault() {
    SimulatedConfig config = only(FaultKind::ObjectName);
    config.repair_probability = 0;
    SimulatedBackend sim(config);
    auto c = context(load("stack"), kStackGoal);
    c->previous_fault = "object-name";
    for (int i = 0; i < 20; ++i)
      QCOMPARE(ask(sim, request("fix-problem", c)).injected_fault, std::string("object-name"));
  }

  void repairRateMatchesTheProbability() {
    SimulatedConfig config = zero_rates(99);
    config.repair_probability = 0.4;
    SimulatedBackend sim(config);
    auto c = context(load("rearrange"), "put X on blue, Y on red and Z on green");
    c->previous_fault = "goal-order";
    const std::size_t n = 2000;
    std::size_t repaired = 0;
    for (std::size_t i = 0; i < n; ++i) repaired += ask(sim, request("fix-problem", c)).injected_fault.empty() ? 1 : 0;
    QVERIFY2(within_sampling_error(repaired, n, 0.4), std::to_string(repaired).c_str());
  }

  void fixWithoutARecordedFaultIsClean() {
    SimulatedBackend sim(only(FaultKind::DomainName));  // first answers would all be broken
    auto c = context(load("stack"), kStackGoal);
    const Response a = ask(sim, request("fix-problem", c));  // e.g. after an operator's edit
    QCOMPARE(a.injected_fault, std::string());
    QVERIFY(analyze_reply(a.text).ok());
  }

  // A goal neither a phrasing nor readable in the goal language (tst_llm_sim_goals reads
  // the language itself): an llm.not-understood error naming the words, not a reply.
  void unknownGoalIsNotUnderstood() {
    SimulatedBackend sim(only(FaultKind::DomainName));
    const world::Scene scene = load("stack");
    for (const char* purpose : {"formulate", "fix-problem"}) {
      const Result r = sim.complete(request(purpose, context(scene, "make the blocks look nice")));
      QVERIFY(!r.ok());
      QCOMPARE(r.error.code, std::string(kNotUnderstood));
      QVERIFY2(r.error.message.find("'look'") != std::string::npos, r.error.message.c_str());
      for (const world::Task& t : scene.tasks)
        QVERIFY2(r.error.message.find("\"" + t.phrasings.front() + "\"") != std::string::npos, r.error.message.c_str());
    }
    // Case, spacing and a final full stop are not "guessing".
    QCOMPARE(
        match_task(scene.tasks, "  Stack red at the bottom,  green in the middle, blue on top, on the RIGHT side. "),
        &scene.tasks.front());
    QVERIFY(match_task(scene.tasks, "stack red at the bottom, green in the middle, blue on top") == nullptr);
    QVERIFY(match_task(scene.tasks, "") == nullptr);
  }

  void sameSeedSameAnswers() {
    const auto run = [](std::uint64_t seed) {
      SimulatedConfig config;
      config.seed = seed;
      for (FaultKind k : fault_kinds(FaultStage::Problem)) config.rates.set(k, 0.12);
      config.rates.set(FaultKind::MisspelledPrimitive, 0.3);
      SimulatedBackend sim(config);
      auto c = context(load("stack"), kStackGoal);
      c->plan = stack_plan();
      std::vector<std::string> answers;
      for (int i = 0; i < 60; ++i) {
        const Response a = ask(sim, request(i % 3 == 0 ? "translate" : "formulate", c));
        answers.push_back(a.injected_fault + "\n" + a.text);
      }
      return answers;
    };
    QCOMPARE(run(5), run(5));
    QVERIFY(run(5) != run(6));
  }

  void errorsForRequestsItCannotServe() {
    SimulatedBackend sim;
    Request bare;
    bare.purpose = "formulate";
    Result r = sim.complete(bare);
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(kTransportError));
    QVERIFY(r.error.message.find("no simulation context") != std::string::npos);
    r = sim.complete(request("summarise", context(load("stack"), "")));
    QVERIFY(!r.ok());
    QVERIFY(r.error.message.find("no answer for purpose 'summarise'") != std::string::npos);
    const std::atomic<bool> cancel{true};
    Request cancelled = request("describe", context(load("stack"), ""));
    cancelled.cancel = &cancel;
    r = sim.complete(cancelled);
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(kCancelled));
    auto c = context(load("stack"), "");
    c->plan = to_plan({"(fly blue)"});
    const Response refusal = ask(sim, request("translate", c));
    QVERIFY2(refusal.text.find("translates only pickup, putdown, stack and unstack") != std::string::npos,
             refusal.text.c_str());
  }

  void invalidConfigurationsAreRefused() {
    SimulatedConfig too_much;
    for (FaultKind k : fault_kinds(FaultStage::Problem)) too_much.rates.set(k, 0.2);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SimulatedBackend{too_much});
    SimulatedConfig negative;
    negative.rates.set(FaultKind::GoalOrder, -0.1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SimulatedBackend{negative});
    SimulatedConfig repair;
    repair.repair_probability = 1.5;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SimulatedBackend{repair});
  }

  void paperDefaults() {
    const FaultRates r = FaultRates::paper_defaults();
    QVERIFY(std::abs(r.total(FaultStage::Problem) - (0.066 + 0.167)) < 1e-12);
    QVERIFY(std::abs(r.total(FaultStage::Program) - 0.033) < 1e-12);
    QCOMPARE(r.rate(FaultKind::DomainName), 0.066 / 4);
    QCOMPARE(r.rate(FaultKind::GoalOrder), 0.167 / 2);
    QCOMPARE(expected_failure(FaultKind::UnbalancedParens), std::string_view("problem.syntax"));
    QCOMPARE(expected_failure(FaultKind::PoseBeforeGrasp), std::string_view("code.name"));
  }

  void programsUseOnlyTheTemplatesApi() {
    // The API text lives in resources/prompts/translate.txt; the simulator must speak it.
    const std::string api = test::read_file(test::resource_path("prompts/translate.txt"));
    SimulatedBackend sim(zero_rates());
    auto c = context(load("stack"), kStackGoal);
    c->plan = stack_plan();
    const std::string program = ask(sim, request("translate", c)).text;
    static const std::regex primitive(R"(rw\.(\w+)\()");
    std::size_t calls = 0;
    for (auto it = std::sregex_iterator(program.begin(), program.end(), primitive); it != std::sregex_iterator();
         ++it) {
      QVERIFY2(api.find("rw." + (*it)[1].str() + "(") != std::string::npos, (*it)[1].str().c_str());
      ++calls;
    }
    QCOMPARE(calls, c->plan.steps.size() * 2);
  }
};

QTEST_APPLESS_MAIN(TestLlmSim)
#include "tst_llm_sim.moc"
