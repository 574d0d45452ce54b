// The HTTP backend against a real server on 127.0.0.1 (support/http_test_server.h): what it
// sends, what it makes of each kind of reply, when it retries and when it gives up.
// Back-off is shortened to milliseconds; no test asserts how fast anything is.

#include <QByteArray>
#include <QtTest>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <thread>

#include "llm/http_backend.h"
#include "support/http_test_server.h"
#include "support/llm_test_helpers.h"

using nesy::llm::HttpBackend;
using nesy::llm::HttpSettings;
using nesy::llm::Request;
using nesy::llm::Result;
using nesy::llm::Role;
using nesy::test::CannedResponse;
using nesy::test::HttpTestServer;
using nlohmann::json;

namespace {

constexpr const char* kKeyEnv = "NESY_TEST_LLM_KEY";
constexpr const char* kKey = "sk-test-not-a-real-key-4242";

HttpSettings settings_for(const HttpTestServer& server) {
  return nesy::test::test_http_settings(server, kKeyEnv, 3);
}

Request ask(const std::string& text) {
  Request r;
  r.messages.push_back({Role::User, text, {}});
  r.timeout_seconds = 60;  // a hang guard, far above any expected time
  return r;
}

json sent_body(const HttpTestServer& server, std::size_t index = 0) {
  return json::parse(server.requests().at(index).body);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Bytes no text encoding survives: NUL, high bytes, the PNG signature.
std::string binary_bytes(std::size_t n, unsigned seed) {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  bytes.push_back('\0');
  for (std::size_t i = 0; bytes.size() < n; ++i) bytes.push_back(static_cast<char>((i * 131 + seed * 7) % 256));
  return bytes;
}

}  // namespace

class TestLlmHttp : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    // The servers are on 127.0.0.1: a proxy from the environment must not be asked.
    qputenv("no_proxy", "127.0.0.1,localhost");
    qputenv("NO_PROXY", "127.0.0.1,localhost");
    qputenv(kKeyEnv, kKey);
  }

  void happyPathSendsTheRequestAndReadsTheReply() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("(define (problem p))", "stop"));
    Request request = ask("Write the problem.");
    request.messages.insert(request.messages.begin(), {Role::System, "You write PDDL.", {}});
    request.temperature = 0.25;
    request.max_tokens = 64;
    request.stop = {"END"};
    request.json_mode = true;

    const Result r = HttpBackend(settings_for(server)).complete(request);
    QVERIFY2(r.ok(), r.error.message.c_str());
    QCOMPARE(r.response->text, std::string("(define (problem p))"));
    QCOMPARE(r.response->finish_reason, std::string("stop"));
    QCOMPARE(r.response->usage.prompt_tokens, 11);
    QCOMPARE(r.response->usage.completion_tokens, 7);
    QCOMPARE(r.response->model, std::string("test-model"));
    QCOMPARE(r.response->backend, std::string("http"));
    QVERIFY(!r.response->simulated);
    QVERIFY(r.response->latency_seconds > 0);

    QCOMPARE(server.request_count(), std::size_t{1});
    const auto received = server.requests()[0];
    QCOMPARE(received.method, std::string("POST"));
    QCOMPARE(received.path, std::string("/v1/chat/completions"));
    QCOMPARE(received.header("Authorization").value_or(""), std::string("Bearer ") + kKey);
    QCOMPARE(received.header("Content-Type").value_or(""), std::string("application/json"));
    const json body = sent_body(server);
    QCOMPARE(body["model"], json("test-model"));
    QCOMPARE(body["messages"].size(), std::size_t{2});
    QCOMPARE(body["messages"][0]["role"], json("system"));
    QCOMPARE(body["messages"][0]["content"], json("You write PDDL."));  // text only: plain string content
    QCOMPARE(body["messages"][1]["role"], json("user"));
    QCOMPARE(body["messages"][1]["content"], json("Write the problem."));
    QCOMPARE(body["temperature"].get<double>(), 0.25);
    QCOMPARE(body["max_tokens"], json(64));
    QCOMPARE(body["stop"], json({"END"}));
    QCOMPARE(body["response_format"], json({{"type", "json_object"}}));
  }

  void unsetOptionsAreNotSent() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("ok"));
    QVERIFY(HttpBackend(settings_for(server)).complete(ask("hi")).ok());
    const json body = sent_body(server);
    QVERIFY(!body.contains("stop"));
    QVERIFY(!body.contains("response_format"));
  }

  void imagesAreBase64DataUrlsInContentParts() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("three blocks"));
    const std::string png = binary_bytes(5000, 1);
    const std::string jpeg = binary_bytes(777, 2);
    Request request = ask("What objects are on the table?");
    request.messages[0].images = {{"image/png", png}, {"image/jpeg", jpeg}};
    QVERIFY(HttpBackend(settings_for(server)).complete(request).ok());

    const json content = sent_body(server)["messages"][0]["content"];
    QVERIFY(content.is_array());
    QCOMPARE(content.size(), std::size_t{3});
    QCOMPARE(content[0], json({{"type", "text"}, {"text", "What objects are on the table?"}}));
    const auto decoded = [&](std::size_t part, const std::string& mime) {
      if (content[part]["type"] != "image_url") return std::string("<not an image_url part>");
      const std::string url = content[part]["image_url"]["url"];
      const std::string prefix = "data:" + mime + ";base64,";
      if (url.rfind(prefix, 0) != 0) return std::string("<no " + prefix + " prefix>");
      const auto result = QByteArray::fromBase64Encoding(QByteArray::fromStdString(url.substr(prefix.size())),
                                                         QByteArray::AbortOnBase64DecodingErrors);
      return result ? result.decoded.toStdString() : std::string("<not base64>");
    };
    QVERIFY(decoded(1, "image/png") == png);
    QVERIFY(decoded(2, "image/jpeg") == jpeg);
  }

  void azureStyleKeyHeaderQueryAndExtraHeaders() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("ok"));
    HttpSettings s = settings_for(server);
    s.base_url = "http://127.0.0.1:" + std::to_string(server.port()) + "/openai/deployments/gpt-4o/";
    s.api_key_header = "api-key";
    s.query = {{"api-version", "2024-06-01"}};
    s.extra_headers = {{"X-Trace", "nesy test"}};
    QVERIFY(HttpBackend(s).complete(ask("hi")).ok());

    const auto received = server.requests().at(0);
    QCOMPARE(received.path, std::string("/openai/deployments/gpt-4o/chat/completions"));
    QCOMPARE(received.query_value("api-version").value_or(""), std::string("2024-06-01"));
    QCOMPARE(received.header("api-key").value_or(""), std::string(kKey));
    QVERIFY(!received.header("Authorization"));
    QCOMPARE(received.header("X-Trace").value_or(""), std::string("nesy test"));
  }

  void noKeyInTheEnvironmentSendsNoneAndSaysSoOn401() {
    HttpTestServer server;
    server.push(nesy::test::error_reply(401, "You didn't provide an API key."));
    HttpSettings s = settings_for(server);
    s.api_key_env = "NESY_TEST_LLM_KEY_THAT_IS_NOT_SET";
    const Result r = HttpBackend(s).complete(ask("hi"));
    QVERIFY(!r.ok());
    QVERIFY(!server.requests().at(0).header("Authorization"));
    QVERIFY2(contains(r.error.message, "NESY_TEST_LLM_KEY_THAT_IS_NOT_SET is not set"), r.error.message.c_str());
  }

  void rateLimitedThenSucceeds() {
    HttpTestServer server;
    server.push(nesy::test::error_reply(429, "Rate limit reached"));
    server.push(nesy::test::chat_reply("second time lucky"));
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY2(r.ok(), r.error.message.c_str());
    QCOMPARE(r.response->text, std::string("second time lucky"));
    QCOMPARE(server.request_count(), std::size_t{2});
  }

  void retryAfterIsHonoured() {
    HttpTestServer server;
    CannedResponse limited = nesy::test::error_reply(429, "slow down");
    limited.headers = {{"Retry-After", "1"}};
    server.push(limited);
    server.push(nesy::test::chat_reply("ok"));
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));  // back-off alone: 20 ms at most
    QVERIFY2(r.ok(), r.error.message.c_str());
    const auto received = server.requests();
    QCOMPARE(received.size(), std::size_t{2});
    QVERIFY(received[1].received - received[0].received >= std::chrono::seconds(1));
  }

  void serverErrorsExhaustTheRetries() {
    HttpTestServer server;
    for (int i = 0; i < 4; ++i) server.push(nesy::test::error_reply(500, "The server is overloaded"));
    server.push(nesy::test::chat_reply("too late"));                         // never asked for
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));  // max_retries 3
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kTransportError));
    QCOMPARE(r.error.http_status, 500);
    QCOMPARE(r.error.attempts, 4);
    QCOMPARE(server.request_count(), std::size_t{4});
    QVERIFY2(contains(r.error.message, "HTTP 500"), r.error.message.c_str());
    QVERIFY2(contains(r.error.message, "The server is overloaded"), r.error.message.c_str());
    QVERIFY2(contains(r.error.message, "4 attempts"), r.error.message.c_str());
  }

  void unauthorizedIsNotRetriedAndCarriesTheServersMessage() {
    HttpTestServer server;
    server.push(nesy::test::error_reply(401, "Incorrect API key provided: sk-test***4242."));
    server.push(nesy::test::chat_reply("never"));
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kTransportError));
    QCOMPARE(r.error.http_status, 401);
    QCOMPARE(r.error.attempts, 1);
    QCOMPARE(server.request_count(), std::size_t{1});
    QVERIFY2(contains(r.error.message, "HTTP 401"), r.error.message.c_str());
    QVERIFY2(contains(r.error.message, "Incorrect API key provided"), r.error.message.c_str());
    QVERIFY2(!contains(r.error.message, kKey), r.error.message.c_str());
  }

  void slowServerTimesOut() {
    HttpTestServer server;
    CannedResponse slow = nesy::test::chat_reply("too slow");
    slow.delay_seconds = 20;
    server.push(slow);
    Request request = ask("hi");
    request.timeout_seconds = 0.3;
    const Result r = HttpBackend(settings_for(server)).complete(request);
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kTransportError));
    QCOMPARE(r.error.http_status, 0);
    QVERIFY2(contains(r.error.message, "within 0.3 s"), r.error.message.c_str());
  }

  void connectionRefusedIsRetriedThenReported() {
    HttpSettings s;
    s.base_url = "http://127.0.0.1:" + std::to_string(nesy::test::unused_port()) + "/v1";
    s.api_key_env = kKeyEnv;
    s.max_retries = 2;
    s.backoff_base_seconds = 0.005;
    s.backoff_cap_seconds = 0.02;
    const Result r = HttpBackend(s).complete(ask("hi"));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kTransportError));
    QCOMPARE(r.error.http_status, 0);
    QCOMPARE(r.error.attempts, 3);
    QVERIFY2(contains(r.error.message, "cannot reach http://127.0.0.1:"), r.error.message.c_str());
    QVERIFY2(contains(r.error.message, "3 attempts"), r.error.message.c_str());
  }

  void malformedJsonIsAFormatErrorNotRetried() {
    HttpTestServer server;
    CannedResponse bad;
    bad.body = "<html>this is not json {";
    server.push(bad);
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kFormatError));
    QCOMPARE(r.error.attempts, 1);
    QCOMPARE(server.request_count(), std::size_t{1});
    QVERIFY2(contains(r.error.message, "not valid JSON"), r.error.message.c_str());
  }

  void truncatedJsonIsAFormatError() {
    HttpTestServer server;
    const std::string full = nesy::test::chat_reply_body("a long answer");
    CannedResponse cut;
    cut.body = full.substr(0, full.size() / 2);  // complete as HTTP, cut as JSON
    server.push(cut);
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kFormatError));
    QVERIFY2(contains(r.error.message, "not valid JSON"), r.error.message.c_str());
  }

  void bodyShorterThanItsContentLengthIsATruncatedTransfer() {
    HttpTestServer server;
    for (int i = 0; i < 4; ++i) {
      CannedResponse cut = nesy::test::chat_reply("lost in transit");
      cut.announced_length = cut.body.size() + 1000;  // then the connection drops
      server.push(cut);
    }
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY(!r.ok());
    // A dropped connection: transport, and retried like one.
    QCOMPARE(r.error.code, std::string(nesy::llm::kTransportError));
    QCOMPARE(r.error.attempts, 4);
    QVERIFY2(contains(r.error.message, "truncated"), r.error.message.c_str());
  }

  void missingChoicesIsAFormatError() {
    HttpTestServer server;
    CannedResponse empty;
    empty.body = R"({"id": "chatcmpl-1", "object": "chat.completion", "choices": []})";
    server.push(empty);
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kFormatError));
    QVERIFY2(contains(r.error.message, "no choices"), r.error.message.c_str());
  }

  void hugeBodyHitsTheCap_data() {
    QTest::addColumn<bool>("chunked");
    QTest::newRow("Content-Length") << false;  // refused from the header
    QTest::newRow("chunked") << true;          // refused in the write callback
  }
  void hugeBodyHitsTheCap() {
    QFETCH(bool, chunked);
    HttpTestServer server;
    CannedResponse huge = nesy::test::chat_reply("big");
    huge.padding_bytes = std::size_t{50} << 20;
    huge.chunked = chunked;
    server.push(huge);
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));  // default cap: 8 MiB
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kTransportError));
    QCOMPARE(r.error.attempts, 1);
    QVERIFY2(contains(r.error.message, "exceeded 8388608 bytes"), r.error.message.c_str());
  }

  void invalidUtf8InTheTextIsAFormatError() {
    HttpTestServer server;
    CannedResponse bad;
    // JSON cannot carry invalid UTF-8 by escapes, so the bytes are put in raw, as a broken server would.
    bad.body = nesy::test::chat_reply_body("caf@ au lait");
    bad.body.replace(bad.body.find('@'), 1, "\xC3\x28");  // a lead byte without its continuation
    server.push(bad);
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kFormatError));
    QVERIFY2(contains(r.error.message, "not valid UTF-8"), r.error.message.c_str());
  }

  void finishReasonLengthIsReported() {
    HttpTestServer server;
    server.push(nesy::test::chat_reply("(define (problem p) (:domain blocks", "length"));
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY2(r.ok(), r.error.message.c_str());
    QCOMPARE(r.response->finish_reason, std::string("length"));
    QCOMPARE(r.response->text, std::string("(define (problem p) (:domain blocks"));
  }

  // issue 21 item 11: a count no server can mean printed as "-5 tokens", or past 64 bits as 0.
  void impossibleTokenCountsAreUnknownNotWrong_data() {
    QTest::addColumn<QString>("usage");
    QTest::newRow("negative") << R"({"prompt_tokens": -5, "completion_tokens": 3})";
    QTest::newRow("past 64 bits") << R"({"prompt_tokens": 12, "completion_tokens": 123456789012345678901234567890})";
    QTest::newRow("fractional") << R"({"prompt_tokens": 1.5, "completion_tokens": 3})";
    QTest::newRow("a string") << R"({"prompt_tokens": "12", "completion_tokens": 3})";
    QTest::newRow("reasoning past a billion")
        << R"({"prompt_tokens": 1, "completion_tokens": 3, "completion_tokens_details": {"reasoning_tokens": 2000000000}})";
  }

  void impossibleTokenCountsAreUnknownNotWrong() {
    QFETCH(QString, usage);
    HttpTestServer server;
    CannedResponse reply = nesy::test::chat_reply("ok");
    json body = json::parse(reply.body);
    body["usage"] = json::parse(usage.toStdString());
    reply.body = body.dump();
    server.push(reply);
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY2(r.ok(), r.error.message.c_str());
    QVERIFY(!r.response->usage.reported);
    QCOMPARE(r.response->usage.total(), 0);
    QVERIFY(std::any_of(r.response->notes.begin(), r.response->notes.end(),
                        [](const std::string& n) { return contains(n, "token counts are impossible"); }));
  }

  void hugeResponseHeadersAreNamedNotOutOfMemory() {
    // libcurl refuses headers past 100 KB saying "Out of memory" (issue 21 item 11).
    HttpTestServer server;
    for (int i = 0; i < 4; ++i) {
      CannedResponse reply = nesy::test::chat_reply("ok");
      reply.headers = {{"X-Padding", std::string(200'000, 'a')}};
      server.push(reply);
    }
    const Result r = HttpBackend(settings_for(server)).complete(ask("hi"));
    QVERIFY(!r.ok());
    QVERIFY2(contains(r.error.message, "headers are larger than libcurl accepts"), r.error.message.c_str());
    QVERIFY2(!contains(r.error.message, "Out of memory"), r.error.message.c_str());
  }

  void cancelledFromAnotherThreadWhileWaiting() {
    HttpTestServer server;
    CannedResponse slow = nesy::test::chat_reply("too late");
    slow.delay_seconds = 30;
    server.push(slow);
    std::atomic<bool> cancel{false};
    Request request = ask("hi");
    request.cancel = &cancel;
    std::thread canceller([&] {
      (void)server.wait_for_requests(1);
      cancel = true;
    });
    const Result r = HttpBackend(settings_for(server)).complete(request);
    canceller.join();
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kCancelled));
  }

  void cancelledDuringTheBackOff() {
    HttpTestServer server;
    CannedResponse busy = nesy::test::error_reply(503, "busy");
    busy.headers = {{"Retry-After", "30"}};
    server.push(busy);
    server.push(nesy::test::chat_reply("too late"));
    std::atomic<bool> cancel{false};
    Request request = ask("hi");
    request.cancel = &cancel;
    std::thread canceller([&] {
      (void)server.wait_for_requests(1);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the 503 arrive
      cancel = true;
    });
    const Result r = HttpBackend(settings_for(server)).complete(request);
    canceller.join();
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(nesy::llm::kCancelled));
    QCOMPARE(r.error.attempts, 1);
    QCOMPARE(server.request_count(), std::size_t{1});
  }
};

QTEST_GUILESS_MAIN(TestLlmHttp)
#include "tst_llm_http.moc"
