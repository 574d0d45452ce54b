// core/session: the session file. Every field survives a save and a load; every way a file
// can be wrong gives one line naming the file and the JSON path, and no session; a
// version 1 file is migrated; a newer one is refused; no API key reaches the file; and a
// save killed at any moment leaves the previous file or the new one, never half of one.

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "session/session_file.h"
#include "support/pddl_test_helpers.h"
#include "world/scene_file.h"

using namespace nesy;
using namespace nesy::session;
using nesy::test::data_path;
using nesy::test::read_file;
using nesy::test::resource_path;

namespace {

world::Scene load_scene(const std::string& name) {
  const world::SceneLoad l = world::load_scene(resource_path("scenes/" + name + ".scene.json"));
  if (!l.ok()) qFatal("%s", l.error.c_str());
  return *l.scene;
}

std::string all_bytes() {
  std::string bytes;
  for (int b = 0; b < 256; ++b) bytes += static_cast<char>(b);
  return bytes;
}

std::string random_bytes(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::string bytes(n, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
  return bytes;
}

// The stack scene's world after execution: the top block of the first tower in the left gripper.
world::World final_world() {
  world::World w = load_scene("stack").world;
  for (world::Block& b : w.blocks) {
    if (w.block_on(b.id) == nullptr) {
      b.on = world::Support::held(w.cell.arms.front().id);
      break;
    }
  }
  if (!world::check_world(w).empty()) qFatal("test final world is inconsistent");
  return w;
}

// Every field of every struct differs from its default somewhere (checked in roundTrip).
Session full_session() {
  Session s;
  s.scene = load_scene("stack");
  s.frame_png = all_bytes();
  s.edited_detections = std::vector<DetectionRecord>{{"red block",
                                                      "red",
                                                      "",
                                                      0.1 + 0.7,
                                                      {1.5, 2, 640.25, 359},
                                                      world::Pose{{-0.4, -0.3, 0.79}, {0, 0, 0.6, 0.8}},
                                                      {0.05, 0.05, 0.05}},
                                                     {"letter \"X\" 블록", "", "X", 1, {0, 0, 1, 1}, std::nullopt, {}}};
  s.description = "Red on t1, blue on red; \"quoted\", a tab\there, a newline\nand UTF-8: 빨간 블록, ünïcödé";
  s.goal = "stack the red block on the blue one";
  s.settings = Settings{"http",
                        "gpt-4o",
                        "https://api.example.com/v1",
                        "OPENAI_API_KEY",
                        "openai",
                        "high",
                        true,
                        std::numeric_limits<std::uint64_t>::max(),
                        7,
                        true,
                        "greedy-ff",
                        "http",
                        "sim"};
  Attempt describe;
  describe.number = 1;
  describe.stage = nesy::session::Stage::Describe;
  describe.round = 2;
  describe.prompt = "Describe the blocks.";
  describe.feedback = "you missed the green block";
  describe.reply = "Red on t1.\nBlue on red.";
  describe.artifact = "Red on t1. Blue on red.";
  describe.diagnostics = {Diagnostic{"warning", "problem.semantic.perception-mismatch", 3, 4, 3, 19,
                                     "'green' is not seen", "did you mean 'red'?"},
                          Diagnostic{"note", "pddl.syntax.unbalanced", 0, 0, 0, 0, "second", ""}};
  describe.failure = "describe.mismatch";
  describe.failure_message = "the description does not match what the camera sees";
  describe.cancelled = true;
  describe.started_at = 0.1 + 0.2;  // not a short decimal: must read back bit for bit
  describe.seconds = 1e-300;
  describe.llm_seconds = 12345.678901234567;
  describe.prompt_tokens = 412;
  describe.completion_tokens = 1'000'000;
  describe.reasoning_tokens = 640;
  describe.tokens_reported = false;
  describe.reasoning = "The red block is on t1; \"blue\" sits on it.";
  describe.streamed = true;
  describe.first_token_seconds = 0.1 + 0.05;
  describe.model = "gpt-4o-2024-08-06";
  describe.backend = "http";
  describe.simulated = true;
  describe.injected_fault = "misspelt-object";
  describe.edited_by_operator = true;
  Attempt formulate;
  formulate.number = 2;
  formulate.stage = nesy::session::Stage::Formulate;
  formulate.artifact = "(define (problem p) (:domain blocksworld))";
  formulate.diagnostics = {Diagnostic{"error", "pddl.syntax.unbalanced", 1, 40, 1, 41, "missing ')'", ""}};
  formulate.failure = "problem.syntax";
  Attempt plan;
  plan.number = 3;
  plan.stage = nesy::session::Stage::Plan;
  plan.artifact = "(unstack blue red)\n; cost = 1 (unit cost)\n";
  plan.seconds = 0.004;
  Attempt dry_run;
  dry_run.number = 4;
  dry_run.stage = nesy::session::Stage::DryRun;
  dry_run.round = 1;
  dry_run.artifact = "12 primitives, 8.5 s";
  s.attempts = {describe, formulate, plan, dry_run};
  s.problem = "(define (problem p) (:domain blocksworld) (:objects red blue - block))";
  s.plan = "(unstack blue red)\n";
  s.program = "rw.pick('left', 'blue')\n";
  s.approvals = {Approval{"operator", 9.75, "sha256:abc", "2 steps, 1 arm, 8.5 s", false},
                 Approval{"cli --execute sim", 11, "sha256:def", "", true}};
  s.log = {LogEntry{10.5, "primitive", "left", "pick blue"}, LogEntry{11.25, "fault", "", "gripper slipped"},
           LogEntry{12, "replan", "", "round 1"}};
  s.outcome = "failure";
  s.failure = "exec.fault";
  s.final_world = final_world();
  s.goal_reached = true;
  return s;
}

// Small enough to edit as text; every list has one element so every path can be damaged.
Session small_session() {
  Session s;
  s.scene = load_scene("stack");
  s.frame_png = "\x89PNG\r\n";
  s.goal = "stack";
  Attempt a;
  a.number = 1;
  a.stage = nesy::session::Stage::Formulate;
  a.prompt_tokens = 12;
  a.diagnostics = {Diagnostic{"error", "pddl.syntax.unbalanced", 1, 2, 1, 3, "missing ')'", ""}};
  s.attempts = {a};
  s.approvals = {Approval{"operator", 1, "h", "s", true}};
  s.log = {LogEntry{2, "note", "", "done"}};
  return s;
}

// A text edit: replace the first occurrence of `from`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) qFatal("edit anchor not found: %s", from.c_str());
  return text.replace(at, from.size(), to);
}

// The text with the value at a JSON Pointer set (or added), through a JSON round trip.
std::string with(const std::string& text, const std::string& pointer, const nlohmann::ordered_json& value) {
  auto doc = nlohmann::ordered_json::parse(text);
  doc[nlohmann::ordered_json::json_pointer(pointer)] = value;
  return doc.dump(2) + "\n";
}

// The text without the member at a JSON Pointer.
std::string without(const std::string& text, const std::string& pointer) {
  auto doc = nlohmann::ordered_json::parse(text);
  const nlohmann::ordered_json::json_pointer p(pointer);
  if (!doc.contains(p)) qFatal("no member %s", pointer.c_str());
  doc[p.parent_pointer()].erase(p.back());
  return doc.dump(2) + "\n";
}

// A session as version 3 could hold it: none of version 4's streaming, reasoning or
// provider fields set.
void without_v4_fields(Session& s) {
  for (Attempt& a : s.attempts) {
    a.reasoning_tokens = 0;
    a.tokens_reported = true;
    a.reasoning.clear();
    a.streamed = false;
    a.first_token_seconds = 0;
  }
  s.settings.llm_provider.clear();
  s.settings.llm_reasoning_effort.clear();
  s.settings.llm_stream = false;
}

// A version 4 text as version 3 wrote it: the version, and without version 4's members.
std::string as_version_3(const std::string& v4) {
  auto doc = nlohmann::ordered_json::parse(v4);
  doc["version"] = 3;
  for (auto& a : doc["attempts"])
    for (const char* key : {"reasoning_tokens", "tokens_reported", "reasoning", "streamed", "first_token_seconds"})
      a.erase(key);
  for (const char* key : {"llm_provider", "llm_reasoning_effort", "llm_stream"}) doc["settings"].erase(key);
  return doc.dump(2) + "\n";
}

std::vector<std::string> folder(const QTemporaryDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path().toStdString()))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool one_line(const std::string& s) {
  return s.find('\n') == std::string::npos && s.find('\r') == std::string::npos;
}

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value)
      : name_(name), had_(qEnvironmentVariableIsSet(name)), old_(qgetenv(name)) {
    qputenv(name, value);
  }
  ~ScopedEnv() {
    if (had_)
      qputenv(name_, old_);
    else
      qunsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  bool had_;
  QByteArray old_;
};

