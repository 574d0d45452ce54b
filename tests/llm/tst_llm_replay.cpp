// Cassettes: a session recorded through the HTTP backend against a real server on
// 127.0.0.1 replays identically with the server gone; what is not recorded fails with its
// fingerprint; the API key never reaches the file.

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "llm/cassette.h"
#include "llm/fingerprint.h"
#include "llm/http_backend.h"
#include "llm/replay_backend.h"
#include "support/http_test_server.h"
#include "support/llm_test_helpers.h"

using nesy::llm::Backend;
using nesy::llm::Cassette;
using nesy::llm::HttpBackend;
using nesy::llm::HttpSettings;
using nesy::llm::RecordingBackend;
using nesy::llm::ReplayBackend;
using nesy::llm::Request;
using nesy::llm::Response;
using nesy::llm::Result;
using nesy::llm::Role;
using nesy::test::HttpTestServer;

namespace {

constexpr const char* kKeyEnv = "NESY_TEST_LLM_KEY";
constexpr const char* kKey = "sk-test-SECRET-cassette-9917";

HttpSettings settings_for(const HttpTestServer& server) {
  return nesy::test::test_http_settings(server, kKeyEnv);
}

Request ask(const std::string& text, const std::string& purpose = "test") {
  Request r;
  r.messages.push_back({Role::User, text, {}});
  r.purpose = purpose;
  r.timeout_seconds = 60;
  return r;
}

// The requests of a short pipeline session: an image, JSON mode, stop sequences.
std::vector<Request> session_requests() {
  Request describe = ask("What objects are on the table?", "describe");
  describe.messages[0].images = {{"image/png", std::string("\x89PNG\r\n\x1a\n\0\xff scene", 16)}};
  Request formulate = ask("Write the problem for: red on blue.", "formulate");
  formulate.messages.insert(formulate.messages.begin(), {Role::System, "You write PDDL.", {}});
  formulate.json_mode = true;
  Request translate = ask("Translate the plan.", "translate");
  translate.stop = {"```"};
  translate.temperature = 0.7;
  return {describe, formulate, translate};
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A backend answering from a fixed Response: what the recorder stores is what it got.
class FixedBackend final : public Backend {
 public:
  explicit FixedBackend(Response response) : response_(std::move(response)) {}
  Result complete(const Request&) override {
    Result r;
    r.response = response_;
    return r;
  }
  std::string name() const override { return response_.backend; }

 private:
  Response response_;
};

}  // namespace

class TestLlmReplay : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

 private slots:
  void initTestCase() {
    qputenv("no_proxy", "127.0.0.1,localhost");
    qputenv("NO_PROXY", "127.0.0.1,localhost");
    qputenv(kKeyEnv, kKey);
    QVERIFY(dir_.isValid());
  }

