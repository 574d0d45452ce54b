// The replanning policy (core/pipeline/pipeline.h) and stage 4's checks
// (core/pipeline/problem_check.h), driven through pipeline::Pipeline with a scripted LLM on
// the paper's stacking cell (resources/scenes/stack.scene.json) and its catalogued goal.
//
// Every test queues the replies the "LLM" gives, in order, and then asserts on what the
// pipeline recorded (session().attempts: stage, round, failure, message, diagnostics,
// feedback) and on what it asked (the requests the scripted backend received).

#include <fmt/format.h>
#include <QtTest>

#include <algorithm>
#include <cctype>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "llm/chat.h"
#include "llm/simulated_backend.h"
#include "pipeline/observer.h"
#include "pipeline/pipeline.h"
#include "robot/robot_model.h"
#include "script/translator.h"
#include "support/pddl_test_helpers.h"
#include "world/problem.h"
#include "world/scene_file.h"

using namespace nesy;

namespace {

// ---- the scripted LLM -----------------------------------------------------------------

// TEST DOUBLE — NOT A LANGUAGE MODEL. ScriptedLlm stands in for an LLM backend so that the
// pipeline's replanning policy can be tested deterministically: it returns, in order, the
// replies (or errors) a test queued, and records every request it receives. It reads
// nothing of the prompt and decides nothing; when its queue is empty it calls the test's
// `otherwise` generator, or answers with an error that the test then sees as unexpected.
class ScriptedLlm final : public llm::Backend {
 public:
  struct Call {
    std::string purpose;
    std::vector<llm::Message> messages;
    int max_tokens = 0;
  };

  void reply(std::string text) { queue_.push_back({std::move(text), {}}); }
  // A reply cut at the token limit (finish_reason "length"), as a server sends one.
  void cut(std::string text) {
    Item item;
    item.text = std::move(text);
    item.cut = true;
    queue_.push_back(std::move(item));
  }
  void fail(std::string code, std::string message) {
    Item item;
    item.error = llm::Error{std::move(code), std::move(message), 0, 1};
    queue_.push_back(std::move(item));
  }
  // Replies for requests beyond the queue; `n` counts those requests from 0.
  void otherwise(std::function<std::string(const llm::Request&, int n)> generate) { generate_ = std::move(generate); }

  llm::Result complete(const llm::Request& request) override {
    calls_.push_back({request.purpose, request.messages, request.max_tokens});
    llm::Result result;
    std::string text;
    bool cut = false;
    if (!queue_.empty()) {
      Item item = std::move(queue_.front());
      queue_.pop_front();
      if (item.error) {
        result.error = *item.error;
        return result;
      }
      text = std::move(item.text);
      cut = item.cut;
    } else if (generate_) {
      text = generate_(request, generated_++);
    } else {
      ++unexpected_;
      result.error = {llm::kTransportError, "scripted LLM: no reply queued for '" + request.purpose + "'", 0, 1};
      return result;
    }
    llm::Response r;
    r.text = std::move(text);
    r.finish_reason = cut ? "length" : "stop";
    r.model = "scripted";
    r.backend = "scripted";
    r.usage = {100, static_cast<int>(r.text.size() / 4)};
    result.response = std::move(r);
    return result;
  }
  [[nodiscard]] std::string name() const override { return "scripted"; }

  [[nodiscard]] const std::vector<Call>& calls() const { return calls_; }
  [[nodiscard]] std::vector<std::string> purposes() const {
    std::vector<std::string> out;
    for (const Call& c : calls_) out.push_back(c.purpose);
    return out;
  }
  [[nodiscard]] int unexpected() const { return unexpected_; }
  [[nodiscard]] std::size_t queued() const { return queue_.size(); }

 private:
  struct Item {
    std::string text;
    std::optional<llm::Error> error;
    bool cut = false;
  };
  std::deque<Item> queue_;
  std::function<std::string(const llm::Request&, int)> generate_;
  std::vector<Call> calls_;
  int generated_ = 0;
  int unexpected_ = 0;
};

// ---- replies that read like an LLM's ----------------------------------------------------

const char* const kGoal = "stack red at the bottom, green in the middle, blue on top, on the right side";
const char* const kCoT =
    "Analyse the planner output step by step, decide whether the error is syntax or semantic, then return the "
    "corrected problem.";

std::string describe_reply() {
  return "The table holds three blocks in one tower at the back centre section:\n"
         "- The green block is on section t2 (back centre).\n"
         "- The red block is on the green block.\n"
         "- The blue block is on the red block.\n"
         "- Sections t1, t3, t4, t5 and t6 are empty, and so is the basket.\n";
}

std::string problem_reply(const std::string& pddl) {
  return "Let me work through the scene. The tower is green, red, blue from the bottom, at t2, and the request wants "
         "red at the bottom on the right side (t6).\n\nHere is the problem file:\n\n```pddl\n" +
         pddl + "```\n\nThe initial state follows the description, and the goal builds the new tower on t6.\n";
}

std::string program_reply(const std::string& program) {
  return "Here is the robot program for the plan, one block per step:\n\n```python\n" + program +
         "```\n\nEach pick detects the block again, since blocks move.\n";
}

// `text` with the first `from` replaced by `to`; the test fails if `from` is absent.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) qFatal("replaced(): '%s' is not in the text", from.c_str());
  text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `needle`, 0 when absent.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// Runs of white space as one space: prompt templates wrap sentences over lines.
std::string squeezed(const std::string& text) {
  std::string out;
  bool space = false;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      space = true;
      continue;
    }
    if (space && !out.empty()) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

std::string show(const session::Session& s) {
  std::string out;
  for (const session::Attempt& a : s.attempts)
    out += fmt::format("  #{} {} r{} [{}] {}\n", a.number, std::string(nesy::session::to_string(a.stage)), a.round,
                       a.failure, a.failure_message);
  return out;
}

std::vector<const session::Attempt*> of_stage(const session::Session& s, session::Stage stage) {
  std::vector<const session::Attempt*> out;
  for (const session::Attempt& a : s.attempts)
    if (a.stage == stage) out.push_back(&a);
  return out;
}

// An observer that writes every call down, in order, as one line each.
class RecordingObserver final : public pipeline::Observer {
 public:
  struct Event {
    std::string kind;  // "started", "diagnostic", "recorded", "finished", "log", "progress"
    std::string stage;
    int round = 0;
    int number = 0;  // the attempt's, for recorded/finished
    std::string code;
    std::size_t diagnostics = 0;  // recorded/finished: the attempt's count
  };
  void stage_started(session::Stage stage, int round) override {
    events.push_back({"started", std::string(session::to_string(stage)), round, 0, {}, 0});
  }
  void diagnostic(session::Stage stage, const session::Diagnostic& d) override {
    events.push_back({"diagnostic", std::string(session::to_string(stage)), 0, 0, d.code, 0});
  }
  void attempt_recorded(const session::Attempt& a) override {
    events.push_back({"recorded", std::string(nesy::session::to_string(a.stage)), a.round, a.number, a.failure,
                      a.diagnostics.size()});
  }
  void stage_finished(session::Stage stage, const session::Attempt& a) override {
    events.push_back(
        {"finished", std::string(session::to_string(stage)), a.round, a.number, a.failure, a.diagnostics.size()});
  }
  std::vector<Event> events;
};

}  // namespace

class TestPipelinePolicy : public QObject {
  Q_OBJECT

 private:
  world::Scene scene_;
  std::shared_ptr<const robot::RobotModel> robot_;
  std::string good_problem_;      // world::problem_pddl of the scene and its first task
  std::string good_program_;      // what the simulated backend writes for the planner's plan
  std::string good_plan_;         // the planner's plan (IPC)
  std::string fallback_program_;  // script::translate_plan's program for it