// A child process that is SIGKILLed and reaped exactly once, at the latest when this goes.
class KilledChild {
 public:
  explicit KilledChild(pid_t pid) : pid_(pid) {}
  ~KilledChild() { kill(); }
  KilledChild(const KilledChild&) = delete;
  KilledChild& operator=(const KilledChild&) = delete;
  int kill() {  // the wait status
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status_, 0);
      pid_ = 0;
    }
    return status_;
  }

 private:
  pid_t pid_;
  int status_ = 0;
};

}  // namespace

class TestSession : public QObject {
  Q_OBJECT

 private slots:
  void roundTripKeepsEveryField() {
    const Session s = full_session();
    // The sample covers the model: a field left at its default would round-trip untested.
    const Session d;
#define NESY_SET(obj, def, field) QVERIFY2((obj).field != (def).field, #obj "." #field " is left at its default")
    for (auto f : {&Session::frame_png, &Session::description, &Session::goal, &Session::problem, &Session::plan,
                   &Session::program, &Session::outcome, &Session::failure})
      QVERIFY(s.*f != d.*f);
    NESY_SET(s, d, scene);
    NESY_SET(s, d, settings);
    NESY_SET(s, d, attempts);
    NESY_SET(s, d, approvals);
    NESY_SET(s, d, log);
    NESY_SET(s, d, final_world);
    NESY_SET(s, d, goal_reached);
    NESY_SET(s, d, edited_detections);
    const DetectionRecord& r = s.edited_detections->front();
    const DetectionRecord dr;
    NESY_SET(r, dr, label);
    NESY_SET(r, dr, colour);
    NESY_SET(r, dr, score);
    NESY_SET(r, dr, box);
    NESY_SET(r, dr, box3d_pose);
    NESY_SET(r, dr, box3d_size);
    NESY_SET(s.edited_detections->back(), dr, letter);
    const Settings ds;
    NESY_SET(s.settings, ds, llm_backend);
    NESY_SET(s.settings, ds, llm_model);
    NESY_SET(s.settings, ds, llm_base_url);
    NESY_SET(s.settings, ds, llm_api_key_env);
    NESY_SET(s.settings, ds, llm_provider);
    NESY_SET(s.settings, ds, llm_reasoning_effort);
    NESY_SET(s.settings, ds, llm_stream);
    NESY_SET(s.settings, ds, llm_seed);
    NESY_SET(s.settings, ds, replanning.max_replans);
    NESY_SET(s.settings, ds, replanning.fallback_translator);
    NESY_SET(s.settings, ds, planner);
    NESY_SET(s.settings, ds, detector);
    NESY_SET(s.settings, ds, execute);
    const Attempt& a = s.attempts.front();
    const Attempt da;
    NESY_SET(a, da, number);
    NESY_SET(a, da, stage);
    NESY_SET(a, da, round);
    NESY_SET(a, da, prompt);
    NESY_SET(a, da, feedback);
    NESY_SET(a, da, reply);
    NESY_SET(a, da, artifact);
    NESY_SET(a, da, diagnostics);
    NESY_SET(a, da, failure);
    NESY_SET(a, da, failure_message);
    NESY_SET(a, da, cancelled);
    NESY_SET(a, da, started_at);
    NESY_SET(a, da, seconds);
    NESY_SET(a, da, llm_seconds);
    NESY_SET(a, da, prompt_tokens);
    NESY_SET(a, da, completion_tokens);
    NESY_SET(a, da, reasoning_tokens);
    NESY_SET(a, da, tokens_reported);
    NESY_SET(a, da, reasoning);
    NESY_SET(a, da, streamed);
    NESY_SET(a, da, first_token_seconds);
    NESY_SET(a, da, model);
    NESY_SET(a, da, backend);
    NESY_SET(a, da, simulated);
    NESY_SET(a, da, injected_fault);
    NESY_SET(a, da, edited_by_operator);
    const Diagnostic& g = a.diagnostics.front();
    const Diagnostic dg;
    NESY_SET(g, dg, severity);
    NESY_SET(g, dg, code);
    NESY_SET(g, dg, line);
    NESY_SET(g, dg, column);
    NESY_SET(g, dg, end_line);
    NESY_SET(g, dg, end_column);
    NESY_SET(g, dg, message);
    NESY_SET(g, dg, hint);
    const Approval& p = s.approvals.front();
    const Approval dp;
    NESY_SET(p, dp, by);
    NESY_SET(p, dp, at);
    NESY_SET(p, dp, artifact_hash);
    NESY_SET(p, dp, summary);
    NESY_SET(p, dp, valid);
    const LogEntry& e = s.log.front();
    const LogEntry de;
    NESY_SET(e, de, time);
    NESY_SET(e, de, kind);
    NESY_SET(e, de, arm);
    NESY_SET(e, de, text);
#undef NESY_SET

    const std::string text = write_session(s);
    const SessionLoad l = parse_session(text, "full.nesy");
    QVERIFY2(l.ok(), l.error.c_str());
    QVERIFY(l.error.empty());
    QCOMPARE(l.version_read, 4);
    QVERIFY(!l.migrated);
    QVERIFY(*l.session == s);
    QCOMPARE(l.session->attempts.front().started_at, 0.1 + 0.2);  // bit for bit, not "0.3"
    QCOMPARE(write_session(*l.session), text);                    // writing is deterministic

    // Through a file.
    QTemporaryDir dir;
    const std::string path = dir.filePath("full.nesy").toStdString();
    QCOMPARE(save_session(s, path), std::string());
    QCOMPARE(read_file(path), text);
    const SessionLoad f = load_session(path);
    QVERIFY2(f.ok(), f.error.c_str());
    QVERIFY(*f.session == s);
    QCOMPARE(folder(dir), std::vector<std::string>{"full.nesy"});  // no temporary file left
  }

