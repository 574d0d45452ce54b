// The chat-completions wire format and the retry policy as pure functions: the shapes of
// replies real servers send, and the back-off bounds, without a network.

#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "llm/openai_wire.h"
#include "platform/http_error_body.h"
#include "platform/http_retry.h"

using nesy::llm::Result;
using nlohmann::json;
namespace wire = nesy::llm::wire;

class TestLlmWire : public QObject {
  Q_OBJECT

 private slots:
  void serverMessagesInTheirSeveralShapes() {
    const auto message = [](const json& body) { return nesy::platform::server_error_message(body.dump()); };
    QCOMPARE(message({{"error", {{"message", "Incorrect API key"}, {"type", "x"}}}}), std::string("Incorrect API key"));
    QCOMPARE(message({{"error", "model llava not found"}}), std::string("model llava not found"));  // Ollama
    QCOMPARE(message({{"object", "error"}, {"message", "max_tokens too large"}}),
             std::string("max_tokens too large"));  // vLLM
    QCOMPARE(message({{"detail", "Not Found"}}), std::string("Not Found"));
    QCOMPARE(nesy::platform::server_error_message("<html>502 Bad Gateway</html>"), std::string());
    QCOMPARE(message({{"error", {{"message", "line one\n  line two"}}}}), std::string("line one line two"));
    QVERIFY(message({{"error", {{"message", std::string(1000, 'x')}}}}).size() <= 303);  // cut, with "..."
    // Control characters would act on the terminal: ESC [2J clears it, BEL rings.
    QCOMPARE(message({{"error", {{"message", std::string("bad\x1b[2J key\a\x7f")}}}}), std::string("bad?[2J key??"));
  }

  // What a gateway quotes back never carries a credential (issue "Hostile and huge inputs", item 2).
  void credentialsAreBlankedOut() {
    using nesy::platform::without_credentials;
    const std::string key = "sk-test-0123456789";
    QCOMPARE(without_credentials("invalid key sk-test-0123456789 (twice: sk-test-0123456789)", key),
             std::string("invalid key [API key] (twice: [API key])"));
    QCOMPARE(without_credentials(R"(received headers {"Authorization": "Bearer sk-other-999", "x": 1})", key),
             std::string(R"(received headers {"Authorization": "Bearer [API key]", "x": 1})"));
    QCOMPARE(without_credentials("api-key: abcdef, api-version=2024", ""),
             std::string("api-key: [API key], api-version=2024"));
    QCOMPARE(without_credentials("X-Api-Key:'zzz' rejected", ""), std::string("X-Api-Key:'[API key]' rejected"));
    QCOMPARE(without_credentials("authorization: Basic dXNlcjpwYXNz", ""), std::string("authorization: [API key]"));
    QCOMPARE(without_credentials("nothing secret here", key), std::string("nothing secret here"));
    QCOMPARE(without_credentials("short key ab", "ab"), std::string("short key ab"));  // too short to be one
  }

  void contentPartsAndNullContent() {
    const auto reply = [](const json& body) { return wire::parse_chat_reply(body.dump()); };
    const json parts_body = {
        {"choices",
         {{{"message", {{"content", {{{"type", "text"}, {"text", "a"}}, {{"type", "text"}, {"text", "b"}}}}}},
           {"finish_reason", "stop"}}}}};
    const Result parts = reply(parts_body);
    QVERIFY2(parts.ok(), parts.error.message.c_str());
    QCOMPARE(parts.response->text, std::string("ab"));

    const Result filtered =
        reply({{"choices", {{{"message", {{"content", nullptr}}}, {"finish_reason", "content_filter"}}}}});
    QVERIFY(!filtered.ok());
    QCOMPARE(filtered.error.code, std::string(nesy::llm::kFormatError));
    QVERIFY2(filtered.error.message.find("content_filter") != std::string::npos, filtered.error.message.c_str());

    const Result error_in_200 = reply({{"error", {{"message", "context length exceeded"}}}});
    QVERIFY(!error_in_200.ok());
    QVERIFY(error_in_200.error.message.find("context length exceeded") != std::string::npos);

    QVERIFY(!wire::parse_chat_reply("").ok());
    QVERIFY(!wire::parse_chat_reply("[1, 2]").ok());
  }

  void usageMayBeAbsent() {
    const Result r = wire::parse_chat_reply(
        json{{"choices", {{{"message", {{"content", "hi"}}}, {"finish_reason", nullptr}}}}}.dump());
    QVERIFY2(r.ok(), r.error.message.c_str());
    QCOMPARE(r.response->usage.total(), 0);
    QCOMPARE(r.response->finish_reason, std::string());
  }

  void retryableStatuses() {
    for (const long status : {429L, 500L, 502L, 503L, 504L}) QVERIFY(nesy::platform::is_retryable_status(status));
    for (const long status : {200L, 400L, 401L, 403L, 404L, 408L, 422L, 501L})
      QVERIFY(!nesy::platform::is_retryable_status(status));
  }

  void backOffIsExponentialJitteredAndCapped() {
    nesy::platform::RetryBackoff s;
    s.backoff_base_seconds = 1;
    s.backoff_cap_seconds = 30;
    s.retry_after_cap_seconds = 60;
    for (int retry = 1; retry <= 8; ++retry) {
      const double ceiling = std::min(30.0, std::pow(2.0, retry - 1));
      QCOMPARE(nesy::platform::retry_delay_seconds(s, retry, 0.0), ceiling / 2);  // the least jitter
      QCOMPARE(nesy::platform::retry_delay_seconds(s, retry, 1.0), ceiling);      // the most
      const double middle = nesy::platform::retry_delay_seconds(s, retry, 0.5);
      QVERIFY(middle > ceiling / 2 && middle < ceiling);
    }
    QCOMPARE(nesy::platform::retry_delay_seconds(s, 1000, 1.0), 30.0);       // no overflow
    QCOMPARE(nesy::platform::retry_delay_seconds(s, 1, 0.3, 7.0), 7.0);      // Retry-After replaces it
    QCOMPARE(nesy::platform::retry_delay_seconds(s, 1, 0.3, 3600.0), 60.0);  // shortened to the cap
  }
};

QTEST_GUILESS_MAIN(TestLlmWire)
#include "tst_llm_wire.moc"