  pipeline::PipelineInput input(std::shared_ptr<llm::Backend> backend, int max_replans = 4) const {
    pipeline::PipelineInput in;
    in.scene = scene_;
    in.goal = kGoal;
    in.llm = std::move(backend);
    in.robot = robot_;
    in.settings.camera.width = 640;  // fast; perception still agrees with the scene (initTestCase)
    in.settings.camera.height = 360;
    in.settings.replanning.max_replans = max_replans;
    return in;
  }

  // perceive + describe (one scripted reply), ready for formulate.
  static bool described(pipeline::Pipeline& p, ScriptedLlm& llm) {
    llm.reply(describe_reply());
    return p.perceive() && p.describe();
  }

  // perceive … plan, all clean, ready for translate.
  bool planned(pipeline::Pipeline& p, ScriptedLlm& llm) const {
    if (!described(p, llm)) return false;
    llm.reply(problem_reply(good_problem_));
    return p.formulate() && p.check() && p.plan();
  }

 private slots:
  void initTestCase() {
    const world::SceneLoad load = world::load_scene(test::resource_path("scenes/stack.scene.json"));
    QVERIFY2(load.ok(), load.error.c_str());
    scene_ = *load.scene;
    QVERIFY(!scene_.tasks.empty());
    QVERIFY(llm::match_task(scene_.tasks, kGoal) == &scene_.tasks.front());
    robot_ = std::make_shared<const robot::RobotModel>(robot::load_robot_model(robot::default_robot_model_path()));
    good_problem_ = world::problem_pddl(scene_.world, scene_.tasks.front().goal);

    // The reference run: the simulated backend with no faults, at the suite's camera size.
    llm::SimulatedConfig config;
    config.rates = llm::FaultRates();
    pipeline::Pipeline sim(input(std::make_shared<llm::SimulatedBackend>(config)));
    QCOMPARE(sim.run(pipeline::Execute::None), std::string("success"));
    QVERIFY(sim.session().goal_reached);
    const auto formulated = of_stage(sim.session(), session::Stage::Formulate);
    const auto checked = of_stage(sim.session(), session::Stage::Check);
    const auto translated = of_stage(sim.session(), session::Stage::Translate);
    QCOMPARE(formulated.size(), std::size_t(1));
    QCOMPARE(checked.size(), std::size_t(1));
    QCOMPARE(translated.size(), std::size_t(1));
    QCOMPARE(formulated.front()->artifact, good_problem_);  // the sim writes what problem_pddl writes
    // At 640x360 the camera still supports every :init atom of the correct problem.
    QVERIFY2(contains(checked.front()->artifact, "perception cross-check on"), checked.front()->artifact.c_str());
    QVERIFY(checked.front()->failure.empty());
    QVERIFY(checked.front()->diagnostics.empty());
    QVERIFY(sim.perception().has_value());
    good_program_ = translated.front()->artifact;
    good_plan_ = sim.session().plan;
    QVERIFY(sim.current_plan().has_value());
    QCOMPARE(sim.current_plan()->steps.size(), std::size_t(8));
    // The deterministic translator's program for the same plan (the fallback's): the same
    // moves, without the simulator's arm assignments.
    const script::Translation t = script::translate_plan(scene_.world, *sim.current_plan());
    QVERIFY2(t.ok(), t.error.c_str());
    fallback_program_ = t.program;
    QVERIFY(fallback_program_ != good_program_);
  }

  // ---- 1. syntax ------------------------------------------------------------------------

  void syntax_error_is_fed_back_stage_by_stage() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(described(p, *llm));

    const std::string broken = replaced(good_problem_, "(on red green)", "(on red green");  // one ')' dropped in :init
    const int broken_line = line_of(broken, "(on red green\n");
    const int broken_column = static_cast<int>(std::string("    (on red green").size()) + 1;  // where ')' belongs
    QVERIFY(broken_line > line_of(broken, "(:init"));
    llm->reply(problem_reply(broken));
    QVERIFY(p.formulate());
    QVERIFY(!p.check());
    const session::Attempt check1 = p.session().attempts.back();
    QCOMPARE(check1.stage, nesy::session::Stage::Check);
    QCOMPARE(check1.failure, std::string("problem.syntax"));
    QVERIFY(!check1.diagnostics.empty());
    const session::Diagnostic& d = check1.diagnostics.front();
    QCOMPARE(d.severity, std::string("error"));
    QVERIFY2(d.code.rfind("pddl.syntax.", 0) == 0, d.code.c_str());
    QCOMPARE(d.line, broken_line);
    QCOMPARE(d.column, broken_column);
    QVERIFY2(contains(check1.failure_message, fmt::format("problem.pddl:{}:{}:", broken_line, broken_column)),
             check1.failure_message.c_str());
    QVERIFY(!p.plan());  // nothing to plan from a failed check
    QCOMPARE(p.session().attempts.back().failure, std::string("pipeline.input"));

    llm->reply(problem_reply(good_problem_));
    QVERIFY(p.formulate());
    QCOMPARE(llm->calls().size(), std::size_t(3));
    const ScriptedLlm::Call& first = llm->calls()[1];
    const ScriptedLlm::Call& fix = llm->calls()[2];
    QCOMPARE(first.purpose, std::string("formulate"));
    QCOMPARE(first.messages.size(), std::size_t(1));
    QCOMPARE(fix.purpose, std::string("fix-problem"));
    QCOMPARE(fix.messages.size(), std::size_t(3));
    QVERIFY(fix.messages[0].role == llm::Role::User);
    QCOMPARE(fix.messages[0].text, first.messages[0].text);  // the original formulate prompt
    QVERIFY(fix.messages[1].role == llm::Role::Assistant);
    QCOMPARE(fix.messages[1].text, problem_reply(broken));  // the previous reply, whole
    QVERIFY(fix.messages[2].role == llm::Role::User);
    const std::string& prompt = fix.messages[2].text;
    const std::string compiler_form =
        fmt::format("problem.pddl:{}:{}: error: {} [{}]", d.line, d.column, d.message, d.code);
    QVERIFY2(contains(prompt, compiler_form), prompt.c_str());
    QVERIFY2(contains(squeezed(prompt), kCoT), prompt.c_str());
    QVERIFY(contains(prompt, "(on red green\n"));  // the rejected problem is quoted
    const session::Attempt& formulate2 = p.session().attempts.back();
    QCOMPARE(formulate2.stage, nesy::session::Stage::Formulate);
    QCOMPARE(formulate2.round, 1);
    QVERIFY(contains(formulate2.feedback, compiler_form));
    QCOMPARE(formulate2.prompt, prompt);