  void emptySessionRoundTrips() {
    // A session not yet given a scene saves and opens again (its scene is written as null).
    const std::string text = write_session(Session{});
    QVERIFY(text.find("\"scene\": null") != std::string::npos);
    QVERIFY(text.find("\"final_world\": null") != std::string::npos);
    const SessionLoad l = parse_session(text, "new.nesy");
    QVERIFY2(l.ok(), l.error.c_str());
    QVERIFY(*l.session == Session{});
  }

  void writtenLayout() {
    const std::string text = write_session(full_session());
    QVERIFY(text.starts_with("{\n  \"format\": \"nesyplan-session\",\n  \"version\": 4,\n  \"scene\": {\n"));
    QVERIFY(text.ends_with("}\n"));
    const auto doc = nlohmann::ordered_json::parse(text);
    std::vector<std::string> keys;
    for (const auto& [key, value] : doc.items()) keys.push_back(key);
    const std::vector<std::string> expected{
        "format",   "version",  "scene",       "frame_png",   "edited_detections", "description", "goal",
        "settings", "attempts", "problem",     "plan",        "program",           "approvals",   "log",
        "outcome",  "failure",  "final_world", "goal_reached"};
    QCOMPARE(keys, expected);
    QVERIFY(doc["frame_png"].get<std::string>().starts_with("AAECAwQF"));  // bytes 0, 1, 2, 3, 4, 5
    QCOMPARE(doc["scene"]["format"].get<std::string>(), std::string("nesyplan-scene"));
    QCOMPARE(doc["final_world"]["name"].get<std::string>(), std::string("final"));
    QVERIFY(doc["final_world"]["tasks"].empty());
    QCOMPARE(doc["settings"]["llm_seed"].get<std::uint64_t>(), std::numeric_limits<std::uint64_t>::max());
  }

