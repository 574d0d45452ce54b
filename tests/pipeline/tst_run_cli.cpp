// `nesyplan run` (docs/pipeline.md and §5) as a process: the paper's three demonstrations end to
// end, the replanning loop as the JSON and the session file show it, clear errors for bad
// input, a recorded run replayed over HTTP on 127.0.0.1 giving the same session, and
// --execute none stopping after the dry-run.

#include <QByteArray>
#include <QtTest>
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "llm/cassette.h"
#include "llm/fault.h"
#include "llm/fingerprint.h"
#include "llm/simulated_backend.h"
#include "session/session_file.h"
#include "support/cli_test_helpers.h"
#include "support/http_test_server.h"
#include "support/run_process.h"
#include "world/problem.h"
#include "world/scene_file.h"

using nesy::test::cli_path;
using nesy::test::HttpTestServer;
using nesy::test::ProcessResult;
using nesy::test::run_process;
using nlohmann::json;
namespace session = nesy::session;
namespace llm = nesy::llm;
namespace world = nesy::world;

namespace {

constexpr const char* kPickplaceGoal = "Move the closest block into the basket";
constexpr const char* kStackGoal =
    "Stack the blocks in a new order at the right side of the table. Red at the bottom, green in the middle, and "
    "blue at the top.";
constexpr const char* kRearrangeGoal =
    "Rearrange the blocks in alphabetic order from left to right, based on the letters on the top.";

// The seed search and the runs that test the pipeline's logic rather than the camera look
// through a smaller camera: the seed draws the same faults at any size (checked once by
// hand over seeds 1..40), and rendering, which every closed-loop step does, costs a quarter.
constexpr const char* kSmallCamera = "640x360";
// 24 seeds hold four that replan to success (1, 12, 17, 23) and one that fails (11); more
// would cost minutes under AddressSanitizer.
constexpr std::uint64_t kSeedsSearched = 24;
// Named as --api-key-env for the HTTP run and never set: the replay server needs no key.
constexpr const char* kUnsetKeyEnv = "NESY_TEST_RUN_CLI_UNSET_KEY";

const std::vector<std::string> kAllStages = {"perceive",  "describe",   "formulate", "check",   "plan",
                                             "translate", "check-code", "dry-run",   "approve", "dispatch"};

std::string scene_path(const std::string& name) {
  return std::string(NESY_RESOURCE_DIR) + "/scenes/" + name + ".scene.json";
}

std::string domain_path() {
  return std::string(NESY_RESOURCE_DIR) + "/domains/blocksworld.pddl";
}

std::vector<std::string> run_args(const std::string& scene, const std::string& goal,
                                  const std::vector<std::string>& extra) {
  std::vector<std::string> args = {cli_path(), "run", "--scene", scene, "--goal", goal};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string join(const std::vector<std::string>& parts, const char* separator = " ") {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A --json run: the process and the one object it printed (discarded when it is not JSON).
struct JsonRun {
  ProcessResult process;
  json out;
};

JsonRun run_json(const std::vector<std::string>& args) {
  JsonRun r;
  r.process = run_process(args);
  r.out = json::parse(r.process.out, nullptr, /*allow_exceptions=*/false);
  return r;
}

std::vector<std::string> stages_of(const json& attempts) {
  std::vector<std::string> out;
  for (const json& a : attempts) out.push_back(a.value("stage", "?"));
  return out;
}

std::vector<std::string> stages_of(const session::Session& s) {
  std::vector<std::string> out;
  for (const session::Attempt& a : s.attempts) out.push_back(std::string(nesy::session::to_string(a.stage)));
  return out;
}

std::string failure_of(const json& attempt) {
  const json& f = attempt.at("failure");
  return f.is_null() ? std::string() : f.get<std::string>();
}

// The attempts as "stage rROUND FAILURE [FAULT]" lines: what a run did, without its timing.
std::string outline(const json& attempts) {
  std::string out;
  for (const json& a : attempts) {
    out += a.value("stage", "?") + " r" + std::to_string(a.value("round", -1)) + " " +
           (a["failure"].is_null() ? std::string("ok") : a["failure"].get<std::string>());
    if (a.contains("injected_fault")) out += " [" + a["injected_fault"].get<std::string>() + "]";
    out += "\n";
  }
  return out;
}

// The loop a stage that checks an LLM answer (named as the JSON prints it) sends a failure back
// to, by its LLM stage's name; "" for the other stages.
std::string loop_of(const std::string& checking_stage) {
  const std::optional<nesy::session::Stage> stage = nesy::session::parse_stage(checking_stage);
  if (!stage || nesy::session::asks_llm(*stage)) return {};
  const std::optional<nesy::session::Stage> loop = nesy::session::loop_of(*stage);
  return loop ? std::string(nesy::session::to_string(*loop)) : std::string();
}

// Session comparison that says which fields differ, not only that something does.
template <typename T>
void differs(std::vector<std::string>& out, const std::string& name, const T& a, const T& b) {
  if (!(a == b)) out.push_back(name);
}

void differs(std::vector<std::string>& out, const std::string& name, const std::string& a, const std::string& b) {
  if (a != b) out.push_back(name + " ('" + a.substr(0, 200) + "' vs '" + b.substr(0, 200) + "')");
}

std::string attempt_difference(const session::Attempt& a, const session::Attempt& b) {
  std::vector<std::string> d;
  differs(d, "number", a.number, b.number);
  differs(d, "stage", a.stage, b.stage);
  differs(d, "round", a.round, b.round);
  differs(d, "prompt", a.prompt, b.prompt);
  differs(d, "feedback", a.feedback, b.feedback);
  differs(d, "reply", a.reply, b.reply);
  differs(d, "artifact", a.artifact, b.artifact);
  differs(d, "diagnostics", a.diagnostics, b.diagnostics);
  differs(d, "failure", a.failure, b.failure);
  differs(d, "failure_message", a.failure_message, b.failure_message);
  differs(d, "cancelled", a.cancelled, b.cancelled);
  differs(d, "started_at", a.started_at, b.started_at);
  differs(d, "seconds", a.seconds, b.seconds);
  differs(d, "llm_seconds", a.llm_seconds, b.llm_seconds);
  differs(d, "prompt_tokens", a.prompt_tokens, b.prompt_tokens);
  differs(d, "completion_tokens", a.completion_tokens, b.completion_tokens);
  differs(d, "model", a.model, b.model);
  differs(d, "backend", a.backend, b.backend);
  differs(d, "simulated", a.simulated, b.simulated);
  differs(d, "injected_fault", a.injected_fault, b.injected_fault);
  differs(d, "edited_by_operator", a.edited_by_operator, b.edited_by_operator);
  return join(d, "; ");
}

std::string session_difference(const session::Session& a, const session::Session& b) {
  std::vector<std::string> d;
  differs(d, "scene", a.scene, b.scene);
  differs(d, "frame_png", a.frame_png == b.frame_png, true);
  differs(d, "description", a.description, b.description);
  differs(d, "goal", a.goal, b.goal);
  differs(d, "settings", a.settings, b.settings);
  if (a.attempts.size() != b.attempts.size())
    d.push_back("attempts: " + std::to_string(a.attempts.size()) + " vs " + std::to_string(b.attempts.size()));
  for (std::size_t i = 0; i < std::min(a.attempts.size(), b.attempts.size()); ++i)
    if (const std::string what = attempt_difference(a.attempts[i], b.attempts[i]); !what.empty())
      d.push_back("attempts[" + std::to_string(i) + "] (" + std::string(nesy::session::to_string(a.attempts[i].stage)) +
                  "): " + what);
  differs(d, "problem", a.problem, b.problem);
  differs(d, "plan", a.plan, b.plan);
  differs(d, "program", a.program, b.program);
  differs(d, "approvals", a.approvals, b.approvals);
  differs(d, "log", a.log, b.log);
  differs(d, "outcome", a.outcome, b.outcome);
  differs(d, "failure", a.failure, b.failure);
  differs(d, "final_world", a.final_world, b.final_world);
  differs(d, "goal_reached", a.goal_reached, b.goal_reached);
  return join(d, "\n");
}

// What must differ between a simulated run and its replay over HTTP: timing, which backend
// answered and what the simulator says it injected; everything else must not.
void clear_what_must_differ(session::Session& s) {
  for (session::Attempt& a : s.attempts) {
    a.started_at = a.seconds = a.llm_seconds = 0;
    a.backend.clear();
    a.simulated = false;
    a.injected_fault.clear();
    // The simulator streams its answers; a canned server may answer each whole.
    a.streamed = false;
    a.first_token_seconds = 0;
  }
  s.settings.llm_backend.clear();
  s.settings.llm_model.clear();
  s.settings.llm_base_url.clear();
  s.settings.llm_api_key_env.clear();
  s.settings.llm_seed = 0;
  for (session::LogEntry& e : s.log) e.time = 0;
  for (session::Approval& a : s.approvals) a.at = 0;
}

// The perceive and plan artifacts say how long detection and search took ("4 detections in
// 0.033 s:", "; 12 expanded, 0.001 s, ..."): wall-clock times, which no replay reproduces.
void mask_wall_clock(session::Session& s) {
  static const std::regex seconds(R"(\b[0-9]+\.[0-9]{3} s\b)");
  for (session::Attempt& a : s.attempts)
    if (a.stage == nesy::session::Stage::Perceive || a.stage == nesy::session::Stage::Plan)
      a.artifact = std::regex_replace(a.artifact, seconds, "#.### s");
}

// The request the HTTP backend put on the wire, back as a llm::Request: the fields the
// fingerprint hashes (llm/fingerprint.h).
llm::Request request_from_wire(const json& body) {
  llm::Request r;
  for (const json& m : body.at("messages")) {
    llm::Message message;
    const std::string role = m.at("role");
    message.role = role == "system" ? llm::Role::System : role == "assistant" ? llm::Role::Assistant : llm::Role::User;
    const json& content = m.at("content");
    if (content.is_string()) {
      message.text = content.get<std::string>();
    } else {
      for (const json& part : content) {
        if (part.at("type") == "text") message.text += part.at("text").get<std::string>();
        if (part.at("type") != "image_url") continue;
        const std::string url = part.at("image_url").at("url");
        const std::size_t semicolon = url.find(';'), comma = url.find(',');
        llm::Image image;
        image.mime_type = url.substr(5, semicolon - 5);  // after "data:"
        image.bytes = QByteArray::fromBase64(QByteArray::fromStdString(url.substr(comma + 1))).toStdString();
        message.images.push_back(std::move(image));
      }
    }
    r.messages.push_back(std::move(message));
  }
  r.temperature = body.at("temperature");
  r.max_tokens = body.at("max_tokens");
  if (body.contains("stop")) r.stop = body.at("stop").get<std::vector<std::string>>();
  r.json_mode = body.contains("response_format");
  return r;
}

// One run of the seed search: `nesyplan run` on the stack scene with the paper's fault rates.
struct SeedRun {
  std::uint64_t seed = 0;
  JsonRun run;
  [[nodiscard]] bool replanned_to_success() const {
    const json& attempts = run.out.at("attempts");
    return run.out.at("outcome") == "success" &&
           std::any_of(attempts.begin(), attempts.end(), [](const json& a) { return !a["failure"].is_null(); });
  }
  [[nodiscard]] int failed_attempts() const {
    const json& attempts = run.out.at("attempts");
    return static_cast<int>(
        std::count_if(attempts.begin(), attempts.end(), [](const json& a) { return !a["failure"].is_null(); }));
  }
};

std::vector<std::string> seed_args(std::uint64_t seed, const std::vector<std::string>& extra) {
  // Open loop: these runs test the replanning loop; the closed loop has tests of its own.
  std::vector<std::string> args = {"--seed", std::to_string(seed), "--camera", kSmallCamera, "--execute",
                                   "sim",    "--open-loop"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_args(scene_path("stack"), kStackGoal, args);
}

}  // namespace

class TestRunCli : public QObject {
  Q_OBJECT

  nesy::test::TempFiles files_;
  std::optional<std::vector<SeedRun>> seed_runs_;  // the search, made once for the suite

  // Seeds 1..kSeedsSearched, each run once with --execute sim and the paper's fault rates.
  std::vector<SeedRun>& seed_runs() {
    if (!seed_runs_) {
      seed_runs_.emplace();
      for (std::uint64_t seed = 1; seed <= kSeedsSearched; ++seed)
        seed_runs_->push_back({seed, run_json(seed_args(seed, {"--json"}))});
    }
    return *seed_runs_;
  }

  // The seeds where an attempt failed and the run still succeeded.
  std::vector<SeedRun*> replanned_seeds() {
    std::vector<SeedRun*> out;
    for (SeedRun& r : seed_runs())
      if (r.run.out.is_object() && r.replanned_to_success()) out.push_back(&r);
    return out;
  }

  // The loaded session's world satisfies every placement of the task the goal names.
  static void verify_goal_placements(const session::Session& s) {
    const world::Task* task = llm::match_task(s.scene.tasks, s.goal);
    QVERIFY2(task != nullptr, s.goal.c_str());
    QVERIFY(!task->goal.placements.empty());
    QVERIFY(s.final_world.has_value());
    QVERIFY(world::check_world(*s.final_world).empty());
    for (const world::GoalPlacement& p : task->goal.placements) {
      const world::Block* b = s.final_world->block(p.block);
      QVERIFY2(b != nullptr, p.block.c_str());
      QVERIFY2(b->on == p.on, (p.block + " is on '" + b->on.id + "', wanted on '" + p.on.id + "'").c_str());
    }
  }

  // `nesyplan plan --json` on the blocks-world domain: the optimal plan's length.
  int optimal_length(const char* file_name, const std::string& problem) {
    const auto r = run_process({cli_path(), "plan", domain_path(), files_.write(file_name, problem), "--json"});
    const json out = json::parse(r.out, nullptr, false);
    if (r.exit_code != 0 || !out.is_object() || out["status"] != "solved") {
      qWarning("nesyplan plan: %s", describe_process(r).c_str());
      return -1;
    }
    return static_cast<int>(out["plan"].size());
  }

 private slots:
  void initTestCase() {
    // Inherited by the CLI processes: 127.0.0.1 never goes through a proxy.
    qputenv("no_proxy", "127.0.0.1,localhost");
    qputenv("NO_PROXY", "127.0.0.1,localhost");
    qunsetenv(kUnsetKeyEnv);
  }

  // 1. The paper's three demonstrations, no faults injected, executed on the simulated cell.
  void paperDemonstrations_data() {
    QTest::addColumn<QString>("scene");
    QTest::addColumn<QString>("goal");
    QTest::addColumn<int>("length");  // 0: the optimal length `nesyplan plan` finds
    QTest::addColumn<QStringList>("steps");
    QTest::newRow("pickplace") << "pickplace" << kPickplaceGoal << 2 << QStringList();
    // The paper's Fig. 5.
    QTest::newRow("stack") << "stack" << kStackGoal << 8
                           << QStringList{"(unstack blue red)", "(putdown blue t1)", "(unstack red green)",
                                          "(putdown red t6)",   "(pickup green t2)", "(stack green red)",
                                          "(pickup blue t1)",   "(stack blue green)"};
    QTest::newRow("rearrange") << "rearrange" << kRearrangeGoal << 0 << QStringList();
  }

  void paperDemonstrations() {
    QFETCH(QString, scene);
    QFETCH(QString, goal);
    QFETCH(int, length);
    QFETCH(QStringList, steps);
    const std::string session_file = files_.path(("demo-" + scene + ".nesy").toUtf8().constData());
    JsonRun r = run_json(run_args(scene_path(scene.toStdString()), goal.toStdString(),
                                  {"--sim-faults", "none", "--execute", "sim", "--json", "--session", session_file}));
    QVERIFY2(r.process.exit_code == 0 && r.out.is_object(), describe_process(r.process).c_str());
    json& out = r.out;
    QCOMPARE(out["outcome"], json("success"));
    QVERIFY(out["failure"].is_null());
    QCOMPARE(out["goal_reached"], json(true));
    QCOMPARE(out["executed"], json(true));
    QCOMPARE(out["simulated_llm"], json(true));
    QCOMPARE(out["session"], json(session_file));
    QCOMPARE(join(stages_of(out["attempts"])), join(kAllStages));
    for (const json& a : out["attempts"]) {
      QVERIFY2(a["failure"].is_null(), a.dump().c_str());
      QCOMPARE(a["round"], json(0));
      QVERIFY2(!a.contains("injected_fault"), a.dump().c_str());
      QCOMPARE(a.contains("tokens"), nesy::test::names_llm_stage(a["stage"].get<std::string>()));
    }

    // The plan: its length, its steps where the paper prints them.
    const json& plan = out["plan"];
    std::vector<std::string> printed;
    for (const json& step : plan) printed.push_back(step.get<std::string>());
    if (!steps.isEmpty()) {
      std::vector<std::string> wanted;
      for (const QString& s : steps) wanted.push_back(s.toStdString());
      QCOMPARE(join(printed, "\n"), join(wanted, "\n"));
    }

    // The session file holds what the run printed, and more.
    const session::SessionLoad load = session::load_session(session_file);
    QVERIFY2(load.ok(), load.error.c_str());
    const session::Session& s = *load.session;
    QCOMPARE(s.attempts.size(), out["attempts"].size());
    for (std::size_t i = 0; i < s.attempts.size(); ++i) {
      const session::Attempt& a = s.attempts[i];
      const json& printed_attempt = out["attempts"][i];
      QCOMPARE(a.number, static_cast<int>(i) + 1);
      QCOMPARE(std::string(nesy::session::to_string(a.stage)), printed_attempt["stage"].get<std::string>());
      QCOMPARE(a.round, printed_attempt["round"].get<int>());
      QCOMPARE(a.failure, failure_of(printed_attempt));
      QVERIFY2(a.injected_fault.empty(), a.injected_fault.c_str());
      QVERIFY2(!a.artifact.empty(), std::string(nesy::session::to_string(a.stage)).c_str());
      if (nesy::session::asks_llm(a.stage)) {
        // Every simulated answer is labelled so (docs/llm-simulator.md).
        QVERIFY(a.simulated);
        QCOMPARE(a.backend, std::string("sim"));
        QVERIFY(!a.prompt.empty() && !a.reply.empty());
        QCOMPARE(a.prompt_tokens + a.completion_tokens, printed_attempt["tokens"].get<int>());
      }
    }
    QVERIFY(s.frame_png.size() > 8);
    QCOMPARE(s.frame_png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n"));
    QVERIFY(contains(s.problem, "(define (problem"));
    QVERIFY(!s.program.empty());
    QVERIFY(contains(s.program, "rw."));
    // The session's plan is the printed one, in IPC form with its cost.
    QCOMPARE(s.plan, join(printed, "\n") + "\n; cost = " + std::to_string(printed.size()) + " (unit cost)\n");
    QCOMPARE(s.approvals.size(), std::size_t{1});
    QVERIFY(!s.approvals[0].valid);  // spent by the dispatch it authorised
    QCOMPARE(s.approvals[0].by, std::string("cli --execute sim"));
    QCOMPARE(s.approvals[0].artifact_hash.size(), std::size_t{64});
    QVERIFY(!s.log.empty());
    const auto primitives =
        std::count_if(s.log.begin(), s.log.end(), [](const session::LogEntry& e) { return e.kind == "primitive"; });
    // A pick or a place per step (hand-overs add more).
    QVERIFY2(primitives >= static_cast<long>(printed.size()), std::to_string(primitives).c_str());
    verify_goal_placements(s);
    if (QTest::currentTestFailed()) return;
    QVERIFY(s.goal_reached);
    QCOMPARE(s.outcome, std::string("success"));
    QVERIFY(s.failure.empty());
    QCOMPARE(s.goal, goal.toStdString());
    QCOMPARE(s.settings.llm_backend, std::string("sim"));
    QCOMPARE(s.settings.execute, std::string("sim"));
    QVERIFY(s.settings.llm_api_key_env.empty());

    // Optimal: as long as the planner's plan for the problem a perfect LLM writes, and for
    // the problem this run wrote.
    const world::Task* task = llm::match_task(s.scene.tasks, s.goal);
    QVERIFY(task != nullptr);
    const int optimal = optimal_length("perfect.pddl", world::problem_pddl(s.scene.world, task->goal));
    QVERIFY(optimal > 0);
    QCOMPARE(optimal_length("session.pddl", s.problem), optimal);
    QCOMPARE(static_cast<int>(printed.size()), length > 0 ? length : optimal);
    QCOMPARE(static_cast<int>(printed.size()), optimal);
  }

  // 2. With the paper's fault rates, what failed and how it was repaired is visible in the
  // JSON: each failure follows the answer that carried the fault, with the code that fault
  // kind calls for, and sends the run back to the stage that made the answer.
  void replanningIsVisibleInTheJson() {
    std::vector<SeedRun>& runs = seed_runs();
    QCOMPARE(runs.size(), std::size_t{kSeedsSearched});
    std::vector<std::string> found;
    for (SeedRun& sr : runs) {
      const std::string seed = "seed " + std::to_string(sr.seed) + ": ";
      const ProcessResult& p = sr.run.process;
      json& out = sr.run.out;
      QVERIFY2(p.signal == 0 && !p.hung && out.is_object(), (seed + describe_process(p)).c_str());
      const std::string outcome = out["outcome"];
      QVERIFY2(outcome == "success" || outcome == "failure", (seed + outcome).c_str());
      QCOMPARE(p.exit_code, outcome == "success" ? 0 : 1);
      const json& attempts = out["attempts"];
      bool any_failed = false;
      for (std::size_t i = 0; i < attempts.size(); ++i) {
        const json& a = attempts[i];
        const std::string where = seed + "attempt " + std::to_string(i + 1) + " " + a.dump();
        const std::string stage = a["stage"], failure = failure_of(a);
        any_failed = any_failed || !failure.empty();
        // An answer carrying a fault is stopped by the very next stage, with the code for its kind.
        if (a.contains("injected_fault") && failure.empty()) {
          const auto kind = llm::parse_fault_kind(a["injected_fault"].get<std::string>());
          QVERIFY2(kind.has_value(), where.c_str());
          QVERIFY2(i + 1 < attempts.size(), where.c_str());
          QVERIFY2(failure_of(attempts[i + 1]) == llm::expected_failure(*kind),
                   (where + " then " + attempts[i + 1].dump()).c_str());
        }
        if (failure.empty() || loop_of(stage).empty()) continue;
        // A checking stage's failure: the answer before it carried an injected fault ...
        QVERIFY2(i > 0 && attempts[i - 1].contains("injected_fault"), where.c_str());
        const json& answer = attempts[i - 1];
        QCOMPARE(answer["stage"].get<std::string>(), loop_of(stage));
        const auto kind = llm::parse_fault_kind(answer["injected_fault"].get<std::string>());
        QVERIFY2(kind.has_value(), answer.dump().c_str());
        QCOMPARE(failure, std::string(llm::expected_failure(*kind)));
        // ... and the stage that made the answer runs again, one round on; or the run ends with it.
        if (i + 1 == attempts.size()) {
          QCOMPARE(outcome, std::string("failure"));
          QCOMPARE(out["failure"], json(failure));
          continue;
        }
        const json& next = attempts[i + 1];
        QVERIFY2(next["stage"] == loop_of(stage), (where + " then " + next.dump()).c_str());
        QVERIFY2(next["round"].get<int>() >= 1 && next["round"] == answer["round"].get<int>() + 1,
                 (where + " then " + next.dump()).c_str());
      }
      if (!any_failed) {
        // Nothing injected, nothing failed: the ten stages once each.
        QCOMPARE(outcome, std::string("success"));
        QCOMPARE(join(stages_of(attempts)), join(kAllStages));
      }
      if (outcome == "success") {
        QCOMPARE(out["goal_reached"], json(true));
        QCOMPARE(out["executed"], json(true));
        QCOMPARE(attempts.back()["stage"], json("dispatch"));
        // Nothing moves before every injected fault was caught.
        QCOMPARE(attempts[attempts.size() - 2]["stage"], json("approve"));
      } else {
        QCOMPARE(out["executed"], json(false));
      }
      if (outcome == "success" && any_failed) found.push_back(std::to_string(sr.seed));
    }
    qInfo("seeds 1..%d that replanned to success: %s", static_cast<int>(kSeedsSearched), join(found, ", ").c_str());
    QVERIFY2(!found.empty(), "no seed searched failed an attempt and still succeeded");
  }

  // 2b. The same seeds with --max-replans 0: the first failure ends the run, as it began.
  void noReplansEndsAtTheFirstFailure() {
    const std::vector<SeedRun*> seeds = replanned_seeds();
    QVERIFY(!seeds.empty());
    for (SeedRun* sr : seeds) {
      const std::string seed = "seed " + std::to_string(sr->seed);
      JsonRun r = run_json(seed_args(sr->seed, {"--json", "--max-replans", "0"}));
      QVERIFY2(r.process.exit_code == 1 && r.out.is_object(), (seed + describe_process(r.process)).c_str());
      QCOMPARE(r.out["outcome"], json("failure"));
      QCOMPARE(r.out["executed"], json(false));
      QCOMPARE(r.out["goal_reached"], json(false));
      // The attempts are the replanning run's, up to and including its first failure.
      const json& before = sr->run.out["attempts"];
      const auto first_failure =
          std::find_if(before.begin(), before.end(), [](const json& a) { return !a["failure"].is_null(); });
      QVERIFY(first_failure != before.end());
      const json prefix(before.begin(), first_failure + 1);
      QCOMPARE(outline(r.out["attempts"]), outline(prefix));
      QCOMPARE(r.out["failure"], (*first_failure)["failure"]);
    }
  }

  // 3. Bad input: a clear error and the right exit status, never a crash.
  void aMissingSceneIsAUsageError() {
    const std::string missing = files_.path("no-such.scene.json");
    const auto r = run_process(run_args(missing, kStackGoal, {"--json"}));
    QVERIFY2(r.exit_code == 2 && r.signal == 0, describe_process(r).c_str());
    QVERIFY2(contains(r.err, missing), r.err.c_str());
    QVERIFY2(r.out.empty(), r.out.c_str());
  }

  void aMalformedSceneNamesTheFile_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("content");
    QTest::addColumn<QString>("detail");  // what the message must say beside the file name
    QTest::newRow("truncated JSON") << "truncated.scene.json"
                                    << R"({"format": "nesyplan-scene", "version": 1, "objects": [)"
                                    << "not valid JSON";
    json scene = json::parse(read_text(scene_path("stack")));
    for (json& object : scene["objects"])
      if (object["id"] == "red") object["on"] = "gren";
    QTest::newRow("unknown support") << "gren.scene.json" << QString::fromStdString(scene.dump(2)) << "gren";
    QTest::newRow("empty file") << "empty.scene.json"
                                << ""
                                << "";
    json huge = json::parse(read_text(scene_path("stack")));
    std::string huge_text = huge.dump(2);
    huge_text.replace(huge_text.find("\"version\": 1"), 12, "\"version\": 1e999");
    // dump(2) sorts the keys: "version" is the last member, on the last line but one.
    const std::size_t version_line =
        1 + static_cast<std::size_t>(std::count(huge_text.begin(), huge_text.begin() + huge_text.find("1e999"), '\n'));
    QTest::newRow("a number past a double") << "huge.scene.json" << QString::fromStdString(huge_text)
                                            << QString::fromStdString("line " + std::to_string(version_line) +
                                                                      ", column 14: the number '1e999' is too large");
    QTest::newRow("not a scene") << "other.scene.json"
                                 << R"({"format": "nesyplan-session", "version": 2})"
                                 << "";
    // Issue 21, item 7: a name PDDL cannot carry, a height no table has, a robot model the
    // arms would not be: refused when the scene is read, at the file's line and column, not
    // after every LLM replan as problem.syntax.
    const std::string stack_text = read_text(scene_path("stack"));
    const auto refused = [&](const char* row, const char* name, const std::string& from, const std::string& to,
                             const std::string& detail) {
      std::string text = stack_text;
      const std::size_t at = text.find(from);
      QVERIFY2(at != std::string::npos, from.c_str());
      text.replace(at, from.size(), to);
      const std::size_t value = at + to.find(": ") + 2;
      const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + value, '\n'));
      const std::size_t column = value - text.rfind('\n', value);
      QTest::newRow(row) << name << QString::fromStdString(text)
                         << QString::fromStdString(":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                                                   detail);
    };
    refused("a name PDDL cannot carry", "name.scene.json", "\"id\": \"green\"", "\"id\": \"?x\"",
            "/objects/1/id: '?x' is not a PDDL name");
    refused("a table height past physics", "height.scene.json", "\"height\": 0.765", "\"height\": 1e308",
            "/table/height: a table height of 1e+308 m");
    refused("an arm model elsewhere", "urdf.scene.json", "\"urdf\": \"robot/dual_ur5e.urdf\"",
            "\"urdf\": \"/etc/passwd\"", "/arms/0/urdf: '/etc/passwd'");
  }

  void aMalformedSceneNamesTheFile() {
    QFETCH(QString, name);
    QFETCH(QString, content);
    QFETCH(QString, detail);
    const std::string file = files_.write(name.toUtf8().constData(), content.toStdString());
    const auto r = run_process(run_args(file, kStackGoal, {"--json"}));
    QVERIFY2(r.exit_code == 1 && r.signal == 0, describe_process(r).c_str());
    QCOMPARE(line_count(r.err), std::size_t{1});
    QVERIFY2(r.err.rfind("nesyplan run: ", 0) == 0, r.err.c_str());
    QVERIFY2(contains(r.err, file), r.err.c_str());
    QVERIFY2(contains(r.err, detail.toStdString()), r.err.c_str());
    QVERIFY2(r.out.empty(), r.out.c_str());
  }

  void aGoalTheSimulatorDoesNotKnowFailsCleanly() {
    const std::string session_file = files_.path("unknown-goal.nesy");
    JsonRun r = run_json(run_args(
        scene_path("stack"), "make a pyramid",
        {"--sim-faults", "none", "--camera", kSmallCamera, "--execute", "sim", "--json", "--session", session_file}));
    QVERIFY2(r.process.exit_code == 1 && r.process.signal == 0 && r.out.is_object(),
             describe_process(r.process).c_str());
    QCOMPARE(r.out["outcome"], json("failure"));
    // The simulator says what it could not read (llm.not-understood); asking again would get
    // the same answer, so formulate ends at once, neither re-asked nor llm.stuck.
    QCOMPARE(r.out["failure"], json("llm.not-understood"));
    QCOMPARE(r.out["executed"], json(false));
    QCOMPARE(r.out["goal_reached"], json(false));
    QCOMPARE(r.out["plan"], json::array());
    QCOMPARE(r.out["session"], json(session_file));
    const json& attempts = r.out["attempts"];
    QCOMPARE(attempts.size(), std::size_t{3});  // perceive, describe, formulate
    QCOMPARE(attempts.back()["stage"], json("formulate"));
    QCOMPARE(attempts.back()["failure"], json("llm.not-understood"));
    QVERIFY2(contains(attempts.back()["message"].get<std::string>(), "'pyramid'"), attempts.back().dump().c_str());
    for (const json& a : attempts) QVERIFY2(a["stage"] != "check" && a["stage"] != "dispatch", a.dump().c_str());

    const session::SessionLoad load = session::load_session(session_file);
    QVERIFY2(load.ok(), load.error.c_str());
    const session::Session& s = *load.session;
    QCOMPARE(s.outcome, std::string("failure"));
    QCOMPARE(s.failure, std::string("llm.not-understood"));
    QVERIFY(!s.goal_reached);
    QCOMPARE(s.goal, std::string("make a pyramid"));
    QCOMPARE(s.attempts.size(), attempts.size());
    QVERIFY(s.approvals.empty());
    QVERIFY(!s.final_world.has_value());
    // What it did not read, and goals it does, are in the session for the operator to read.
    QVERIFY2(contains(s.attempts.back().failure_message, "'pyramid'") &&
                 contains(s.attempts.back().failure_message, "\"reverse the tower\""),
             s.attempts.back().failure_message.c_str());
  }

  void aBadCameraIsRefused_data() {
    QTest::addColumn<QString>("camera");
    QTest::newRow("no height") << "12";
    QTest::newRow("too small") << "12x8";
    QTest::newRow("trailing text") << "1280x720p";
    QTest::newRow("not numbers") << "wide";
  }

  void aBadCameraIsRefused() {
    QFETCH(QString, camera);
    const auto r = run_process(run_args(scene_path("stack"), kStackGoal, {"--camera", camera.toStdString(), "--json"}));
    QVERIFY2(r.exit_code == 1 && r.signal == 0, describe_process(r).c_str());
    QCOMPARE(line_count(r.err), std::size_t{1});
    QVERIFY2(contains(r.err, "--camera"), r.err.c_str());
    QVERIFY2(contains(r.err, camera.toStdString()), r.err.c_str());
    QVERIFY2(r.out.empty(), r.out.c_str());
  }

  void anUnwritableSessionPathIsReported() {
    // Under a regular file: no folder can be made there, whoever runs the test (root included).
    const std::string not_a_folder = files_.write("plain-file", "x");
    const std::string session_file = not_a_folder + "/run.nesy";
    JsonRun r =
        run_json(run_args(scene_path("stack"), kStackGoal,
                          {"--sim-faults", "none", "--camera", kSmallCamera, "--json", "--session", session_file}));
    QVERIFY2(r.process.exit_code == 1 && r.process.signal == 0, describe_process(r.process).c_str());
    QVERIFY2(contains(r.process.err, "nesyplan run: " + session_file), r.process.err.c_str());
    // Refused before the run starts: nothing ran, nothing is printed as a result.
    QVERIFY2(r.process.out.empty(), r.process.out.c_str());
    QVERIFY2(!contains(r.process.err, "perceive"), r.process.err.c_str());
    QFileInfo info(QString::fromStdString(not_a_folder));
    QVERIFY(info.isFile());
  }

  // Backend and option errors, found before the pipeline starts.
  void badOptionsAreRefusedBeforeRunning_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<int>("exit_code");
    QTest::addColumn<QString>("message");  // in the one line on stderr; "@" stands for the temporary folder
    QTest::newRow("unknown backend") << QStringList{"--llm", "gpt"} << 1 << "unknown backend 'gpt'";
    QTest::newRow("missing cassette") << QStringList{"--llm", "replay:@/none.cassette.json"} << 1
                                      << "@/none.cassette.json";
    QTest::newRow("unwritable cassette") << QStringList{"--record", "@/plain-file/x.cassette.json"} << 1
                                         << "@/plain-file/x.cassette.json";
    QTest::newRow("replans out of range") << QStringList{"--max-replans", "101"} << 2 << "--max-replans";
    QTest::newRow("unknown execution") << QStringList{"--execute", "real"} << 2 << "--execute";
    QTest::newRow("unknown fault rates") << QStringList{"--sim-faults", "some"} << 2 << "--sim-faults";
  }

  void badOptionsAreRefusedBeforeRunning() {
    QFETCH(QStringList, options);
    QFETCH(int, exit_code);
    QFETCH(QString, message);
    files_.write("plain-file", "x");
    std::string folder = files_.path("plain-file");
    folder.erase(folder.rfind('/'));
    const auto expand = [&folder](const QString& text) {
      std::string out = text.toStdString();
      if (const std::size_t at = out.find('@'); at != std::string::npos) out.replace(at, 1, folder);
      return out;
    };
    std::vector<std::string> extra = {"--json"};
    for (const QString& o : options) extra.push_back(expand(o));
    const auto r = run_process(run_args(scene_path("stack"), kStackGoal, extra));
    QVERIFY2(r.exit_code == exit_code && r.signal == 0, describe_process(r).c_str());
    QVERIFY2(contains(r.err, expand(message)), r.err.c_str());
    QVERIFY2(r.out.empty(), r.out.c_str());
    // Refused before perceiving: nothing of the pipeline was printed.
    QVERIFY2(!contains(r.err, "perceive"), r.err.c_str());
  }

  // 4. The cassette bar: a simulated run that replanned, recorded, then served to the HTTP
  // backend by a server on 127.0.0.1, gives the same session but for timing and backend.
  void replayOverHttpGivesTheSameSession() {
    const std::vector<SeedRun*> seeds = replanned_seeds();
    QVERIFY(!seeds.empty());
    // The seed with the most replans (the first of those): the longest conversation.
    SeedRun* chosen = *std::max_element(seeds.begin(), seeds.end(), [](const SeedRun* a, const SeedRun* b) {
      return a->failed_attempts() < b->failed_attempts();
    });
    const std::string seed = std::to_string(chosen->seed);
    qInfo("replaying seed %s (%d failed attempts)", seed.c_str(), chosen->failed_attempts());
    const std::string cassette_file = files_.path("A.cassette.json");
    const std::string session_a = files_.path("A.nesy"), session_b = files_.path("B.nesy");

    JsonRun a = run_json(seed_args(chosen->seed, {"--json", "--record", cassette_file, "--session", session_a}));
    QVERIFY2(a.process.exit_code == 0 && a.out.is_object(), describe_process(a.process).c_str());
    QCOMPARE(a.out["outcome"], json("success"));
    // Recording changes nothing: the same attempts as the search's run of this seed.
    QCOMPARE(outline(a.out["attempts"]), outline(chosen->run.out["attempts"]));

    const llm::CassetteRead read = llm::read_cassette(cassette_file);
    QVERIFY2(read.cassette.has_value(), read.error.c_str());
    const std::vector<llm::Exchange>& exchanges = read.cassette->exchanges;
    const json& attempts_a = a.out["attempts"];
    const auto llm_attempts = std::count_if(attempts_a.begin(), attempts_a.end(), [](const json& at) {
      return nesy::test::names_llm_stage(at["stage"].get<std::string>());
    });
    QCOMPARE(static_cast<long>(exchanges.size()), static_cast<long>(llm_attempts));

    HttpTestServer server;
    for (const llm::Exchange& e : exchanges) {
      nesy::test::CannedResponse reply;
      reply.body =
          nesy::test::chat_reply_body(e.response.text, e.response.finish_reason, e.response.usage.prompt_tokens,
                                      e.response.usage.completion_tokens, e.response.model);
      server.push(std::move(reply));
    }
    JsonRun b =
        run_json(seed_args(chosen->seed, {"--json", "--llm", "http", "--base-url", server.base_url(), "--model",
                                          "nesyplan-sim", "--api-key-env", kUnsetKeyEnv, "--session", session_b}));
    QVERIFY2(b.process.exit_code == 0 && b.out.is_object(), describe_process(b.process).c_str());
    QCOMPARE(b.out["simulated_llm"], json(false));

    // Each request is the recorded one: the same messages, the same fingerprint.
    const std::vector<nesy::test::ReceivedRequest> received = server.requests();
    QCOMPARE(received.size(), exchanges.size());
    for (std::size_t i = 0; i < received.size(); ++i) {
      const std::string where = "request " + std::to_string(i + 1) + " (" + exchanges[i].purpose + ")";
      QCOMPARE(received[i].method, std::string("POST"));
      QCOMPARE(received[i].path, std::string("/v1/chat/completions"));
      QVERIFY2(!received[i].header("Authorization").has_value(), where.c_str());  // no key is set
      const json body = json::parse(received[i].body, nullptr, false);
      QVERIFY2(body.is_object(), where.c_str());
      QCOMPARE(body["model"], json("nesyplan-sim"));
      const llm::Request request = request_from_wire(body);
      const json canonical = llm::canonical_request(request, body["model"].get<std::string>());
      QVERIFY2(canonical["messages"] == exchanges[i].request["messages"],
               (where + ": sent " + canonical["messages"].dump().substr(0, 2000) + "\nrecorded " +
                exchanges[i].request["messages"].dump().substr(0, 2000))
                   .c_str());
      QVERIFY2(llm::request_fingerprint(request, body["model"].get<std::string>()) == exchanges[i].fingerprint,
               where.c_str());
    }

    session::SessionLoad load_a = session::load_session(session_a);
    session::SessionLoad load_b = session::load_session(session_b);
    QVERIFY2(load_a.ok(), load_a.error.c_str());
    QVERIFY2(load_b.ok(), load_b.error.c_str());
    session::Session& sa = *load_a.session;
    session::Session& sb = *load_b.session;
    // What differs, differs as it should.
    QCOMPARE(sa.settings.llm_backend, std::string("sim"));
    QCOMPARE(sb.settings.llm_backend, std::string("http"));
    QCOMPARE(sb.settings.llm_base_url, server.base_url());
    QCOMPARE(sb.settings.llm_api_key_env, std::string(kUnsetKeyEnv));
    QCOMPARE(sb.settings.llm_model, sa.settings.llm_model);
    QCOMPARE(sb.settings.llm_seed, sa.settings.llm_seed);
    bool injected = false;
    for (std::size_t i = 0; i < std::min(sa.attempts.size(), sb.attempts.size()); ++i) {
      if (!nesy::session::asks_llm(sa.attempts[i].stage)) continue;
      QVERIFY(sa.attempts[i].simulated);
      QCOMPARE(sa.attempts[i].backend, std::string("sim"));
      QVERIFY(!sb.attempts[i].simulated);
      QCOMPARE(sb.attempts[i].backend, std::string("http"));
      QVERIFY(sb.attempts[i].injected_fault.empty());
      injected = injected || !sa.attempts[i].injected_fault.empty();
    }
    QVERIFY(injected);
    // Everything else is equal: first with the wall-clock times the perceive and plan stages
    // write into their artifacts masked, so that a difference anywhere else is reported on
    // its own; at the end, as they are.
    clear_what_must_differ(sa);
    clear_what_must_differ(sb);
    session::Session masked_a = sa, masked_b = sb;
    mask_wall_clock(masked_a);
    mask_wall_clock(masked_b);
    QVERIFY2(masked_a == masked_b, session_difference(masked_a, masked_b).c_str());

    // The replay backend reads the same cassette without a server, to the same session.
    const std::string session_c = files_.path("C.nesy");
    JsonRun c =
        run_json(seed_args(chosen->seed, {"--json", "--llm", "replay:" + cassette_file, "--session", session_c}));
    QVERIFY2(c.process.exit_code == 0 && c.out.is_object(), describe_process(c.process).c_str());
    QCOMPARE(outline(c.out["attempts"]), outline(a.out["attempts"]));
    session::SessionLoad load_c = session::load_session(session_c);
    QVERIFY2(load_c.ok(), load_c.error.c_str());
    session::Session& sc = *load_c.session;
    QCOMPARE(sc.settings.llm_backend, "replay:" + cassette_file);
    QCOMPARE(sc.settings.llm_model, std::string("nesyplan-sim"));
    for (const session::Attempt& at : sc.attempts)
      if (nesy::session::asks_llm(at.stage)) QCOMPARE(at.backend, std::string("replay"));
    clear_what_must_differ(sc);
    mask_wall_clock(sc);
    QVERIFY2(masked_a == sc, session_difference(masked_a, sc).c_str());

    // And as they are. A wall-clock time in an artifact makes a replayed session differ from
    // its recording whenever the time does (most runs agree to the millisecond, some do not):
    // timing belongs in Attempt::seconds, so the artifacts must carry none.
    for (const session::Attempt& at : sa.attempts) {
      const std::string first_line = at.artifact.substr(0, at.artifact.find('\n'));
      QVERIFY2(at.artifact == masked_a.attempts[static_cast<std::size_t>(at.number - 1)].artifact,
               ("attempt " + std::to_string(at.number) + " (" + std::string(nesy::session::to_string(at.stage)) +
                ")'s artifact holds a wall-clock time, which no replay reproduces: " + first_line)
                   .c_str());
    }
    QVERIFY2(sa == sb, session_difference(sa, sb).c_str());
  }

  // 5. --execute none: the run stops after the dry-run; the goal is judged on the dry-run's world.
  void executeNoneStopsAfterTheDryRun() {
    const std::vector<std::string> stages(kAllStages.begin(), kAllStages.begin() + 8);  // … dry-run
    const std::string session_file = files_.path("dry.nesy");
    JsonRun r = run_json(run_args(
        scene_path("stack"), kStackGoal,
        {"--sim-faults", "none", "--camera", kSmallCamera, "--execute", "none", "--json", "--session", session_file}));
    QVERIFY2(r.process.exit_code == 0 && r.out.is_object(), describe_process(r.process).c_str());
    QCOMPARE(r.out["outcome"], json("success"));
    QCOMPARE(r.out["executed"], json(false));
    QCOMPARE(r.out["goal_reached"], json(true));
    QCOMPARE(r.out["plan"].size(), std::size_t{8});
    QCOMPARE(join(stages_of(r.out["attempts"])), join(stages));

    const session::SessionLoad load = session::load_session(session_file);
    QVERIFY2(load.ok(), load.error.c_str());
    const session::Session& s = *load.session;
    QCOMPARE(join(stages_of(s)), join(stages));
    QVERIFY(s.approvals.empty());
    // Nothing moved: no primitive was executed on the cell.
    for (const session::LogEntry& e : s.log) QVERIFY2(e.kind != "primitive", e.text.c_str());
    QCOMPARE(s.settings.execute, std::string("none"));
    QVERIFY(s.goal_reached);
    verify_goal_placements(s);  // the dry-run's world
    if (QTest::currentTestFailed()) return;
    QCOMPARE(s.outcome, std::string("success"));

    // The text output says which world the goal was judged on.
    const auto text = run_process(run_args(scene_path("stack"), kStackGoal,
                                           {"--sim-faults", "none", "--camera", kSmallCamera, "--execute", "none"}));
    QVERIFY2(text.exit_code == 0, describe_process(text).c_str());
    QVERIFY2(contains(text.out, "outcome: success\n"), text.out.c_str());
    QVERIFY2(contains(text.out, "plan (8 steps):\n  (unstack blue red)\n"), text.out.c_str());
    QVERIFY2(contains(text.out, "goal reached: yes (the dry-run's world)\n"), text.out.c_str());
    QVERIFY2(!contains(text.out, "dispatch") && !contains(text.out, "approve"), text.out.c_str());
  }
};

QTEST_GUILESS_MAIN(TestRunCli)
#include "tst_run_cli.moc"