  void recordedSessionReplaysIdenticallyWithoutTheServer() {
    const std::string cassette = path("session.cassette.json");
    const std::vector<Request> requests = session_requests();
    std::vector<Response> recorded;
    {
      HttpTestServer server;
      server.push(nesy::test::chat_reply("A red block on a blue block."));
      server.push(nesy::test::chat_reply("{\"problem\": \"(define (problem p))\"}"));
      server.push(nesy::test::chat_reply("pick(\"red\")", "length"));
      std::string error;
      const auto recorder =
          RecordingBackend::open(std::make_shared<HttpBackend>(settings_for(server)), cassette, "test-model", error);
      QVERIFY2(recorder, error.c_str());
      for (const Request& request : requests) {
        const Result r = recorder->complete(request);
        QVERIFY2(r.ok(), r.error.message.c_str());
        QCOMPARE(r.response->backend, std::string("http"));
        recorded.push_back(*r.response);
      }
      QCOMPARE(recorder->recorded(), std::size_t{3});
      QCOMPARE(server.request_count(), std::size_t{3});
    }  // the server is gone

    const auto read = nesy::llm::read_cassette(cassette);
    QVERIFY2(read.cassette, read.error.c_str());
    ReplayBackend replay(*read.cassette, "test-model", cassette);
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const Result r = replay.complete(requests[i]);
      QVERIFY2(r.ok(), r.error.message.c_str());
      QCOMPARE(r.response->text, recorded[i].text);
      QCOMPARE(r.response->finish_reason, recorded[i].finish_reason);
      QCOMPARE(r.response->usage.prompt_tokens, recorded[i].usage.prompt_tokens);
      QCOMPARE(r.response->usage.completion_tokens, recorded[i].usage.completion_tokens);
      QCOMPARE(r.response->model, recorded[i].model);
      QCOMPARE(r.response->backend, std::string("replay"));
      QVERIFY(!r.response->simulated);
    }
    QCOMPARE(replay.complete(requests[2]).response->finish_reason, std::string("length"));
  }

  void unrecordedRequestFailsWithItsFingerprint() {
    Cassette cassette;
    const Request recorded = ask("recorded");
    cassette.exchanges.push_back({nesy::llm::request_fingerprint(recorded, "m"), "test",
                                  nesy::llm::canonical_request(recorded, "m"), Response{}});
    ReplayBackend replay(cassette, "m", "unit.cassette.json");
    QVERIFY(replay.complete(recorded).ok());

    const Request other = ask("never recorded");
    const Result r = replay.complete(other);
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kFormatError));
    QVERIFY2(contains(r.error.message, nesy::llm::request_fingerprint(other, "m")), r.error.message.c_str());
    QVERIFY2(contains(r.error.message, "unit.cassette.json"), r.error.message.c_str());

    // Same prompt, other model: a miss too, and the message says which model was recorded.
    ReplayBackend other_model(cassette, "m2", "unit.cassette.json");
    const Result miss = other_model.complete(recorded);
    QVERIFY(!miss.ok());
    QVERIFY2(contains(miss.error.message, "with model m"), miss.error.message.c_str());
  }

  void theKeyNeverReachesTheCassette() {
    const std::string cassette = path("keyed.cassette.json");
    HttpTestServer server;
    server.push(nesy::test::chat_reply("one"));
    server.push(nesy::test::chat_reply("two"));
    std::string error;
    HttpSettings bearer = settings_for(server);
    HttpSettings azure = settings_for(server);
    azure.api_key_header = "api-key";
    for (const HttpSettings& s : {bearer, azure}) {
      const auto recorder = RecordingBackend::open(std::make_shared<HttpBackend>(s), cassette, s.model, error);
      QVERIFY2(recorder, error.c_str());
      QVERIFY(recorder->complete(ask("hello " + s.api_key_header)).ok());
    }
    // The key was really sent, both ways...
    QCOMPARE(server.requests().at(0).header("Authorization").value_or(""), std::string("Bearer ") + kKey);
    QCOMPARE(server.requests().at(1).header("api-key").value_or(""), std::string(kKey));
    // ...and is nowhere in the file, nor any header.
    const std::string text = file_text(cassette);
    QVERIFY(contains(text, "hello api-key"));  // the file is the one recorded
    QVERIFY(!contains(text, kKey));
    QVERIFY(!contains(text, "SECRET"));
    QVERIFY(!contains(text, "Bearer"));
    QVERIFY(!contains(text, kKeyEnv));
  }

  void fingerprintCoversWhatDecidesTheAnswer() {
    Request base = ask("describe the scene");
    base.messages[0].images = {{"image/png", "PNGDATA"}};
    const std::string fp = nesy::llm::request_fingerprint(base, "m");
    QCOMPARE(fp.size(), std::size_t{64});
    QCOMPARE(nesy::llm::request_fingerprint(base, "m"), fp);

    const auto differs = [&](const char* what, auto change) {
      Request r = base;
      change(r);
      if (nesy::llm::request_fingerprint(r, "m") == fp) QFAIL(what);
    };
    differs("text", [](Request& r) { r.messages[0].text += "!"; });
    differs("role", [](Request& r) { r.messages[0].role = Role::System; });
    differs("image bytes", [](Request& r) { r.messages[0].images[0].bytes[3] ^= 1; });
    differs("image type", [](Request& r) { r.messages[0].images[0].mime_type = "image/jpeg"; });
    differs("temperature", [](Request& r) { r.temperature = 0.5; });
    differs("max_tokens", [](Request& r) { r.max_tokens = 100; });
    differs("stop", [](Request& r) { r.stop = {"END"}; });
    differs("json_mode", [](Request& r) { r.json_mode = true; });
    QVERIFY(nesy::llm::request_fingerprint(base, "m2") != fp);  // the model

    Request same = base;
    same.timeout_seconds = 5;
    const std::atomic<bool> cancel{false};
    same.cancel = &cancel;
    same.purpose = "another label";
    QCOMPARE(nesy::llm::request_fingerprint(same, "m"), fp);
  }

  void fingerprintIsStableAcrossBuilds() {
    // Pinned: cassettes recorded today must replay with tomorrow's build. If the canonical
    // form changes on purpose, bump kFingerprintVersion and update this value.
    Request r = ask("What objects are on the table?");
    r.messages[0].images = {{"image/png", "PNG"}};
    r.temperature = 0.2;
    r.stop = {"END"};
    // The canonical form and its SHA-256 were computed independently (Python's json.dumps
    // with sorted keys and hashlib), not by this code.
    const std::string canonical =
        "{\"fingerprint_version\":1,\"json_mode\":false,\"max_tokens\":2048,\"messages\":[{\"images\":[{\"bytes\":3,"
        "\"mime_type\":\"image/png\",\"sha256\":\"796120837694d3f3f29259cfeb25091698c2a0aa87873658d840b4993ee889b3\"}],"
        "\"role\":\"user\",\"text\":\"What objects are on the table?\"}],\"model\":\"gpt-4o\",\"stop\":[\"END\"],"
        "\"temperature\":0.2}";
    QCOMPARE(QString::fromStdString(nesy::llm::canonical_request(r, "gpt-4o").dump()),
             QString::fromStdString(canonical));
    QCOMPARE(QString::fromStdString(nesy::llm::request_fingerprint(r, "gpt-4o")),
             QString("e331e47fc7984ed216465c8a01b2601ee4db63b2577972ca861188c1e2950bb2"));
  }

  void repeatedRequestReplaysInRecordedOrder() {
    const Request request = ask("formulate");
    Cassette cassette;
    for (const char* text : {"first try", "second try"}) {
      Response response;
      response.text = text;
      cassette.exchanges.push_back({nesy::llm::request_fingerprint(request, "m"), "formulate", {}, response});
    }
    ReplayBackend replay(cassette, "m", "mem");
    QCOMPARE(replay.complete(request).response->text, std::string("first try"));
    QCOMPARE(replay.complete(request).response->text, std::string("second try"));
    QCOMPARE(replay.complete(request).response->text, std::string("second try"));  // the last one again
  }

  void recordingAppendsAndKeepsSimulatedLabels() {
    const std::string cassette = path("append.cassette.json");
    Response simulated;
    simulated.text = "(define (problem p) (:domain blokcs))";
    simulated.backend = "sim";
    simulated.simulated = true;
    simulated.injected_fault = "wrong-domain-name";
    std::string error;
    for (const char* prompt : {"first", "second"}) {
      const auto recorder =
          RecordingBackend::open(std::make_shared<FixedBackend>(simulated), cassette, "sim-model", error);
      QVERIFY2(recorder, error.c_str());
      QCOMPARE(recorder->name(), std::string("sim"));
      QVERIFY(recorder->complete(ask(prompt)).ok());
    }
    const auto read = nesy::llm::read_cassette(cassette);
    QVERIFY2(read.cassette, read.error.c_str());
    QCOMPARE(read.cassette->exchanges.size(), std::size_t{2});
    ReplayBackend replay(*read.cassette, "sim-model", cassette);
    const Result r = replay.complete(ask("second"));
    QVERIFY2(r.ok(), r.error.message.c_str());
    QVERIFY(r.response->simulated);  // a simulated answer stays labelled so after replay
    QCOMPARE(r.response->injected_fault, std::string("wrong-domain-name"));
    // Written by rename: no temporary file is left beside the cassette.
    for (const auto& entry : std::filesystem::directory_iterator(dir_.path().toStdString()))
      QVERIFY2(!contains(entry.path().filename().string(), ".tmp-"), entry.path().c_str());
  }

  void aCountNoServerGivesIsRefused() {
    // Edited to -5, a cassette's usage printed "-5 tokens" (issue 21 item 11).
    const std::string cassette = path("usage.cassette.json");
    Response reply;
    reply.text = "ok";
    reply.usage = {7, 3, 0, true};
    std::string error;
    const auto recorder = RecordingBackend::open(std::make_shared<FixedBackend>(reply), cassette, "m", error);
    QVERIFY2(recorder, error.c_str());
    QVERIFY(recorder->complete(ask("hi")).ok());
    std::string text = file_text(cassette);
    const std::size_t at = text.find("\"prompt_tokens\": 7");
    QVERIFY2(at != std::string::npos, text.c_str());
    text.replace(at, std::string("\"prompt_tokens\": 7").size(), "\"prompt_tokens\": -5");
    std::ofstream(cassette, std::ios::trunc) << text;
    const auto read = nesy::llm::read_cassette(cassette);
    QVERIFY(!read.cassette);
    QVERIFY2(contains(read.error, "\"prompt_tokens\" is -5, not a token count"), read.error.c_str());
  }

  void unreadableCassettesAreRefusedAndKept() {
    const std::string corrupt = path("corrupt.cassette.json");
    std::ofstream(corrupt) << "{\"format\": \"nesyplan-cassette\", \"version\": 1, \"exchanges\": [";
    const auto read = nesy::llm::read_cassette(corrupt);
    QVERIFY(!read.cassette);
    QVERIFY2(contains(read.error, corrupt), read.error.c_str());

    std::string error;
    Response any;
    QVERIFY(!RecordingBackend::open(std::make_shared<FixedBackend>(any), corrupt, "m", error));
    QVERIFY2(contains(error, "not valid JSON"), error.c_str());
    QVERIFY(contains(file_text(corrupt), "\"exchanges\": ["));  // not overwritten

    const std::string wrong_version = path("v99.cassette.json");
    std::ofstream(wrong_version) << R"({"format": "nesyplan-cassette", "version": 99, "exchanges": []})";
    QVERIFY(contains(nesy::llm::read_cassette(wrong_version).error, "version 99"));

    QVERIFY(
        !RecordingBackend::open(std::make_shared<FixedBackend>(any), path("no-such-dir/x.cassette.json"), "m", error));
    QVERIFY2(contains(error, "no-such-dir"), error.c_str());
    QVERIFY(!nesy::llm::read_cassette(path("missing.cassette.json")).cassette);
  }
};

QTEST_GUILESS_MAIN(TestLlmReplay)
#include "tst_llm_replay.moc"