    QVERIFY(p.check());
    QVERIFY(p.plan());
    QVERIFY(p.current_plan().has_value());
    QCOMPARE(p.current_plan()->steps.size(), std::size_t(8));
    QCOMPARE(p.session().plan, good_plan_);
    QCOMPARE(llm->unexpected(), 0);
  }

  void syntax_error_is_fed_back_by_run() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    const std::string broken = replaced(good_problem_, "(on red green)", "(on red green");
    llm->reply(describe_reply());
    llm->reply(problem_reply(broken));
    llm->reply(problem_reply(good_problem_));
    llm->reply(program_reply(good_program_));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("success"));
    QVERIFY(p.session().goal_reached);
    QCOMPARE(llm->purposes(), (std::vector<std::string>{"describe", "formulate", "fix-problem", "translate"}));
    const auto& at = p.session().attempts;
    std::vector<std::string> stages;
    for (const session::Attempt& a : at)
      stages.push_back(std::string(nesy::session::to_string(a.stage)) + (a.failure.empty() ? "" : "!" + a.failure));
    QCOMPARE(stages, (std::vector<std::string>{"perceive", "describe", "formulate", "check!problem.syntax", "formulate",
                                               "check", "plan", "translate", "check-code", "dry-run"}));
    QCOMPARE(at[2].round, 0);
    QCOMPARE(at[4].round, 1);
    // check and plan carry the round of the formulate they follow
    QCOMPARE(at[3].round, 0);
    QCOMPARE(at[5].round, 1);
    QCOMPARE(at[6].round, 1);
    QCOMPARE(at[3].diagnostics.front().line, line_of(broken, "(on red green\n"));
    QCOMPARE(at[4].feedback.empty(), false);
    const std::string& fix_prompt = llm->calls()[2].messages.back().text;
    QVERIFY(contains(fix_prompt, "[pddl.syntax."));
    QVERIFY(contains(squeezed(fix_prompt), kCoT));
    QCOMPARE(p.current_plan()->steps.size(), std::size_t(8));
    QCOMPARE(p.session().outcome, std::string("success"));
    QVERIFY(p.session().failure.empty());
  }

  // ---- 2. semantic failures ----------------------------------------------------------------

  void semantic_failure_data() {
    QTest::addColumn<QString>("problem");
    QTest::addColumn<QString>("code");       // the check attempt's failure
    QTest::addColumn<QString>("diag_code");  // its first error diagnostic's code
    QTest::addColumn<QString>("at");         // text on the first error's line
    QTest::addColumn<QStringList>("message");
    QTest::addColumn<QString>("hint");
    const std::string g = good_problem_;
    const auto q = [](const std::string& s) { return QString::fromStdString(s); };

    QTest::newRow("object name red_block")
        << q(replaced(replaced(g, "(on red green)", "(on red_block green)"), "(on blue red)", "(on blue red_block)"))
        << "problem.semantic.unknown-name"
        << "pddl.check.unknown-object"
        << "(on red_block green)" << QStringList{"unknown object 'red_block'", "':objects'"} << "";
    // a block on itself in the goal is refused before the planner: red cannot be on t6 and on red
    QTest::newRow("block on itself in the goal")
        << q(replaced(g, "(on green red)", "(on red red)")) << "problem.semantic.invariant"
        << "pddl.check.invariant"
        << "(on red red)" << QStringList{"(on red red)", "(on-table red t6)"} << "";
    QTest::newRow("object name typo") << q(replaced(g, "(on red green)", "(on red gren)"))
                                      << "problem.semantic.unknown-name"
                                      << "pddl.check.unknown-object"
                                      << "(on red gren)" << QStringList{"unknown object 'gren'"}
                                      << "did you mean 'green'?";
    QTest::newRow("domain name") << q(replaced(g, "(:domain blocksworld)", "(:domain blocks-world)"))
                                 << "problem.semantic.unknown-name"
                                 << "pddl.check.domain-mismatch"
                                 << "(:domain blocks-world)" << QStringList{"'blocks-world'", "'blocksworld'"}
                                 << "(:domain blocksworld)";
    // red both on green and on t3 (t3 no longer clear-table, so only the one invariant breaks)
    QTest::newRow("block in two places")
        << q(replaced(replaced(g, "(on red green)", "(on red green)\n    (on-table red t3)"), "(clear-table t3)\n", ""))
        << "problem.semantic.invariant"
        << "pddl.check.invariant"
        << "(on-table red t3)" << QStringList{"(on-table red t3)", "(on red green)"} << "";
    // consistent, but green and red swapped: not what the camera sees
    QTest::newRow("initial relation swapped")
        << q(replaced(
               replaced(replaced(g, "(on-table green t2)", "(on-table red t2)"), "(on red green)", "(on green red)"),
               "(on blue red)", "(on blue green)"))
        << "problem.semantic.perception-mismatch"
        << "problem.semantic.perception-mismatch"
        << "(on blue green)"
        << QStringList{":init says (on blue green)", "the camera disagrees: perceived (on blue red)"}
        << "state the scene as the camera sees it";
    // red and green swapped in the goal: green at the bottom
    QTest::newRow("goal order") << q(replaced(replaced(replaced(g, "(on-table red t6)", "(on-table green t6)"),
                                                       "(on green red)", "(on red green)"),
                                              "(on blue green)", "(on blue red)"))
                                << "problem.semantic.goal-mismatch"
                                << "problem.semantic.goal-mismatch"
                                << "(:goal"
                                << QStringList{"it asks for (on blue red) (on red green) (on-table green t6)",
                                               "the request needs (on blue green) (on green red) (on-table red t6)"}
                                << "";
  }

  void semantic_failure() {
    QFETCH(QString, problem);
    QFETCH(QString, code);
    QFETCH(QString, diag_code);
    QFETCH(QString, at);
    QFETCH(QStringList, message);
    QFETCH(QString, hint);
    const std::string text = problem.toStdString();
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(described(p, *llm));
    llm->reply(problem_reply(text));
    QVERIFY(p.formulate());
    QVERIFY(!p.check());
    const session::Attempt check = p.session().attempts.back();
    QCOMPARE(check.failure, code.toStdString());
    const session::Diagnostic* first = nullptr;
    for (const session::Diagnostic& d : check.diagnostics)
      if (d.severity == "error" && first == nullptr) first = &d;
    QVERIFY(first != nullptr);
    QCOMPARE(first->code, diag_code.toStdString());
    QCOMPARE(first->line, line_of(text, at.toStdString()));
    QVERIFY(first->column > 0);
    for (const QString& m : message) {
      QVERIFY2(contains(first->message, m.toStdString()), first->message.c_str());
      QVERIFY2(contains(check.failure_message, m.toStdString()), check.failure_message.c_str());
    }
    if (!hint.isEmpty()) QVERIFY2(contains(first->hint, hint.toStdString()), first->hint.c_str());
    QVERIFY(!p.plan());

    // The next request is a fix-problem carrying the finding in compiler form; the correct
    // answer then checks and plans.
    llm->reply(problem_reply(good_problem_));
    QVERIFY(p.formulate());
    QCOMPARE(llm->calls().back().purpose, std::string("fix-problem"));
    const std::string& prompt = llm->calls().back().messages.back().text;
    QVERIFY2(contains(prompt, fmt::format("problem.pddl:{}:{}: error: {} [{}]", first->line, first->column,
                                          first->message, first->code)),
             prompt.c_str());
    QVERIFY(contains(squeezed(prompt), kCoT));
    QVERIFY(p.check());
    QVERIFY(p.plan());
    QCOMPARE(p.current_plan()->steps.size(), std::size_t(8));
    QCOMPARE(llm->unexpected(), 0);
  }

  void unreachable_goal_gets_the_planners_explanation() {
    // A three-block cycle: every goal atom is consistent with the others (each block on one
    // thing, one thing on each), so the checker passes it; no plan can build it. The goal
    // cross-check would call it a goal mismatch first, so it is off here.
    const std::string cycle = replaced(
        replaced(replaced(good_problem_, "(on-table red t6)", "(on red green)"), "(on green red)", "(on green blue)"),
        "(on blue green)", "(on blue red)");
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::PipelineInput in = input(llm);
    in.settings.goal_check = false;
    pipeline::Pipeline p(std::move(in));
    QVERIFY(described(p, *llm));
    llm->reply(problem_reply(cycle));
    QVERIFY(p.formulate());
    QVERIFY2(p.check(), show(p.session()).c_str());
    QVERIFY(!p.plan());
    const session::Attempt plan = p.session().attempts.back();
    QCOMPARE(plan.stage, nesy::session::Stage::Plan);
    QCOMPARE(plan.failure, std::string("problem.semantic.unreachable"));
    QVERIFY2(!plan.failure_message.empty(), "the planner gives no explanation");
    QVERIFY2(contains(plan.failure_message, "no plan exists"), plan.failure_message.c_str());
    llm->reply(problem_reply(good_problem_));
    QVERIFY(p.formulate());
    QCOMPARE(llm->calls().back().purpose, std::string("fix-problem"));
    const std::string& prompt = llm->calls().back().messages.back().text;
    QVERIFY2(contains(prompt, "The planner proved that no plan reaches the goal"), prompt.c_str());
    QVERIFY2(contains(prompt, plan.failure_message), prompt.c_str());
    QVERIFY(contains(p.session().attempts.back().feedback, plan.failure_message));
    QVERIFY(p.check());
    QVERIFY(p.plan());
  }

  void goal_cross_check_is_what_catches_a_wrong_order() {
    const std::string wrong_order =
        replaced(replaced(replaced(good_problem_, "(on-table red t6)", "(on-table green t6)"), "(on green red)",
                          "(on red green)"),
                 "(on blue green)", "(on blue red)");
    for (const bool goal_check : {true, false}) {
      auto llm = std::make_shared<ScriptedLlm>();
      pipeline::PipelineInput in = input(llm);
      in.settings.goal_check = goal_check;
      pipeline::Pipeline p(std::move(in));
      QVERIFY(described(p, *llm));
      llm->reply(problem_reply(wrong_order));
      QVERIFY(p.formulate());
      QCOMPARE(p.check(), !goal_check);
      const session::Attempt& check = p.session().attempts.back();
      if (goal_check) {
        QCOMPARE(check.failure, std::string("problem.semantic.goal-mismatch"));
        QVERIFY(contains(check.artifact, "goal cross-check against task 'stack-right'"));
      } else {
        QVERIFY(check.failure.empty());
        QVERIFY(contains(check.artifact, "goal cross-check off"));
        QVERIFY(p.plan());  // a clean, solvable problem — of the wrong task
      }
    }
  }

  // ---- 3. limits ----------------------------------------------------------------------------

  void broken_replies_exhaust_the_loop_data() {
    QTest::addColumn<int>("max_replans");
    QTest::newRow("0") << 0;
    QTest::newRow("1") << 1;
    QTest::newRow("4") << 4;
  }

  void broken_replies_exhaust_the_loop() {
    QFETCH(int, max_replans);
    auto llm = std::make_shared<ScriptedLlm>();
    llm->reply(describe_reply());
    // Always the unknown name, but never the same file twice (so never llm.stuck).
    const std::string broken = replaced(good_problem_, "(on red green)", "(on red_block green)");
    llm->otherwise(
        [broken](const llm::Request&, int n) { return problem_reply(fmt::format("; attempt {}\n", n + 1) + broken); });
    pipeline::Pipeline p(input(llm, max_replans));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("failure"));
    const auto formulates = of_stage(p.session(), session::Stage::Formulate);
    QCOMPARE(static_cast<int>(formulates.size()), 1 + max_replans);
    const auto checks = of_stage(p.session(), session::Stage::Check);
    for (int i = 0; i <= max_replans; ++i) {
      QCOMPARE(formulates[static_cast<std::size_t>(i)]->round, i);
      QCOMPARE(checks[static_cast<std::size_t>(i)]->round, i);
    }
    QCOMPARE(static_cast<int>(of_stage(p.session(), session::Stage::Check).size()), 1 + max_replans);
    QCOMPARE(static_cast<int>(llm->calls().size()), 2 + max_replans);  // describe + formulate attempts
    QCOMPARE(p.session().attempts.back().stage, nesy::session::Stage::Check);
    QCOMPARE(p.session().attempts.back().failure, std::string("problem.semantic.unknown-name"));
    QCOMPARE(p.session().failure, std::string("problem.semantic.unknown-name"));
    QCOMPARE(p.session().outcome, std::string("failure"));
    QVERIFY(of_stage(p.session(), session::Stage::Plan).empty());
    QVERIFY(of_stage(p.session(), session::Stage::Translate).empty());
    QVERIFY(!p.session().goal_reached);
  }

  void same_artifact_twice_is_stuck() {
    auto llm = std::make_shared<ScriptedLlm>();
    const std::string broken = replaced(good_problem_, "(on red green)", "(on red_block green)");
    llm->reply(describe_reply());
    llm->reply(problem_reply(broken));
    // Other prose, the same file.
    llm->reply("You are right, let me look again. After checking step by step, the problem is:\n\n```pddl\n" + broken +
               "```\n");
    llm->reply(problem_reply(good_problem_));  // must never be asked for
    pipeline::Pipeline p(input(llm));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("failure"));
    QCOMPARE(llm->purposes(), (std::vector<std::string>{"describe", "formulate", "fix-problem"}));
    QCOMPARE(llm->queued(), std::size_t(1));
    const session::Attempt& last = p.session().attempts.back();
    QCOMPARE(last.stage, nesy::session::Stage::Formulate);
    QCOMPARE(last.round, 1);
    QCOMPARE(last.failure, std::string(pipeline::kStuck));
    QCOMPARE(p.session().failure, std::string(pipeline::kStuck));
    QCOMPARE(of_stage(p.session(), session::Stage::Check).size(), std::size_t(1));
  }

  void reply_without_pddl_is_asked_again() {
    for (const int max_replans : {1, 0}) {
      auto llm = std::make_shared<ScriptedLlm>();
      llm->reply(describe_reply());
      const std::string chat =
          "I would be glad to help. To write the problem I first need to know whether the basket counts as a table "
          "section. Could you confirm?";
      llm->reply(chat);
      llm->reply(problem_reply(good_problem_));
      llm->reply(program_reply(good_program_));
      pipeline::Pipeline p(input(llm, max_replans));
      const std::string outcome = p.run(pipeline::Execute::None);
      const auto formulates = of_stage(p.session(), session::Stage::Formulate);
      QCOMPARE(formulates.front()->failure, std::string(llm::kFormatError));
      // nothing to check after a reply without a problem
      QCOMPARE(of_stage(p.session(), session::Stage::Check).size() + 1, formulates.size());
      if (max_replans == 0) {  // the re-ask is a replan: none left
        QCOMPARE(outcome, std::string("failure"));
        QCOMPARE(p.session().failure, std::string(llm::kFormatError));
        QCOMPARE(formulates.size(), std::size_t(1));
        continue;
      }
      QCOMPARE(outcome, std::string("success"));
      QCOMPARE(formulates.size(), std::size_t(2));
      QCOMPARE(formulates[1]->round, 1);
      QCOMPARE(llm->purposes(), (std::vector<std::string>{"describe", "formulate", "fix-problem", "translate"}));
      QVERIFY(contains(formulates[1]->feedback, "contained no problem file"));
      QVERIFY(contains(llm->calls()[2].messages.back().text, "```pddl"));
      QCOMPARE(llm->calls()[2].messages.size(), std::size_t(3));
      QCOMPARE(llm->calls()[2].messages[1].text, chat);  // what it said is in the conversation
    }
  }

  void same_reply_without_pddl_twice_is_stuck() {
    auto llm = std::make_shared<ScriptedLlm>();
    const std::string chat = "Sure, I can do that. Which section is the right side?";
    llm->reply(describe_reply());
    llm->reply(chat);
    llm->reply(chat);
    llm->reply(problem_reply(good_problem_));  // must never be asked for
    pipeline::Pipeline p(input(llm));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("failure"));
    QCOMPARE(llm->purposes(), (std::vector<std::string>{"describe", "formulate", "fix-problem"}));
    const auto formulates = of_stage(p.session(), session::Stage::Formulate);
    QCOMPARE(formulates.size(), std::size_t(2));
    QCOMPARE(formulates[0]->failure, std::string(llm::kFormatError));
    QCOMPARE(formulates[1]->failure, std::string(pipeline::kStuck));
    QCOMPARE(p.session().failure, std::string(pipeline::kStuck));
  }

  // ---- 4. the program loop --------------------------------------------------------------------

  void program_name_error_is_fed_back() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(planned(p, *llm));
    const std::string pick = "rw.pick_up_object(grasp_pose, arm=\"left\")\n";
    const std::string grasp = "grasp_pose = rw.get_grasp_pose(\"blue block\", bbox)\n";
    QVERIFY(good_program_.find(grasp) < good_program_.find(pick));
    // The first pick before its grasp pose exists.
    const std::string broken = replaced(replaced(good_program_, grasp, "@@"), pick, grasp);
    const std::string bad = replaced(broken, "@@", pick);
    const int pick_line = line_of(bad, pick);
    llm->reply(program_reply(bad));
    QVERIFY(p.translate());
    QVERIFY(!p.check_code());
    const session::Attempt check = p.session().attempts.back();
    QCOMPARE(check.stage, nesy::session::Stage::CheckCode);
    QCOMPARE(check.failure, std::string("code.name"));
    QVERIFY2(contains(check.failure_message, "name 'grasp_pose' is not defined"), check.failure_message.c_str());
    QVERIFY(!check.diagnostics.empty());
    QCOMPARE(check.diagnostics.front().code, std::string("code.name"));
    QCOMPARE(check.diagnostics.front().line, pick_line);
    llm->reply(program_reply(good_program_));
    QVERIFY(p.translate());
    QCOMPARE(llm->calls().back().purpose, std::string("fix-program"));
    QCOMPARE(llm->calls().back().messages.size(), std::size_t(3));
    QCOMPARE(llm->calls().back().messages[1].text, program_reply(bad));
    const std::string& prompt = llm->calls().back().messages.back().text;
    QVERIFY2(contains(prompt, fmt::format("NameError: name 'grasp_pose' is not defined (line {})", pick_line)),
             prompt.c_str());
    QVERIFY2(contains(prompt, fmt::format("line {}", pick_line)), prompt.c_str());
    QVERIFY2(contains(prompt, "(unstack blue red)") && contains(prompt, "(stack blue green)"), prompt.c_str());
    QCOMPARE(p.session().attempts.back().round, 1);
    QCOMPARE(check.round, 0);
    QVERIFY(p.check_code());
    QCOMPARE(p.session().attempts.back().round, 1);
    QVERIFY(p.dry_run());
    QCOMPARE(p.session().attempts.back().round, 1);
  }

  void program_misspelt_primitive_data() {
    QTest::addColumn<QString>("wrong");
    QTest::addColumn<QString>("suggestion");  // the did-you-mean the message carries, "" for none
    // The simulator's misspellings (core/llm/sim_program.cpp).
    QTest::newRow("pickup_object") << "pickup_object"
                                   << "pick_up_object";
    QTest::newRow("pick_object") << "pick_object"
                                 << "pick_up_object";
    QTest::newRow("pick_up") << "pick_up"
                             << "";  // no suggestion: see bug_did_you_mean_for_a_truncated_primitive
  }

  void program_misspelt_primitive() {
    QFETCH(QString, wrong);
    QFETCH(QString, suggestion);
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(planned(p, *llm));
    const std::string call = "rw." + wrong.toStdString() + "(grasp_pose, arm=\"right\")";
    const std::string bad = replaced(good_program_, "rw.pick_up_object(grasp_pose, arm=\"right\")", call);
    llm->reply(program_reply(bad));
    QVERIFY(p.translate());
    QVERIFY(!p.check_code());
    const session::Attempt check = p.session().attempts.back();
    QCOMPARE(check.failure, std::string("code.primitive"));
    const std::string headline = fmt::format("AttributeError: module 'rw' has no attribute '{}'", wrong.toStdString());
    QVERIFY2(contains(check.failure_message, headline), check.failure_message.c_str());
    QVERIFY2(contains(check.failure_message, fmt::format("(line {})", line_of(bad, call))),
             check.failure_message.c_str());
    if (!suggestion.isEmpty())
      QVERIFY2(contains(check.failure_message, fmt::format("Did you mean: '{}'?", suggestion.toStdString())),
               check.failure_message.c_str());
    QCOMPARE(check.diagnostics.front().code, std::string("code.primitive"));
    QCOMPARE(check.diagnostics.front().line, line_of(bad, call));
    llm->reply(program_reply(good_program_));
    QVERIFY(p.translate());
    QCOMPARE(llm->calls().back().purpose, std::string("fix-program"));
    QVERIFY(contains(llm->calls().back().messages.back().text, check.failure_message));
    QVERIFY(p.check_code());
    QVERIFY(p.dry_run());
  }

  void program_with_wrong_effect() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(planned(p, *llm));
    // Valid Python, every primitive right, but blue ends on t3 instead of on green.
    const std::string last_place = "place_pose = t6.copy()\nplace_pose[2] += 0.1\n";
    QVERIFY(contains(good_program_, last_place));
    const std::string bad = replaced(good_program_, last_place, "place_pose = t3.copy()\n");
    llm->reply(program_reply(bad));
    QVERIFY(p.translate());
    QVERIFY2(p.check_code(), show(p.session()).c_str());
    QVERIFY(!p.dry_run());
    const session::Attempt& dry = p.session().attempts.back();
    QCOMPARE(dry.stage, nesy::session::Stage::DryRun);
    QCOMPARE(dry.failure, std::string("code.effect-mismatch"));
    QVERIFY2(contains(dry.failure_message, "blue"), dry.failure_message.c_str());
    QVERIFY2(contains(dry.failure_message, "(on blue green)"), dry.failure_message.c_str());
    QVERIFY(!p.dry_run_trace().has_value());
    llm->reply(program_reply(good_program_));
    QVERIFY(p.translate());
    QVERIFY(contains(llm->calls().back().messages.back().text, "(on blue green)"));
    QVERIFY(p.check_code());
    QVERIFY(p.dry_run());
  }

  void program_loop_limit_and_fallback_data() {
    QTest::addColumn<int>("max_replans");
    QTest::addColumn<bool>("fallback");
    QTest::newRow("0, no fallback") << 0 << false;
    QTest::newRow("2, no fallback") << 2 << false;
    QTest::newRow("0, fallback") << 0 << true;
    QTest::newRow("2, fallback") << 2 << true;
  }

  void program_loop_limit_and_fallback() {
    QFETCH(int, max_replans);
    QFETCH(bool, fallback);
    auto llm = std::make_shared<ScriptedLlm>();
    llm->reply(describe_reply());
    llm->reply(problem_reply(good_problem_));
    const std::string bad = replaced(good_program_, "rw.pick_up_object(grasp_pose, arm=\"right\")",
                                     "rw.pick_up(grasp_pose, arm=\"right\")");
    llm->otherwise([bad](const llm::Request&, int n) { return program_reply(fmt::format("# try {}\n", n + 1) + bad); });
    pipeline::PipelineInput in = input(llm, max_replans);
    in.settings.replanning.fallback_translator = fallback;
    pipeline::Pipeline p(std::move(in));
    const std::string outcome = p.run(pipeline::Execute::None);
    const auto translates = of_stage(p.session(), session::Stage::Translate);
    QCOMPARE(static_cast<int>(llm->calls().size()), 3 + max_replans);  // describe, formulate, translates
    QCOMPARE(static_cast<int>(translates.size()), 1 + max_replans + (fallback ? 1 : 0));
    for (int i = 0; i <= max_replans; ++i) {
      QCOMPARE(translates[static_cast<std::size_t>(i)]->round, i);
      QCOMPARE(translates[static_cast<std::size_t>(i)]->backend, std::string("scripted"));
    }
    if (!fallback) {
      QCOMPARE(outcome, std::string("failure"));
      QCOMPARE(p.session().failure, std::string("code.primitive"));
      QVERIFY(!p.session().goal_reached);
      return;
    }
    QCOMPARE(outcome, std::string("success"));
    QCOMPARE(translates.back()->backend, std::string("built-in translator"));
    QCOMPARE(translates.back()->round, max_replans + 1);
    for (const session::Stage stage :
         {session::Stage::CheckCode, session::Stage::DryRun})  // the LLM rounds' checks carry their round
      for (const session::Attempt* a : of_stage(p.session(), stage))
        if (a->number < translates.back()->number) QVERIFY(a->round <= max_replans);
    QCOMPARE(translates.back()->artifact, fallback_program_);
    QCOMPARE(p.session().program, fallback_program_);
    QVERIFY(p.session().goal_reached);
    QCOMPARE(p.session().attempts.back().stage, nesy::session::Stage::DryRun);
    QVERIFY(p.session().attempts.back().failure.empty());
  }

  // ---- 5. transport -----------------------------------------------------------------------------

  void transport_error_ends_the_run() {
    for (const nesy::session::Stage stage : {nesy::session::Stage::Formulate, nesy::session::Stage::Translate}) {
      auto llm = std::make_shared<ScriptedLlm>();
      llm->reply(describe_reply());
      if (stage == nesy::session::Stage::Translate) llm->reply(problem_reply(good_problem_));
      llm->fail(llm::kTransportError, "HTTP 503 after 3 attempts: upstream overloaded");
      llm->reply(problem_reply(good_problem_));  // a retry would get this
      llm->reply(program_reply(good_program_));
      pipeline::Pipeline p(input(llm));
      QCOMPARE(p.run(pipeline::Execute::None), std::string("failure"));
      QCOMPARE(p.session().failure, std::string(llm::kTransportError));
      const session::Attempt& last = p.session().attempts.back();
      QCOMPARE(last.stage, stage);
      QCOMPARE(last.failure, std::string(llm::kTransportError));
      QCOMPARE(last.failure_message, std::string("HTTP 503 after 3 attempts: upstream overloaded"));
      QCOMPARE(llm->calls().size(), std::size_t(stage == session::Stage::Translate ? 3 : 2));
      QCOMPARE(of_stage(p.session(), stage).size(), std::size_t(1));
    }
  }

  // A reply cut at the token limit is its own failure, asked again with twice the limit
  // (not a replan), up to the ceiling; cut at the ceiling, the loop ends and says so.
  void cut_reply_is_asked_again_with_a_larger_budget() {
    auto llm = std::make_shared<ScriptedLlm>();
    llm->reply(describe_reply());
    const std::string cut = good_problem_.substr(0, good_problem_.size() / 2);
    llm->cut(problem_reply(cut));
    llm->cut(problem_reply(cut));
    llm->reply(problem_reply(good_problem_));
    llm->reply(program_reply(good_program_));
    pipeline::Pipeline p(input(llm, 0));  // no replans: the re-asks are not replans
    QCOMPARE(p.run(pipeline::Execute::None), std::string("success"));
    const auto formulates = of_stage(p.session(), session::Stage::Formulate);
    QCOMPARE(formulates.size(), std::size_t(3));
    for (std::size_t i = 0; i < 2; ++i) {
      QCOMPARE(formulates[i]->failure, std::string(llm::kTruncated));
      QCOMPARE(formulates[i]->round, 0);
      QVERIFY(formulates[i]->artifact.empty());  // nothing was taken from a cut reply
    }
    QVERIFY2(contains(formulates[0]->failure_message, "cut at the token limit of 2048 tokens; asking again with 4096"),
             formulates[0]->failure_message.c_str());
    QVERIFY(formulates[2]->failure.empty());
    QCOMPARE(of_stage(p.session(), session::Stage::Check).size(),
             std::size_t(1));  // the cut problems were never checked
    QCOMPARE(llm->purposes(),
             (std::vector<std::string>{"describe", "formulate", "formulate", "formulate", "translate"}));
    QCOMPARE(llm->calls()[1].max_tokens, 2048);
    QCOMPARE(llm->calls()[2].max_tokens, 4096);
    QCOMPARE(llm->calls()[3].max_tokens, 8192);
    QCOMPARE(llm->calls()[3].messages.size(), std::size_t(1));  // the same question, not a fix
    QCOMPARE(llm->calls()[4].max_tokens, 2048);                 // each stage starts from the setting

    // At the ceiling the loop ends, telling the operator.
    auto capped = std::make_shared<ScriptedLlm>();
    capped->reply(describe_reply());
    capped->cut(problem_reply(cut));
    capped->cut(problem_reply(cut));
    capped->reply(problem_reply(good_problem_));  // must never be asked for
    pipeline::PipelineInput in = input(capped);
    in.settings.llm_max_tokens_ceiling = 4096;
    pipeline::Pipeline q(std::move(in));
    QCOMPARE(q.run(pipeline::Execute::None), std::string("failure"));
    QCOMPARE(q.session().failure, std::string(llm::kTruncated));
    QVERIFY2(contains(q.session().attempts.back().failure_message, "4096 tokens, the ceiling"),
             q.session().attempts.back().failure_message.c_str());
    QCOMPARE(capped->calls().size(), std::size_t(3));
    QVERIFY(!q.replan_stage().has_value());  // nothing the model can fix
  }

  // ---- 6. observer ---------------------------------------------------------------------------------

  void observer_sees_every_attempt_in_order() {
    auto llm = std::make_shared<ScriptedLlm>();
    llm->reply(describe_reply());
    llm->reply(problem_reply(replaced(good_problem_, "(on red green)", "(on red gren)")));
    llm->reply(problem_reply(replaced(good_problem_, "(on red green)", "(on red green")));
    llm->reply(problem_reply(good_problem_));
    llm->reply(program_reply(replaced(good_program_, "rw.pick_up_object(grasp_pose, arm=\"right\")",
                                      "rw.pick_up(grasp_pose, arm=\"right\")")));
    llm->reply(program_reply(good_program_));
    RecordingObserver observer;
    pipeline::PipelineInput in = input(llm);
    in.observer = &observer;
    pipeline::Pipeline p(std::move(in));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("success"));
    const auto& attempts = p.session().attempts;
    QCOMPARE(attempts.size(), std::size_t(14));

    std::size_t e = 0;
    const auto& ev = observer.events;
    for (const session::Attempt& a : attempts) {
      const std::string where = fmt::format("attempt #{} {}", a.number, std::string(nesy::session::to_string(a.stage)));
      QVERIFY2(e < ev.size(), where.c_str());
      QCOMPARE(ev[e].kind, std::string("started"));
      QCOMPARE(ev[e].stage, std::string(nesy::session::to_string(a.stage)));
      QCOMPARE(ev[e].round, a.round);
      ++e;
      for (const session::Diagnostic& d : a.diagnostics) {
        QVERIFY2(e < ev.size(), where.c_str());
        QCOMPARE(ev[e].kind, std::string("diagnostic"));
        QCOMPARE(ev[e].stage, std::string(nesy::session::to_string(a.stage)));
        QCOMPARE(ev[e].code, d.code);
        ++e;
      }
      QVERIFY2(e + 1 < ev.size(), where.c_str());
      QCOMPARE(ev[e].kind, std::string("recorded"));
      QCOMPARE(ev[e].number, a.number);
      QCOMPARE(ev[e].code, a.failure);
      QCOMPARE(ev[e].diagnostics, a.diagnostics.size());
      QCOMPARE(ev[e + 1].kind, std::string("finished"));
      QCOMPARE(ev[e + 1].number, a.number);
      QCOMPARE(ev[e + 1].stage, std::string(nesy::session::to_string(a.stage)));
      e += 2;
    }
    QCOMPARE(e, ev.size());
    const auto count = [&ev](const std::string& kind) {
      return static_cast<std::size_t>(
          std::count_if(ev.begin(), ev.end(), [&](const auto& x) { return x.kind == kind; }));
    };
    QCOMPARE(count("started"), attempts.size());
    QCOMPARE(count("recorded"), attempts.size());
    QCOMPARE(count("finished"), attempts.size());
    std::size_t diagnostics = 0;
    for (const session::Attempt& a : attempts) diagnostics += a.diagnostics.size();
    QCOMPARE(count("diagnostic"), diagnostics);
    QVERIFY(diagnostics >= 3);  // the two failed checks and the failed check-code at least
  }

  // ---- 7. operator edits ------------------------------------------------------------------------------

  void edited_problem_needs_no_llm() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(described(p, *llm));
    llm->reply(problem_reply(replaced(good_problem_, "(:domain blocksworld)", "(:domain blocks)")));
    QVERIFY(p.formulate());
    QVERIFY(!p.check());
    const std::size_t asked = llm->calls().size();
    p.set_problem(good_problem_);
    QCOMPARE(p.session().problem, good_problem_);
    QVERIFY(p.check());
    QVERIFY(contains(p.session().attempts.back().artifact, "perception cross-check on"));
    QVERIFY(p.plan());
    QCOMPARE(p.current_plan()->steps.size(), std::size_t(8));
    QCOMPARE(llm->calls().size(), asked);
    QCOMPARE(llm->unexpected(), 0);
  }

  void edited_program_invalidates_the_approval() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(planned(p, *llm));
    llm->reply(program_reply(good_program_));
    QVERIFY(p.translate() && p.check_code() && p.dry_run());
    QVERIFY(p.approve("tester"));
    QCOMPARE(p.session().approvals.size(), std::size_t(1));
    QVERIFY(p.session().approvals.back().valid);
    const world::World before = p.world();
    QCOMPARE(before, scene_.world);

    p.set_program(good_program_ + "# checked by hand\n");
    QVERIFY(!p.session().approvals.back().valid);
    QVERIFY(!p.dry_run_trace().has_value());
    QVERIFY(!p.dispatch());
    const session::Attempt& d = p.session().attempts.back();
    QCOMPARE(d.stage, nesy::session::Stage::Dispatch);
    QCOMPARE(d.failure, std::string(pipeline::kNotApproved));
    QCOMPARE(p.world(), before);  // nothing moved
    QVERIFY(p.session().log.empty());
    QVERIFY(!p.session().final_world.has_value());
    QVERIFY(!p.dry_run());  // the edited program has not been checked
    QCOMPARE(p.session().attempts.back().failure, std::string("pipeline.input"));
    QCOMPARE(llm->unexpected(), 0);
  }

  void approved_dry_run_is_dispatched() {  // the control for the test above
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(planned(p, *llm));
    llm->reply(program_reply(good_program_));
    QVERIFY(p.translate() && p.check_code() && p.dry_run());
    QVERIFY(p.approve("tester"));
    QVERIFY2(p.dispatch(), show(p.session()).c_str());
    QVERIFY(p.world() != scene_.world);
    QVERIFY(p.session().goal_reached);
    QCOMPARE(p.world().block("red")->on, world::Support::table("t6"));
    QCOMPARE(p.world().block("green")->on, world::Support::block("red"));
    QCOMPARE(p.world().block("blue")->on, world::Support::block("green"));
  }

  // Regression: Pipeline::execute() once held `session::Attempt&` from begin(Stage::Dispatch)
  // across replan_from(), which appends attempts; after the vector reallocated, the
  // dispatch attempt's summary and timing were written through a dangling reference. It
  // now goes by index (Pipeline::execute); the session's one dispatch attempt must
  // carry the whole story.
  void dispatch_attempt_survives_an_execution_replan() {
    llm::SimulatedConfig config;
    config.rates = llm::FaultRates();
    RecordingObserver observer;
    pipeline::PipelineInput in = input(std::make_shared<llm::SimulatedBackend>(config));
    in.observer = &observer;
    pipeline::Pipeline p(std::move(in));
    p.set_disturbance([](int step, world::World& w) {  // after blue is put on t1, it is moved to t3
      world::Block* blue = w.block("blue");
      if (step != 2 || blue == nullptr || blue->on != world::Support::table("t1")) return false;
      blue->on = world::Support::table("t3");
      return true;
    });
    QCOMPARE(p.run(pipeline::Execute::Simulated), std::string("success"));
    const auto dispatches = of_stage(p.session(), session::Stage::Dispatch);
    QCOMPARE(dispatches.size(), std::size_t(1));
    const session::Attempt& d = *dispatches.front();
    QVERIFY(of_stage(p.session(), session::Stage::Approve).size() == 2);  // the replan was approved again
    QVERIFY2(contains(d.artifact, "step 2:"), d.artifact.c_str());
    QVERIFY2(contains(d.artifact, "primitives"), d.artifact.c_str());
    QVERIFY(d.seconds > 0);
    QVERIFY(d.failure.empty());

    // The k-th stage_started is attempt k's; each attempt is recorded once, after it started,
    // and finished right after. The dispatch attempt nests the replan's attempts: its
    // attempt_recorded comes after theirs (so "recorded" is not in attempt order here).
    const auto& ev = observer.events;
    std::vector<std::size_t> started, recorded(p.session().attempts.size(), ev.size());
    for (std::size_t i = 0; i < ev.size(); ++i) {
      if (ev[i].kind == "started") started.push_back(i);
      if (ev[i].kind == "recorded") {
        QVERIFY(ev[i].number >= 1 && ev[i].number <= static_cast<int>(recorded.size()));
        QCOMPARE(recorded[static_cast<std::size_t>(ev[i].number - 1)], ev.size());  // once
        recorded[static_cast<std::size_t>(ev[i].number - 1)] = i;
        QVERIFY(i + 1 < ev.size());
        QCOMPARE(ev[i + 1].kind, std::string("finished"));
        QCOMPARE(ev[i + 1].number, ev[i].number);
      }
    }
    QCOMPARE(started.size(), p.session().attempts.size());
    for (std::size_t k = 0; k < started.size(); ++k) {
      QCOMPARE(ev[started[k]].stage, std::string(nesy::session::to_string(p.session().attempts[k].stage)));
      QVERIFY(started[k] < recorded[k] && recorded[k] < ev.size());
    }
    const std::size_t dispatch_index = static_cast<std::size_t>(d.number - 1);
    QVERIFY(recorded[dispatch_index] > recorded.back() || dispatch_index + 1 == recorded.size());
  }

  // ---- core defects ---------------------------------------------------------------------------------
  // Each test below shows one defect in core/ and fails until it is fixed (see the comments).

  // pddl::closest_name (core/pddl/did_you_mean.cpp) allows one edit per three characters of the
  // whole name, so the simulator's object-name fault (red_block, red-block, redblock for `red`,
  // docs/llm-simulator.md) gets no suggestion, and the hint says "declare it in ':objects'", which would
  // make a new, wrong object of it.
  void bug_did_you_mean_for_a_decorated_object_name_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("red_block") << "red_block";
    QTest::newRow("red-block") << "red-block";
    QTest::newRow("redblock") << "redblock";
  }
  void bug_did_you_mean_for_a_decorated_object_name() {
    QFETCH(QString, name);
    const std::string text = replaced(good_problem_, "(on red green)", "(on " + name.toStdString() + " green)");
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(described(p, *llm));
    llm->reply(problem_reply(text));
    QVERIFY(p.formulate());
    QVERIFY(!p.check());
    const session::Attempt& check = p.session().attempts.back();
    QCOMPARE(check.failure, std::string("problem.semantic.unknown-name"));
    QCOMPARE(check.diagnostics.front().line, line_of(text, "(on " + name.toStdString() + " green)"));
    QCOMPARE(check.diagnostics.front().hint, std::string("did you mean 'red'?"));
  }

  // The same threshold (pddl::closest_name, used by core/script/static_check.cpp attribute())
  // gives `rw.pick_up` — the simulator's first misspelling (core/llm/sim_program.cpp
  // misspell_one_call) — no suggestion.
  void bug_did_you_mean_for_a_truncated_primitive() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(planned(p, *llm));
    llm->reply(program_reply(replaced(good_program_, "rw.pick_up_object(grasp_pose, arm=\"right\")",
                                      "rw.pick_up(grasp_pose, arm=\"right\")")));
    QVERIFY(p.translate());
    QVERIFY(!p.check_code());
    const std::string& message = p.session().attempts.back().failure_message;
    QVERIFY2(contains(message, "Did you mean: 'pick_up_object'?"), message.c_str());
  }

  // The static check's errors carry no traceback frame (core/script/static_check.cpp report()),
  // so script::format_error (core/script/error.cpp) writes the headline alone: the fix-program
  // prompt has "NameError: … (line 3)" but neither the CPython-style traceback nor the offending
  // line that error.h promises the LLM.
  void bug_static_check_feedback_reads_like_a_traceback() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(planned(p, *llm));
    const std::string pick = "rw.pick_up_object(grasp_pose, arm=\"left\")\n";
    const std::string grasp = "grasp_pose = rw.get_grasp_pose(\"blue block\", bbox)\n";
    const std::string bad = replaced(replaced(replaced(good_program_, grasp, "@@"), pick, grasp), "@@", pick);
    llm->reply(program_reply(bad));
    QVERIFY(p.translate());
    QVERIFY(!p.check_code());
    llm->reply(program_reply(good_program_));
    QVERIFY(p.translate());
    const std::string& prompt = llm->calls().back().messages.back().text;
    QVERIFY2(contains(prompt, "Traceback (most recent call last):"), prompt.c_str());
    QVERIFY2(contains(prompt, fmt::format("File \"program.py\", line {}", line_of(bad, pick))), prompt.c_str());
  }

  // After an operator's edit, the fix-problem prompt quotes the LLM's last problem
  // (Pipeline::formulate, {{problem}} = loop.last_artifact) while the feedback is about the
  // edited text the check rejected (set_problem does not update the loop): the LLM is told of
  // errors on lines of a file it is not shown.
  void bug_fix_prompt_quotes_the_problem_that_was_rejected() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(described(p, *llm));
    llm->reply(problem_reply(replaced(good_problem_, "(:domain blocksworld)", "(:domain blocks)")));
    QVERIFY(p.formulate());
    QVERIFY(!p.check());
    const std::string edited = replaced(good_problem_, "(on red green)", "(on red gren)");
    p.set_problem(edited);
    QVERIFY(!p.check());
    QVERIFY(contains(p.session().attempts.back().failure_message, "'gren'"));
    llm->reply(problem_reply(good_problem_));
    QVERIFY(p.formulate());
    const std::string& prompt = llm->calls().back().messages.back().text;
    QVERIFY(contains(prompt, "'gren'"));                          // the feedback is the edited text's…
    QVERIFY2(contains(prompt, "(on red gren)"), prompt.c_str());  // …so the text quoted must be it
    QVERIFY2(!contains(prompt, "(:domain blocks)"), prompt.c_str());
  }

  // A reply with no problem in it is re-asked with the fix-problem template
  // (Pipeline::formulate), which then says "The problem file you wrote was rejected" over an
  // empty ```pddl block and asks to analyse "the planner output".
  void bug_reask_after_a_reply_without_pddl_quotes_no_empty_problem() {
    auto llm = std::make_shared<ScriptedLlm>();
    llm->reply(describe_reply());
    llm->reply("Sure, I can do that. Which section is the right side?");
    llm->reply(problem_reply(good_problem_));
    llm->reply(program_reply(good_program_));
    pipeline::Pipeline p(input(llm));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("success"));
    const std::string& prompt = llm->calls()[2].messages.back().text;
    QVERIFY2(!contains(prompt, "```pddl\n\n```"), prompt.c_str());
  }

  // pipeline.h: "Operator edits: the artifact is replaced, marked edited, …". Nothing in core
  // sets session::Attempt::edited_by_operator (Pipeline::set_problem / set_program), so a saved
  // session cannot tell an operator's text from the LLM's.
  void bug_operator_edit_is_marked_in_the_session() {
    auto llm = std::make_shared<ScriptedLlm>();
    pipeline::Pipeline p(input(llm));
    QVERIFY(described(p, *llm));
    llm->reply(problem_reply(replaced(good_problem_, "(:domain blocksworld)", "(:domain blocks)")));
    QVERIFY(p.formulate());
    QVERIFY(!p.check());
    p.set_problem(good_problem_);
    QVERIFY(p.check());
    const auto& at = p.session().attempts;
    QVERIFY2(std::any_of(at.begin(), at.end(), [](const session::Attempt& a) { return a.edited_by_operator; }),
             show(p.session()).c_str());
  }

  // The built-in translator's attempt is recorded as round program_loop_.round + 1
  // (Pipeline::run_program_loop) without advancing the loop, so the check-code and dry-run of its
  // program (which take program_loop_.round) carry the previous LLM round's number: the attempt
  // history groups the fallback's checks with the failed LLM program.
  void bug_fallback_checks_carry_the_fallback_round() {
    auto llm = std::make_shared<ScriptedLlm>();
    llm->reply(describe_reply());
    llm->reply(problem_reply(good_problem_));
    const std::string bad = replaced(good_program_, "rw.pick_up_object(grasp_pose, arm=\"right\")",
                                     "rw.pick_up(grasp_pose, arm=\"right\")");
    llm->otherwise([bad](const llm::Request&, int n) { return program_reply(fmt::format("# try {}\n", n + 1) + bad); });
    pipeline::PipelineInput in = input(llm, 1);
    in.settings.replanning.fallback_translator = true;
    pipeline::Pipeline p(std::move(in));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("success"));
    const auto& at = p.session().attempts;
    QCOMPARE(at[at.size() - 3].backend, std::string("built-in translator"));
    QCOMPARE(at[at.size() - 3].round, 2);
    QCOMPARE(at[at.size() - 2].stage, nesy::session::Stage::CheckCode);
    QCOMPARE(at[at.size() - 2].round, 2);
    QCOMPARE(at.back().stage, nesy::session::Stage::DryRun);
    QCOMPARE(at.back().round, 2);
  }
};

QTEST_APPLESS_MAIN(TestPipelinePolicy)
#include "tst_pipeline_policy.moc"