  void errors_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    const std::string base = write_session(small_session());
    const auto row = [](const char* name, const std::string& text, const std::string& expected) {
      QTest::newRow(name) << QString::fromStdString(text) << QString::fromStdString("run.nesy: " + expected);
    };
    row("empty", "", "the file is empty");
    // A number no double holds (issue "Hostile and huge inputs", item 1): located, never an abort.
    const std::string overflow = edited(base, "\"max_replans\": 4", "\"max_replans\": 1e999");
    const std::size_t at = overflow.find("1e999");
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(overflow.begin(), overflow.begin() + at, '\n'));
    const std::size_t column = at - overflow.rfind('\n', at);
    // Values no NeSyPlan writes (issue "Hostile and huge inputs", item 8): located, with what they may be.
    row("unknown stage", with(base, "/attempts/0/stage", "teleport"),
        "/attempts/0/stage: unknown value \"teleport\" (expected one of: perceive, describe, formulate, check, plan, "
        "translate, check-code, dry-run, approve, dispatch)");
    row("unknown outcome", with(base, "/outcome", "exploded"),
        "/outcome: unknown value \"exploded\" (expected one of: \"\", success, failure, cancelled)");
    row("negative tokens", with(base, "/attempts/0/prompt_tokens", -5),
        "/attempts/0/prompt_tokens: expected a count (0 or more), found -5");
    row("negative replans", with(base, "/settings/max_replans", -1),
        "/settings/max_replans: expected a count (0 or more), found -1");
    row("a number past a double", overflow,
        "line " + std::to_string(line) + ", column " + std::to_string(column) + ": the number '1e999' is too large");
    row("only whitespace", " \n\t\n", "the file is empty");
    row("other format", edited(base, "nesyplan-session", "nesyplan-cassette"),
        "not a NeSyPlan session (format 'nesyplan-cassette')");
    row("a scene file", read_file(resource_path("scenes/stack.scene.json")),
        "not a NeSyPlan session (format 'nesyplan-scene')");
    row("no format", without(base, "/format"), "not a NeSyPlan session (no 'format' field)");
    row("not an object", "[1, 2]", "not a NeSyPlan session (a JSON array, not an object)");
    row("format not a string", with(base, "/format", 2), "/format: expected a string, found number");
    row("newer version", with(base, "/version", 5),
        "/version: written by a newer NeSyPlan (version 5); this build reads versions 1 to 4");
    row("version 0", with(base, "/version", 0),
        "/version: version 0 is not a session version; this build reads versions 1 to 4");
    row("version a string", with(base, "/version", "2"), "/version: expected a number, found string");
    row("version a fraction", with(base, "/version", 1.5), "/version: expected a whole number, found 1.5");
    row("no version", without(base, "/version"), "/: missing key 'version'");
    row("tokens a string", with(base, "/attempts/0/prompt_tokens", "12"),
        "/attempts/0/prompt_tokens: expected a number, found string");
    row("boolean a number", with(base, "/goal_reached", 1), "/goal_reached: expected true or false, found number");
    row("text a boolean", with(base, "/goal", false), "/goal: expected a string, found boolean");
    row("negative seed", with(base, "/settings/llm_seed", -1),
        "/settings/llm_seed: expected a whole number from 0 to 18446744073709551615, found -1");
    row("diagnostic line a string", with(base, "/attempts/0/diagnostics/0/line", "1"),
        "/attempts/0/diagnostics/0/line: expected a number, found string");
    row("approval valid null", with(base, "/approvals/0/valid", nullptr),
        "/approvals/0/valid: expected true or false, found null");
    row("log time a string", with(base, "/log/0/time", "2"), "/log/0/time: expected a number, found string");
    row("attempts an object", with(base, "/attempts", nlohmann::ordered_json::object()),
        "/attempts: expected an array, found object");
    row("missing goal", without(base, "/goal"), "/: missing key 'goal'");
    row("missing planner", without(base, "/settings/planner"), "/settings: missing key 'planner'");
    row("missing message", without(base, "/attempts/0/diagnostics/0/message"),
        "/attempts/0/diagnostics/0: missing key 'message'");
    row("a key field", with(base, "/settings/llm_api_key", "sk-x"),
        "/settings/llm_api_key: unknown key 'llm_api_key' (expected one of: llm_backend, llm_model, llm_base_url, "
        "llm_api_key_env, llm_provider, llm_reasoning_effort, llm_stream, llm_seed, max_replans, fallback_translator, "
        "planner, detector, execute)");
    row("v1 tokens in v2", with(base, "/attempts/0/tokens", 3),
        "/attempts/0/tokens: unknown key 'tokens' (expected one of: number, stage, round, prompt, feedback, reply, "
        "artifact, diagnostics, failure, failure_message, cancelled, started_at, seconds, llm_seconds, "
        "prompt_tokens, completion_tokens, reasoning_tokens, tokens_reported, reasoning, streamed, "
        "first_token_seconds, model, backend, simulated, injected_fault, edited_by_operator)");
    row("damaged scene", edited(base, "\"kind\": \"block\"", "\"kind\": \"blok\""),
        "/scene/objects/1/kind: unknown object kind 'blok' (expected 'block' or 'basket')");
    row("scene of another format", edited(base, "\"nesyplan-scene\"", "\"nesyplan-cassette\""),
        "/scene/format: expected \"nesyplan-scene\"");
    row("empty scene", with(base, "/scene", nlohmann::ordered_json::object()), "/scene: missing key 'format'");
    row("scene a number", with(base, "/scene", 5), "/scene: expected a scene object, found number");
    row("damaged final world", with(base, "/final_world", nlohmann::ordered_json::object()),
        "/final_world: missing key 'format'");
    row("final world a string", with(base, "/final_world", "t1"),
        "/final_world: expected a scene object, found string");
    row("bad base64", with(base, "/frame_png", "iVBOR$$w0K"), "/frame_png: not valid base64");
    row("base64 a number", with(base, "/frame_png", 7), "/frame_png: expected a string, found number");
  }

  void errors() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const SessionLoad l = parse_session(text.toStdString(), "run.nesy");
    QVERIFY(!l.ok());
    QVERIFY(!l.session.has_value());
    QVERIFY(!l.migrated);
    QCOMPARE(QString::fromStdString(l.error), expected);
  }

  void notJson() {
    const SessionLoad l = parse_session("{\n  \"format\": nesyplan-session\n}\n", "run.nesy");
    QVERIFY(!l.ok());
    QVERIFY2(l.error.starts_with("run.nesy: not valid JSON: "), l.error.c_str());
    QVERIFY2(l.error.find("line 2, column ") != std::string::npos, l.error.c_str());  // where nlohmann stopped
    // Bytes that are not UTF-8 inside a string are not JSON either.
    const SessionLoad u = parse_session(edited(write_session(small_session()), "\"stack\"", "\"st\xff\""), "run.nesy");
    QVERIFY2(u.error.starts_with("run.nesy: not valid JSON: "), u.error.c_str());
    QVERIFY(one_line(u.error));
  }

  void truncatedAnywhere() {
    // A file cut at any byte (a full disk, a copy interrupted) is refused, never half read.
    const std::string text = write_session(small_session());
    for (std::size_t n = 1; n + 2 < text.size(); ++n) {
      const SessionLoad l = parse_session(std::string_view(text).substr(0, n), "run.nesy");
      if (l.ok() || !l.error.starts_with("run.nesy: not valid JSON: ") || !one_line(l.error))
        QFAIL(qPrintable(QString("cut at %1: %2").arg(n).arg(QString::fromStdString(l.error))));
    }
    const SessionLoad l = parse_session(std::string_view(text).substr(0, text.size() / 2), "run.nesy");
    QVERIFY2(l.error.find("line ") != std::string::npos, l.error.c_str());
    // Cut inside megabytes of base64: the message stays short.
    Session big = small_session();
    big.frame_png = random_bytes(1 << 20, 3);
    const std::string big_text = write_session(big);
    const SessionLoad b = parse_session(std::string_view(big_text).substr(0, big_text.size() / 2), "big.nesy");
    QVERIFY(!b.ok());
    QVERIFY2(b.error.size() < 500, b.error.substr(0, 500).c_str());
    QVERIFY(one_line(b.error));
  }

  void hostileNestingIsRefused() {
    // nlohmann's writer and destructor recurse; a deep file must be refused, not overflow the stack.
    const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
    const SessionLoad l = parse_session(deep, "deep.nesy");
    QCOMPARE(l.error, std::string("deep.nesy: not a NeSyPlan session (nested more than 64 levels deep)"));
    const std::string inside = edited(write_session(small_session()), "\"goal\": \"stack\"",
                                      "\"goal\": " + deep.substr(0, 200'000) + "1" + deep.substr(1'000'000, 200'000));
    QVERIFY(!parse_session(inside, "deep.nesy").ok());
  }

  void migratesVersion1() {
    const std::string path = data_path("session/v1.nesy");
    const SessionLoad l = load_session(path);
    QVERIFY2(l.ok(), l.error.c_str());
    QCOMPARE(l.version_read, 1);
    QVERIFY(l.migrated);
    const Session& s = *l.session;
    // (a) one "tokens" count per attempt → prompt_tokens, completion_tokens 0.
    QCOMPARE(s.attempts.size(), std::size_t{4});
    const std::vector<int> prompt{412, 655, 701, 0};
    for (std::size_t i = 0; i < s.attempts.size(); ++i) {
      QCOMPARE(s.attempts[i].prompt_tokens, prompt[i]);
      QCOMPARE(s.attempts[i].completion_tokens, 0);
    }
    // (b) "approved": true → one valid approval by "operator (migrated)".
    QCOMPARE(s.approvals.size(), std::size_t{1});
    QVERIFY(s.approvals.front() == (Approval{"operator (migrated)", 0, "", "", true}));
    // The rest reads as version 2 would (and version 3: no detection edits).
    QVERIFY(!s.edited_detections.has_value());
    QCOMPARE(s.scene, load_scene("pickplace"));
    QVERIFY(s.frame_png.starts_with("\x89PNG\r\n\x1a\n"));
    QCOMPARE(s.goal, std::string("put the red block in the basket"));
    QCOMPARE(s.attempts[1].diagnostics.front().hint, std::string("did you mean 'basket'?"));
    QCOMPARE(s.attempts[2].feedback.substr(0, 16), std::string("problem.pddl:1:1"));
    QCOMPARE(s.log.size(), std::size_t{2});
    QVERIFY(s.final_world.has_value());
    QCOMPARE(s.final_world->block("red")->on, world::Support::table("basket"));
    QVERIFY(s.goal_reached);

    // Saving writes version 4, which reads back unchanged and unmigrated.
    const std::string text = write_session(s);
    QVERIFY(text.find("\"version\": 4,") != std::string::npos);
    QVERIFY(text.find("\"tokens\"") == std::string::npos);
    QVERIFY(text.find("\"approved\"") == std::string::npos);
    const SessionLoad again = parse_session(text, "v4.nesy");
    QVERIFY2(again.ok(), again.error.c_str());
    QCOMPARE(again.version_read, 4);
    QVERIFY(!again.migrated);
    QVERIFY(*again.session == s);

    // "approved": false → no approval.
    const std::string v1 = read_file(path);
    const SessionLoad unapproved = parse_session(edited(v1, "\"approved\": true", "\"approved\": false"), "v1.nesy");
    QVERIFY2(unapproved.ok(), unapproved.error.c_str());
    QVERIFY(unapproved.session->approvals.empty());

    // A damaged version 1 file names the version 1 field.
    const auto error = [](const std::string& damaged) { return parse_session(damaged, "v1.nesy").error; };
    QCOMPARE(error(without(v1, "/approved")), std::string("v1.nesy: /: missing key 'approved'"));
    QCOMPARE(error(edited(v1, "\"approved\": true", "\"approved\": \"yes\"")),
             std::string("v1.nesy: /approved: expected true or false, found string"));
    QCOMPARE(error(edited(v1, "\"tokens\": 655", "\"tokens\": \"655\"")),
             std::string("v1.nesy: /attempts/1/tokens: expected a number, found string"));
    QCOMPARE(error(without(v1, "/attempts/0/tokens")), std::string("v1.nesy: /attempts/0: missing key 'tokens'"));
    QCOMPARE(error(edited(v1, "\"tokens\": 412", "\"prompt_tokens\": 412")),
             std::string("v1.nesy: /attempts/0: a version 1 attempt has 'tokens', not 'prompt_tokens' and "
                         "'completion_tokens'"));
    QCOMPARE(error(edited(v1, "\"approved\": true", "\"approvals\": []")),
             std::string("v1.nesy: /approvals: a version 1 session has 'approved', not 'approvals'"));
  }

  // v2 → v3: a version 2 file has no detection edits; one that claims some is damaged.
  void migratesVersion2() {
    Session s = full_session();
    s.edited_detections.reset();
    without_v4_fields(s);
    const std::string v3 = as_version_3(write_session(s));
    std::string v2 = without(with(v3, "/version", 2), "/edited_detections");
    const SessionLoad l = parse_session(v2, "v2.nesy");
    QVERIFY2(l.ok(), l.error.c_str());
    QCOMPARE(l.version_read, 2);
    QVERIFY(l.migrated);
    QVERIFY(*l.session == s);
    QCOMPARE(parse_session(v3, "v3.nesy").error, std::string());
    QCOMPARE(parse_session(with(v3, "/version", 2), "v2.nesy").error,
             std::string("v2.nesy: /edited_detections: a version 2 session has no 'edited_detections'"));
    // A version 3 file's detections are checked like every other member.
    QCOMPARE(parse_session(with(write_session(full_session()), "/edited_detections/0/box",
                                nlohmann::ordered_json::array({1, 2, 3})),
                           "d.nesy")
                 .error,
             std::string("d.nesy: /edited_detections/0/box: expected 4 numbers, found 3"));
  }

  // v3 → v4: a version 3 reply came whole, with its usage, and no provider was set.
  void migratesVersion3() {
    Session s = full_session();
    without_v4_fields(s);
    const std::string v4 = write_session(s);
    const SessionLoad l = parse_session(as_version_3(v4), "v3.nesy");
    QVERIFY2(l.ok(), l.error.c_str());
    QCOMPARE(l.version_read, 3);
    QVERIFY(l.migrated);
    QVERIFY(*l.session == s);
    QCOMPARE(parse_session(with(v4, "/version", 3), "v3.nesy").error,
             std::string("v3.nesy: /attempts/0/streamed: a version 3 attempt has no 'streamed'"));
  }

  void newerVersionIsRefused() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("future.nesy").toStdString();
    std::ofstream(path) << with(write_session(full_session()), "/version", 5);
    const SessionLoad l = load_session(path);
    QVERIFY(!l.ok());
    QCOMPARE(l.version_read, 5);
    QCOMPARE(l.error, path + ": /version: written by a newer NeSyPlan (version 5); this build reads versions 1 to 4");
  }

  void loadErrors() {
    QTemporaryDir dir;
    const std::string missing = dir.filePath("missing.nesy").toStdString();
    QCOMPARE(load_session(missing).error, missing + ": cannot open the session file: No such file or directory");
    const std::string folder_path = dir.path().toStdString();
    QCOMPARE(load_session(folder_path).error, folder_path + ": is a folder, not a session file");
  }

  void saveFailuresLeaveNothingBehind() {
    QTemporaryDir dir;
    const std::string root = dir.path().toStdString();
    const Session s = small_session();
    // A folder that does not exist.
    const std::string missing = root + "/missing/run.nesy";
    std::string error = save_session(s, missing);
    QCOMPARE(error, missing + ": cannot create a temporary file: No such file or directory");
    // A parent that is a file.
    std::ofstream(root + "/plain") << "x";
    error = save_session(s, root + "/plain/run.nesy");
    QVERIFY2(error.starts_with(root + "/plain/run.nesy: cannot create a temporary file: "), error.c_str());
    // The target is a folder: refused before anything is written (platform/atomic_write.h).
    QVERIFY(QDir(dir.path()).mkdir("taken.nesy"));
    error = save_session(s, root + "/taken.nesy");
    QCOMPARE(error, root + "/taken.nesy: is a folder, not replaced");
    QCOMPARE(folder(dir), (std::vector<std::string>{"plain", "taken.nesy"}));
    QVERIFY(std::filesystem::is_empty(root + "/taken.nesy"));
    // A folder without write permission (root writes anyway, so only as another user).
    QVERIFY(QDir(dir.path()).mkdir("readonly"));
    const std::string readonly = root + "/readonly";
    QCOMPARE(save_session(s, readonly + "/run.nesy"), std::string());
    const std::string before = read_file(readonly + "/run.nesy");
    QCOMPARE(::chmod(readonly.c_str(), 0555), 0);
    if (::geteuid() != 0) {
      Session changed = s;
      changed.goal = "changed";
      error = save_session(changed, readonly + "/run.nesy");
      QVERIFY2(error.starts_with(readonly + "/run.nesy: cannot create a temporary file: Permission denied"),
               error.c_str());
      QCOMPARE(read_file(readonly + "/run.nesy"), before);
    } else {
      qInfo("running as root: the read-only folder case is not testable");
    }
    ::chmod(readonly.c_str(), 0755);
    QCOMPARE(std::distance(std::filesystem::directory_iterator(readonly), {}), 1L);
    QVERIFY(one_line(error));
  }

  void unloadableSessionIsNotSaved() {
    // A scene that no scene file can hold (a block on nothing that exists) would save a file
    // that never opens again: refused, and the previous file stays.
    QTemporaryDir dir;
    const std::string path = dir.filePath("run.nesy").toStdString();
    const Session good = small_session();
    QCOMPARE(save_session(good, path), std::string());
    Session bad = good;
    bad.scene.world.blocks.front().on = world::Support::table("t9");
    const std::string error = save_session(bad, path);
    QVERIFY2(error.starts_with(path + ": not saved, it would not load back: /scene/objects/"), error.c_str());
    QVERIFY(*load_session(path).session == good);
    QCOMPARE(folder(dir), std::vector<std::string>{"run.nesy"});
  }

  void textJsonCannotHoldIsReplaced() {
    // A reply cut inside a UTF-8 sequence, a timing that is NaN: the session still saves.
    Session s = small_session();
    s.attempts.front().reply = "ok \xff end";
    s.attempts.front().seconds = std::nan("");
    s.log.front().time = std::numeric_limits<double>::infinity();
    const SessionLoad l = parse_session(write_session(s), "odd.nesy");
    QVERIFY2(l.ok(), l.error.c_str());
    QCOMPARE(l.session->attempts.front().reply, std::string("ok \xEF\xBF\xBD end"));  // U+FFFD
    QCOMPARE(l.session->attempts.front().seconds, 0.0);
    QCOMPARE(l.session->log.front().time, 0.0);
  }

  void noApiKeyInTheFile() {
    const char* sentinel = "sk-SENTINEL-5d1c8e0b-never-in-a-file";
    const ScopedEnv env("OPENAI_API_KEY", sentinel);
    Session s = full_session();
    s.settings.llm_backend = "http";
    s.settings.llm_api_key_env = "OPENAI_API_KEY";
    const std::string text = write_session(s);
    QVERIFY(text.find("\"llm_api_key_env\": \"OPENAI_API_KEY\"") != std::string::npos);  // the name, yes
    QVERIFY(text.find(sentinel) == std::string::npos);                                   // the value, never
    QTemporaryDir dir;
    const std::string path = dir.filePath("key.nesy").toStdString();
    QCOMPARE(save_session(s, path), std::string());
    QVERIFY(read_file(path).find(sentinel) == std::string::npos);
  }

  void killedSaveLeavesOldOrNewFile() {
    // A child saves a large session over the same path in a loop and is SIGKILLed at a
    // random moment; the path must hold a complete session every time, one of the two written.
    QTemporaryDir dir;
    const std::string path = dir.filePath("run.nesy").toStdString();
    const std::string temp_prefix = "run.nesy.tmp-";
    Session a = small_session();
    a.goal = "A";
    a.frame_png = random_bytes(3 << 20, 1);
    Session b = a;
    b.goal = "B";
    b.frame_png = random_bytes(3 << 20, 2);
    const std::string text_a = write_session(a);
    const std::string text_b = write_session(b);
    const unsigned seed = std::random_device{}();
    qInfo("seed %u", seed);
    std::mt19937 rng(seed);
    const auto random_us = [&](int from, int to) {
      return std::chrono::microseconds(std::uniform_int_distribution<int>(from, to)(rng));
    };
    const auto temp_file_exists = [&] {
      std::error_code ec;
      for (std::filesystem::directory_iterator it(dir.path().toStdString(), ec), end; !ec && it != end;
           it.increment(ec)) {
        if (it->path().filename().string().starts_with(temp_prefix)) return true;
      }
      return false;
    };
    const auto identity = [&] {  // changes when the file at the path is replaced or written to
      struct stat st {};
      if (::stat(path.c_str(), &st) != 0) return std::string("missing");
      return std::to_string(st.st_ino) + ":" + std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_nsec);
    };
    std::string broken;  // why the path did not hold A or B
    const auto holds_a_or_b = [&](const char* when) {
      const SessionLoad l = load_session(path);
      if (l.ok() && *l.session == a) return 'A';
      if (l.ok() && *l.session == b) return 'B';
      broken = std::string(when) + ": " + (l.ok() ? "the file holds neither session" : l.error);
      return '?';
    };
    const pid_t parent = ::getpid();
    int interrupted = 0;
    std::string outcomes;
    for (int round = 0; round < 12; ++round) {
      QCOMPARE(save_session(a, path), std::string());  // the previous complete version
      const std::string before = identity();
      const pid_t child = ::fork();
      QVERIFY(child >= 0);
      if (child == 0) {
        // Core code only; _exit, so that neither Qt's nor the test's exit handlers run here.
        for (int i = 0; i < 10'000 && ::getppid() == parent; ++i) {
          if (!save_session(i % 2 == 0 ? b : a, path).empty()) ::_exit(2);
        }
        ::_exit(0);
      }
      KilledChild killed(child);  // whatever fails below, the child does not outlive the test
      const auto start = std::chrono::steady_clock::now();
      const auto waited = [&](std::chrono::milliseconds limit) {
        return std::chrono::steady_clock::now() - start > limit;
      };
      switch (round % 4) {
        case 0:  // while a temporary file exists: in the middle of writing it
          while (!temp_file_exists() && !waited(std::chrono::seconds(3))) {
          }
          std::this_thread::sleep_for(random_us(0, 2000));
          break;
        case 1:  // just after the file at the path changed (a non-atomic save: mid-write)
          while (identity() == before && !waited(std::chrono::seconds(3))) {
          }
          std::this_thread::sleep_for(random_us(0, 500));
          break;
        case 2:  // at any moment
          std::this_thread::sleep_for(random_us(1000, 80'000));
          break;
        default:  // reading the path while the child writes: every read sees a whole file
          while (broken.empty() &&
                 !waited(std::chrono::milliseconds(std::uniform_int_distribution<int>(50, 250)(rng)))) {
            std::string bytes;
            std::ifstream in(path, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), {});
            if (bytes != text_a && bytes != text_b)
              broken = "while writing: the path held " + std::to_string(bytes.size()) + " bytes of neither session";
          }
      }
      const int status = killed.kill();
      QVERIFY2(broken.empty(), broken.c_str());
      QVERIFY2(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL, "the child ended before it was killed");
      outcomes += holds_a_or_b("after the kill");
      QVERIFY2(broken.empty(), broken.c_str());
      // A killed save leaves its temporary file (nobody is left to remove it), never at the path.
      bool left_temp = false;
      for (const std::string& name : folder(dir)) {
        if (name == "run.nesy") continue;
        QVERIFY2(name.starts_with(temp_prefix), name.c_str());
        left_temp = true;
        std::filesystem::remove(dir.filePath(QString::fromStdString(name)).toStdString());
      }
      interrupted += left_temp ? 1 : 0;
    }
    qInfo("after each kill the file held: %s; %d kills interrupted a write", outcomes.c_str(), interrupted);
    QVERIFY2(interrupted > 0, "no kill landed in the middle of a write: the test proved nothing");
  }
};

QTEST_APPLESS_MAIN(TestSession)
#include "tst_session.moc"
