// Issue 23's bar through the real binary: `nesyplan run` on the stacking demo (the README's
// scene and goal) reaches its goal through a loopback server that behaves as an OpenAI
// reasoning model — first try, with only --llm http, --base-url and --model o3-mini — and
// through an older local server that takes max_tokens only, after one adaptation; and a
// streamed live run recorded with --record replays with --llm replay:FILE to the same
// session. The servers' brain answers each request with the reply the simulator gave to
// the same messages in a fault-free run of the same scene (the pipeline is deterministic
// without faults), so the answers are right and the run can reach the goal.

#include <QtTest>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "llm/cassette.h"
#include "session/session_file.h"
#include "support/cli_test_helpers.h"
#include "support/llm_conformance_server.h"
#include "support/run_process.h"

using nesy::test::cli_path;
using nesy::test::ConformanceOptions;
using nesy::test::LlmConformanceServer;
using nesy::test::ProcessResult;
using nesy::test::Profile;
using nesy::test::run_process;
using nesy::test::ServedRequest;
using nlohmann::json;
namespace session = nesy::session;
namespace llm = nesy::llm;

namespace {

// The README's demonstration.
constexpr const char* kGoal = "stack red at the bottom, green in the middle, blue on top, on the right side";
constexpr const char* kKey = "sk-run-providers-FAKE-3f9d20c1";
// The pipeline's token limit (PipelineSettings::llm_max_tokens) and a reasoning model's
// allowance on top (HttpSettings::reasoning_token_allowance).
constexpr int kPipelineMaxTokens = 2048;
constexpr int kAllowance = 16384;

std::string scene_path() {
  return std::string(NESY_RESOURCE_DIR) + "/scenes/stack.scene.json";
}

std::vector<std::string> run_args(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {cli_path(), "run", "--scene", scene_path(), "--goal", kGoal, "--execute", "sim"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct JsonRun {
  ProcessResult process;
  json out;
};

JsonRun run_json(const std::vector<std::string>& extra) {
  JsonRun r;
  r.process = run_process(run_args(extra));
  r.out = json::parse(r.process.out, nullptr, /*allow_exceptions=*/false);
  return r;
}

// What decides an answer, as both the wire and a cassette hold it: each message's role
// and text (images left out: the same camera and seed give the same frame).
std::string messages_key(const json& messages, bool wire) {
  std::string key;
  for (const json& m : messages) {
    key += m.value("role", "?") + "\n";
    if (!wire) {
      key += m.value("text", "");
    } else if (const json& content = m.at("content"); content.is_string()) {
      key += content.get<std::string>();
    } else {
      for (const json& part : content)
        if (part.value("type", "") == "text") key += part.value("text", "");
    }
    key += "\n\x1f";
  }
  return key;
}

// Answers as the simulator answered the same messages, in the order it did.
class RecordedBrain {
 public:
  explicit RecordedBrain(const llm::Cassette& cassette) {
    for (const llm::Exchange& e : cassette.exchanges)
      replies_[messages_key(e.request.at("messages"), false)].push_back(e.response.text);
  }
  std::optional<std::string> operator()(const json& request) {
    const std::lock_guard lock(mutex_);
    const auto it = replies_.find(messages_key(request.at("messages"), true));
    if (it == replies_.end()) return std::nullopt;
    std::size_t& n = served_[it->first];
    return it->second[std::min(n++, it->second.size() - 1)];
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::vector<std::string>> replies_;
  std::map<std::string, std::size_t> served_;
};

// Session comparison that says which fields differ.
template <typename T>
void differs(std::vector<std::string>& out, const std::string& name, const T& a, const T& b) {
  if (!(a == b)) out.push_back(name);
}

std::string session_difference(const session::Session& a, const session::Session& b) {
  std::vector<std::string> d;
  differs(d, "scene", a.scene, b.scene);
  differs(d, "frame_png", a.frame_png, b.frame_png);
  differs(d, "description", a.description, b.description);
  differs(d, "goal", a.goal, b.goal);
  differs(d, "settings", a.settings, b.settings);
  if (a.attempts.size() != b.attempts.size())
    d.push_back("attempts: " + std::to_string(a.attempts.size()) + " vs " + std::to_string(b.attempts.size()));
  for (std::size_t i = 0; i < std::min(a.attempts.size(), b.attempts.size()); ++i) {
    const session::Attempt &x = a.attempts[i], &y = b.attempts[i];
    std::vector<std::string> f;
    differs(f, "stage", x.stage, y.stage);
    differs(f, "prompt", x.prompt, y.prompt);
    differs(f, "reply", x.reply, y.reply);
    differs(f, "artifact", x.artifact, y.artifact);
    differs(f, "diagnostics", x.diagnostics, y.diagnostics);
    differs(f, "failure", x.failure, y.failure);
    differs(f, "failure_message", x.failure_message, y.failure_message);
    differs(f, "tokens", std::tuple(x.prompt_tokens, x.completion_tokens, x.reasoning_tokens, x.tokens_reported),
            std::tuple(y.prompt_tokens, y.completion_tokens, y.reasoning_tokens, y.tokens_reported));
    differs(f, "reasoning", x.reasoning, y.reasoning);
    differs(f, "streamed", x.streamed, y.streamed);
    differs(f, "first_token_seconds", x.first_token_seconds, y.first_token_seconds);
    differs(f, "model", x.model, y.model);
    differs(f, "backend", x.backend, y.backend);
    differs(f, "times", std::tuple(x.started_at, x.seconds, x.llm_seconds),
            std::tuple(y.started_at, y.seconds, y.llm_seconds));
    if (!f.empty() || !(x == y)) {
      std::string all;
      for (const std::string& s : f) all += (all.empty() ? "" : ", ") + s;
      d.push_back("attempts[" + std::to_string(i) + "] (" + std::string(nesy::session::to_string(x.stage)) +
                  "): " + (all.empty() ? "other fields" : all));
    }
  }
  differs(d, "problem", a.problem, b.problem);
  differs(d, "plan", a.plan, b.plan);
  differs(d, "program", a.program, b.program);
  differs(d, "approvals", a.approvals, b.approvals);
  differs(d, "log", a.log, b.log);
  differs(d, "outcome", a.outcome, b.outcome);
  differs(d, "failure", a.failure, b.failure);
  differs(d, "final_world", a.final_world, b.final_world);
  differs(d, "goal_reached", a.goal_reached, b.goal_reached);
  std::string out;
  for (const std::string& s : d) out += s + "\n";
  return out;
}

// What a replay cannot reproduce: wall-clock times (also those the perceive and plan stages
// write into their artifacts), which backend answered and how it was reached.
void mask_what_must_differ(session::Session& s) {
  static const std::regex seconds(R"(\b[0-9]+\.[0-9]{3} s\b)");
  for (session::Attempt& a : s.attempts) {
    a.started_at = a.seconds = a.llm_seconds = 0;
    a.backend.clear();
    if (a.stage == nesy::session::Stage::Perceive || a.stage == nesy::session::Stage::Plan)
      a.artifact = std::regex_replace(a.artifact, seconds, "#.### s");
  }
  s.settings.llm_backend.clear();
  s.settings.llm_base_url.clear();
  s.settings.llm_api_key_env.clear();
  for (session::LogEntry& e : s.log) e.time = 0;
  for (session::Approval& a : s.approvals) a.at = 0;
}

}  // namespace

class TestRunProviders : public QObject {
  Q_OBJECT

  nesy::test::TempFiles files_;
  std::optional<llm::Cassette> recorded_;  // the simulator's answers, one fault-free run

  // The fault-free simulated run whose answers the servers give, made once for the suite.
  const llm::Cassette& recorded() {
    if (!recorded_) {
      const std::string cassette = files_.path("sim.cassette.json");
      const JsonRun r = run_json({"--llm", "sim", "--sim-faults", "none", "--record", cassette, "--json"});
      if (r.process.exit_code != 0 || !r.out.is_object() || r.out["outcome"] != "success")
        qFatal("the simulated run failed: %s", describe_process(r.process).c_str());
      const llm::CassetteRead read = llm::read_cassette(cassette);
      if (!read.cassette) qFatal("%s", read.error.c_str());
      recorded_ = *read.cassette;
    }
    return *recorded_;
  }

  LlmConformanceServer& with_brain(LlmConformanceServer& server) {
    auto brain = std::make_shared<RecordedBrain>(recorded());
    server.set_brain([brain](const json& request) { return (*brain)(request); });
    return server;
  }

  // The run reached the goal on the simulated cell, every LLM answer from the server.
  static void verify_success(const JsonRun& r, std::size_t llm_attempts) {
    QVERIFY2(r.process.exit_code == 0 && r.out.is_object(), describe_process(r.process).c_str());
    QCOMPARE(r.out["outcome"], json("success"));
    QCOMPARE(r.out["goal_reached"], json(true));
    QCOMPARE(r.out["executed"], json(true));
    QCOMPARE(r.out["simulated_llm"], json(false));
    std::size_t asked = 0;
    for (const json& a : r.out["attempts"]) {
      QVERIFY2(a["failure"].is_null(), a.dump().c_str());
      if (nesy::test::names_llm_stage(a.value("stage", ""))) ++asked;
    }
    QCOMPARE(asked, llm_attempts);
  }

 private slots:
  void initTestCase() {
    // Inherited by the CLI processes: 127.0.0.1 never goes through a proxy, and the key a
    // user would have exported is there (fake; the reasoning server requires it).
    qputenv("no_proxy", "127.0.0.1,localhost");
    qputenv("NO_PROXY", "127.0.0.1,localhost");
    qputenv("OPENAI_API_KEY", kKey);
    QCOMPARE(recorded().exchanges.size(), std::size_t{3});  // describe, formulate, translate
  }

  // (a) A reasoning model's endpoint (refuses max_tokens and a temperature but the default,
  // reports reasoning tokens), with no flag but the model's name: no request refused.
  void aReasoningModelsEndpointFirstTry() {
    ConformanceOptions o;
    o.profile = Profile::OpenAiReasoning;
    o.key = kKey;
    LlmConformanceServer server(o);
    with_brain(server);
    const std::string session_file = files_.path("reasoning.nesy");
    const JsonRun r = run_json(
        {"--llm", "http", "--base-url", server.base_url(), "--model", "o3-mini", "--json", "--session", session_file});
    verify_success(r, 3);
    if (QTest::currentTestFailed()) return;

    QCOMPARE(server.refused_count(), std::size_t{0});
    const std::vector<ServedRequest> requests = server.requests();
    QCOMPARE(requests.size(), std::size_t{3});
    for (const ServedRequest& q : requests) {
      QCOMPARE(q.status, 200);
      QCOMPARE(q.http.path, std::string("/v1/chat/completions"));
      QCOMPARE(q.http.header("authorization").value_or(""), std::string("Bearer ") + kKey);
      QCOMPARE(q.body["model"], json("o3-mini"));
      QCOMPARE(q.body["max_completion_tokens"], json(kPipelineMaxTokens + kAllowance));
      QVERIFY2(!q.body.contains("max_tokens") && !q.body.contains("temperature"), q.http.body.c_str());
      QCOMPARE(q.body["stream"], json(true));
      QVERIFY(q.streamed);
    }
    QCOMPARE(requests[0].images.size(), std::size_t{1});  // describe sends the camera's frame

    // The reasoning tokens reach the attempts, the JSON and the session; the key does not.
    for (const json& a : r.out["attempts"]) {
      if (!nesy::test::names_llm_stage(a.value("stage", ""))) continue;
      QCOMPARE(a["reasoning_tokens"], json(192));
      QVERIFY(a["tokens"].is_number());
      QVERIFY(a.contains("first_token_seconds"));
    }
    const session::SessionLoad load = session::load_session(session_file);
    QVERIFY2(load.ok(), load.error.c_str());
    for (const session::Attempt& a : load.session->attempts) {
      if (!nesy::session::asks_llm(a.stage)) continue;
      QCOMPARE(a.backend, std::string("http"));
      QVERIFY(a.streamed);
      QVERIFY(a.tokens_reported);
      QCOMPARE(a.reasoning_tokens, 192);
      QVERIFY(a.completion_tokens > 192);
    }
    QVERIFY(load.session->goal_reached);
    for (const session::LogEntry& e : load.session->log) QVERIFY2(e.kind != "llm", e.text.c_str());  // nothing adapted
    QVERIFY(!contains(read_text(session_file), kKey));
    QVERIFY(!contains(r.process.out + r.process.err, kKey));
  }

  // (b) An older local server that takes max_tokens only, reached as OpenAI (whose preset
  // sends max_completion_tokens): refused once, adapted, and every later request asks so.
  void aMaxTokensOnlyServerAfterOneAdaptation() {
    ConformanceOptions o;
    o.profile = Profile::LlamaCpp;
    o.vision = true;  // started with --mmproj: describe sends the frame
    LlmConformanceServer server(o);
    with_brain(server);
    const std::string session_file = files_.path("older.nesy");
    const JsonRun r = run_json({"--llm", "http", "--provider", "openai", "--base-url", server.base_url(), "--json",
                                "--session", session_file});
    verify_success(r, 3);
    if (QTest::currentTestFailed()) return;

    const std::vector<ServedRequest> requests = server.requests();
    QCOMPARE(requests.size(), std::size_t{4});  // three answers, one refusal
    QCOMPARE(server.refused_count(), std::size_t{1});
    QCOMPARE(requests[0].status, 400);
    QVERIFY(requests[0].body.contains("max_completion_tokens"));
    QCOMPARE(requests[0].error, std::string("Unrecognized request argument supplied: max_completion_tokens"));
    for (std::size_t i = 1; i < requests.size(); ++i) {
      QCOMPARE(requests[i].status, 200);
      QCOMPARE(requests[i].body["max_tokens"], json(kPipelineMaxTokens));
      QVERIFY(!requests[i].body.contains("max_completion_tokens"));
      QCOMPARE(requests[i].body["temperature"], json(0.0));  // gpt-4o-mini, the default model, takes one
    }
    // The adaptation is said once, in the session's log.
    const session::SessionLoad load = session::load_session(session_file);
    QVERIFY2(load.ok(), load.error.c_str());
    const auto notes =
        std::count_if(load.session->log.begin(), load.session->log.end(), [](const session::LogEntry& e) {
          return e.kind == "llm" && contains(e.text, "'max_completion_tokens': sent 'max_tokens' instead");
        });
    QCOMPARE(notes, 1L);
    QVERIFY(load.session->goal_reached);
  }

  // (c) A streamed live run, recorded, replays to the same session: replies, artifacts,
  // failures, tokens, reasoning, streamed; only times and the backend differ.
  void aStreamedLiveRunReplaysToTheSameSession() {
    ConformanceOptions o;
    o.profile = Profile::OpenAiReasoning;
    o.key = kKey;
    o.pieces = 8;
    LlmConformanceServer server(o);
    with_brain(server);
    const std::string cassette = files_.path("live.cassette.json");
    const std::string live_file = files_.path("live.nesy"), replay_file = files_.path("replay.nesy");
    const JsonRun live = run_json({"--llm", "http", "--base-url", server.base_url(), "--model", "o3-mini", "--record",
                                   cassette, "--json", "--session", live_file});
    verify_success(live, 3);
    if (QTest::currentTestFailed()) return;
    QCOMPARE(server.refused_count(), std::size_t{0});
    server.stop();  // the replay needs no server

    const llm::CassetteRead read = llm::read_cassette(cassette);
    QVERIFY2(read.cassette.has_value(), read.error.c_str());
    QCOMPARE(read.cassette->exchanges.size(), std::size_t{3});
    for (const llm::Exchange& e : read.cassette->exchanges) {
      QVERIFY(e.response.streamed);
      QVERIFY(!e.response.stream.empty());
      QCOMPARE(e.response.usage.reasoning_tokens, 192);
    }
    QVERIFY(!contains(read_text(cassette), kKey));

    const JsonRun replay = run_json({"--llm", "replay:" + cassette, "--json", "--session", replay_file});
    verify_success(replay, 3);
    if (QTest::currentTestFailed()) return;
    QCOMPARE(replay.out["attempts"].size(), live.out["attempts"].size());

    session::SessionLoad load_live = session::load_session(live_file);
    session::SessionLoad load_replay = session::load_session(replay_file);
    QVERIFY2(load_live.ok(), load_live.error.c_str());
    QVERIFY2(load_replay.ok(), load_replay.error.c_str());
    session::Session& a = *load_live.session;
    session::Session& b = *load_replay.session;
    // What differs, differs as it should.
    QCOMPARE(a.settings.llm_backend, std::string("http"));
    QCOMPARE(b.settings.llm_backend, "replay:" + cassette);
    QCOMPARE(b.settings.llm_model, std::string("o3-mini"));  // the cassette's one model
    std::size_t streamed = 0;
    for (std::size_t i = 0; i < a.attempts.size() && i < b.attempts.size(); ++i) {
      if (!nesy::session::asks_llm(a.attempts[i].stage)) continue;
      QCOMPARE(a.attempts[i].backend, std::string("http"));
      QCOMPARE(b.attempts[i].backend, std::string("replay"));
      QVERIFY(a.attempts[i].streamed && b.attempts[i].streamed);
      QCOMPARE(b.attempts[i].reasoning_tokens, 192);
      QVERIFY(!b.attempts[i].reply.empty());
      ++streamed;
    }
    QCOMPARE(streamed, std::size_t{3});
    mask_what_must_differ(a);
    mask_what_must_differ(b);
    QVERIFY2(a == b, session_difference(a, b).c_str());
  }
};

QTEST_GUILESS_MAIN(TestRunProviders)
#include "tst_run_providers.moc"
