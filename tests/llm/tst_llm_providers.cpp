// Every provider row of llm::providers() (docs/llm.md "Providers") against a loopback server
// that behaves as that provider's endpoint (support/llm_conformance_server.h): the backend made
// as a user would make it (provider, base URL, model, the preset's key variable), streamed and
// not, and what the server received (token field, temperature, headers, path, query), the
// reply, usage and reasoning, the notes of an adaptation, and the key nowhere in what comes
// back even when the server echoes it. Then the behaviours across providers: an adaptation
// happens once and is remembered, a broken stream is a transport failure, a refusal is
// llm.refused, images are fitted or refused as each provider needs, STOP ends a stream at
// once, and a streamed exchange replays from its cassette as it was received.

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thread>
#include <vector>

#include "llm/backend_factory.h"
#include "llm/cassette.h"
#include "llm/http_backend.h"
#include "llm/provider.h"
#include "support/llm_conformance_server.h"

namespace llm = nesy::llm;
using nesy::test::ConformanceOptions;
using nesy::test::KeyEcho;
using nesy::test::LlmConformanceServer;
using nesy::test::Profile;
using nesy::test::ServedRequest;
using nesy::test::StreamEnd;
using nlohmann::json;

namespace {

constexpr const char* kKey = "sk-conformance-FAKE-7d41c09e2b";
// For the servers that need no key: the variable a user names when theirs was started with one.
constexpr const char* kLocalKeyEnv = "NESY_TEST_LOCAL_SERVER_KEY";
constexpr const char* kWrongKeyEnv = "NESY_TEST_WRONG_KEY";
constexpr const char* kWrongKey = "sk-conformance-WRONG-55aa01";
constexpr int kMaxTokens = 256;
constexpr int kAllowance = llm::HttpSettings{}.reasoning_token_allowance;
const std::string kAnswer = "Three blocks: red on green, blue on red; the basket is empty.";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const llm::Provider& preset(const char* id) {
  const llm::Provider* p = llm::find_provider(id);
  if (p == nullptr) qFatal("no provider '%s'", id);
  return *p;
}

// The settings a user gives for `provider`: its id, the server's URL, a model; the key
// variable the preset names (as --provider fills it in when --api-key-env is not given).
llm::BackendSpec user_spec(const char* provider, const LlmConformanceServer& server, const std::string& model,
                           bool stream) {
  llm::BackendSpec spec;
  spec.backend = "http";
  spec.http.provider = provider;
  spec.http.base_url = server.base_url();
  spec.http.model = model;
  spec.http.api_key_env = std::string(preset(provider).api_key_env);
  spec.http.stream = stream;
  spec.model_given = true;
  // Milliseconds, so a test that retries does not wait; what they check is the count.
  spec.http.backoff_base_seconds = 0.005;
  spec.http.backoff_cap_seconds = 0.02;
  return spec;
}

std::shared_ptr<llm::Backend> make(const llm::BackendSpec& spec) {
  llm::MadeBackend made = llm::make_backend(spec);
  if (!made.backend) qFatal("make_backend: %s", made.error.c_str());
  return made.backend;
}

llm::Request ask(const std::string& text, double temperature = 0) {
  llm::Request r;
  r.messages.push_back({llm::Role::System, "You describe a robot cell.", {}});
  r.messages.push_back({llm::Role::User, text, {}});
  r.temperature = temperature;
  r.max_tokens = kMaxTokens;
  r.timeout_seconds = 60;  // a hang guard, far above any expected time
  r.purpose = "describe";
  return r;
}

// One call, with what streamed to on_stream.
struct Call {
  llm::Result result;
  std::vector<llm::StreamDelta> pieces;
  [[nodiscard]] std::string streamed_text() const {
    std::string s;
    for (const auto& p : pieces) s += p.text;
    return s;
  }
  [[nodiscard]] std::string streamed_reasoning() const {
    std::string s;
    for (const auto& p : pieces) s += p.reasoning;
    return s;
  }
  [[nodiscard]] std::size_t text_pieces() const {
    return static_cast<std::size_t>(
        std::count_if(pieces.begin(), pieces.end(), [](const llm::StreamDelta& p) { return !p.text.empty(); }));
  }
  [[nodiscard]] const llm::Response& response() const { return *result.response; }
  [[nodiscard]] std::string what() const {
    return result.ok() ? "ok: " + result.response->text : result.error.code + ": " + result.error.message;
  }
};

Call call(llm::Backend& backend, llm::Request request) {
  Call c;
  request.on_stream = [&c](const llm::StreamDelta& piece) { c.pieces.push_back(piece); };
  c.result = backend.complete(request);
  return c;
}

// Everything a call gave back that a person or a file may see.
std::string everything_shown(const Call& c) {
  std::string all = c.result.error.message;
  if (c.result.ok()) {
    const llm::Response& r = *c.result.response;
    all += "\n" + r.text + "\n" + r.reasoning + "\n" + r.model;
    for (const auto& n : r.notes) all += "\n" + n;
    for (const auto& p : r.stream) all += "\n" + p.text + p.reasoning;
  }
  for (const auto& p : c.pieces) all += "\n" + p.text + p.reasoning;
  return all;
}

std::string noisy_png(int width, int height) {
  cv::Mat pixels(height, width, CV_8UC3);
  cv::RNG rng(20261222);
  rng.fill(pixels, cv::RNG::UNIFORM, 0, 256);
  std::vector<uchar> bytes;
  cv::imencode(".png", pixels, bytes, {cv::IMWRITE_PNG_COMPRESSION, 0});  // noise compresses to nothing anyway
  return {bytes.begin(), bytes.end()};
}

cv::Mat decoded(const std::string& bytes) {
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  return cv::imdecode(raw, cv::IMREAD_COLOR);
}

}  // namespace

// What every row checks of one exchange: the reply as the server gave it, and how it came.
#define CHECK_REPLY(c, streamed_)                                            \
  do {                                                                       \
    QVERIFY2((c).result.ok(), (c).what().c_str());                           \
    QCOMPARE((c).response().text, kAnswer);                                  \
    QCOMPARE((c).response().finish_reason, std::string("stop"));             \
    QCOMPARE((c).response().backend, std::string("http"));                   \
    QCOMPARE((c).response().streamed, (streamed_));                          \
    if (streamed_) {                                                         \
      QCOMPARE((c).streamed_text(), kAnswer);                                \
      QCOMPARE((c).text_pieces(), std::size_t{4}); /* the server's deltas */ \
      std::string merged;                                                    \
      for (const auto& p : (c).response().stream) merged += p.text;          \
      QCOMPARE(merged, kAnswer);                                             \
    } else {                                                                 \
      QVERIFY((c).pieces.empty());                                           \
    }                                                                        \
  } while (false)

class TestLlmProviders : public QObject {
  Q_OBJECT

  // The key echoed back by a server, in an error and in a reply: never in what the caller
  // gets (it is "[API key]" there). `spec` names a key variable holding kKey.
  static void key_never_comes_back(ConformanceOptions options, const char* provider, const std::string& model,
                                   const std::string& key_env = "") {
    for (const KeyEcho echo : {KeyEcho::InError, KeyEcho::InReply}) {
      for (const bool stream : {false, true}) {
        options.echo_key = echo;
        LlmConformanceServer server(options);
        server.push_reply(kAnswer);
        llm::BackendSpec spec = user_spec(provider, server, model, stream);
        if (!key_env.empty()) spec.http.api_key_env = key_env;
        const Call c = call(*make(spec), ask("Describe the scene."));
        const std::string where = std::string(provider) + (stream ? " streamed" : " whole") +
                                  (echo == KeyEcho::InError ? ", echoed in an error" : ", echoed in the reply");
        // The server did receive the key, and said it back.
        QVERIFY2(server.request_count() >= 1, where.c_str());
        const ServedRequest sent = server.requests().front();
        QVERIFY2(
            contains(sent.http.header("authorization").value_or("") + sent.http.header("api-key").value_or(""), kKey),
            where.c_str());
        const std::string shown = everything_shown(c);
        QVERIFY2(!contains(shown, kKey), (where + ": " + shown).c_str());
        QVERIFY2(contains(shown, "[API key]"), (where + ": " + shown).c_str());
        if (echo == KeyEcho::InError) {
          QVERIFY2(!c.result.ok(), where.c_str());
          QCOMPARE(c.result.error.code, std::string(llm::kTransportError));
          QCOMPARE(c.result.error.attempts, 1);  // a 401 (Gemini: 400) is an answer, not retried
          QCOMPARE(server.request_count(), std::size_t{1});
        } else {
          QVERIFY2(c.result.ok(), (where + ": " + c.what()).c_str());
          QVERIFY(contains(c.response().text, kAnswer));
        }
      }
    }
  }

 private slots:
  void initTestCase() {
    // The servers are on 127.0.0.1: a proxy from the environment must not be asked.
    qputenv("no_proxy", "127.0.0.1,localhost");
    qputenv("NO_PROXY", "127.0.0.1,localhost");
    for (const llm::Provider& p : llm::providers())
      if (!p.api_key_env.empty()) qputenv(std::string(p.api_key_env).c_str(), kKey);
    qputenv(kLocalKeyEnv, kKey);
    qputenv(kWrongKeyEnv, kWrongKey);
  }

  // The rows tested below are the rows there are.
  void everyProviderRowHasATest() {
    std::vector<std::string> ids;
    for (const llm::Provider& p : llm::providers()) ids.emplace_back(p.id);
    const std::vector<std::string> tested = {"openai", "azure",  "openrouter", "vllm",  "llamacpp",
                                             "ollama", "gemini", "anthropic",  "custom"};
    QCOMPARE(ids, tested);
    for (const std::string& id : tested) {
      const QByteArray slot = QByteArray::fromStdString(id) + "()";
      QVERIFY2(metaObject()->indexOfSlot(slot.constData()) >= 0, id.c_str());
    }
  }

  void openai_data() {
    QTest::addColumn<bool>("stream");
    QTest::newRow("whole") << false;
    QTest::newRow("streamed") << true;
  }

  // OpenAI: a reasoning model's name gets max_completion_tokens (with the reasoning
  // allowance) and no temperature on the first try; a chat model gets its temperature.
  void openai() {
    QFETCH(bool, stream);
    for (const std::string model : {"o3-mini", "gpt-5-mini", "o4-mini-2025-04-16"}) {
      ConformanceOptions o;
      o.profile = Profile::OpenAiReasoning;
      o.key = kKey;
      o.reply_model = model + "-2025-01-31";
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("openai", server, model, stream)), ask("Describe the scene."));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.refused_count(), std::size_t{0});  // the first try was right
      QCOMPARE(server.request_count(), std::size_t{1});
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.http.path, std::string("/v1/chat/completions"));
      QCOMPARE(r.http.header("authorization").value_or(""), std::string("Bearer ") + kKey);
      QCOMPARE(r.body["model"], json(model));
      QCOMPARE(r.body["max_completion_tokens"], json(kMaxTokens + kAllowance));
      QVERIFY2(!r.body.contains("max_tokens"), r.http.body.c_str());
      QVERIFY2(!r.body.contains("temperature"), r.http.body.c_str());
      QVERIFY2(!r.body.contains("reasoning_effort"), r.http.body.c_str());
      QCOMPARE(r.body.value("stream", false), stream);
      if (stream) QCOMPARE(r.body["stream_options"], json({{"include_usage", true}}));
      QCOMPARE(c.response().model, model + "-2025-01-31");
      // Usage with the reasoning tokens, streamed or not (then from the last chunk).
      const llm::Usage& u = c.response().usage;
      QVERIFY(u.reported);
      QCOMPARE(u.reasoning_tokens, 192);
      QCOMPARE(u.completion_tokens, static_cast<int>((kAnswer.size() + 3) / 4) + 192);
      QVERIFY(u.prompt_tokens > 0);
      QVERIFY(c.response().reasoning.empty());
      QVERIFY(c.response().notes.empty());
    }

    // A chat model: the temperature asked for, the preset's max_completion_tokens, no allowance.
    {
      ConformanceOptions o;
      o.profile = Profile::OpenAiChat;
      o.key = kKey;
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      llm::BackendSpec spec = user_spec("openai", server, "gpt-4o-mini", stream);
      spec.http.image_detail = "auto";
      const Call c = call(*make(spec), ask("Describe the scene.", 0.2));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.body["temperature"].get<double>(), 0.2);
      QCOMPARE(r.body["max_completion_tokens"], json(kMaxTokens));
      QVERIFY(!r.body.contains("max_tokens"));
      QCOMPARE(c.response().usage.reasoning_tokens, 0);
      QVERIFY(c.response().usage.reported);
      QCOMPARE(server.refused_count(), std::size_t{0});
    }

    // reasoning_effort set for a chat model that has none: refused once, left out, noted.
    {
      ConformanceOptions o;
      o.profile = Profile::OpenAiChat;
      o.key = kKey;
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      llm::BackendSpec spec = user_spec("openai", server, "gpt-4o-mini", stream);
      spec.http.reasoning_effort = "low";
      const Call c = call(*make(spec), ask("Describe the scene."));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.request_count(), std::size_t{2});
      QCOMPARE(server.requests()[0].body["reasoning_effort"], json("low"));
      QVERIFY(!server.requests()[1].body.contains("reasoning_effort"));
      QCOMPARE(c.response().notes.size(), std::size_t{1});
      QVERIFY2(contains(c.response().notes[0], "'reasoning_effort'"), c.response().notes[0].c_str());
    }

    if (!stream) {
      ConformanceOptions o;
      o.profile = Profile::OpenAiReasoning;
      key_never_comes_back(o, "openai", "o3-mini");
    }
  }

  void azure_data() { openai_data(); }

  // Azure: the deployment URL, api-version in the query, the key in api-key; streams open
  // with a chunk of no choices (prompt filter results).
  void azure() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::Azure;
    o.key = kKey;
    o.deployment = "gpt4o-prod";
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      QVERIFY(contains(server.base_url(), "/openai/deployments/gpt4o-prod"));
      const Call c = call(*make(user_spec("azure", server, "gpt-4o", stream)), ask("Describe the scene.", 0.3));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.refused_count(), std::size_t{0});
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.http.path, std::string("/openai/deployments/gpt4o-prod/chat/completions"));
      QCOMPARE(r.http.query_value("api-version").value_or(""), std::string("2024-10-21"));  // the preset's
      QCOMPARE(r.http.header("api-key").value_or(""), std::string(kKey));
      QVERIFY(!r.http.header("authorization").has_value());
      QCOMPARE(r.body["max_completion_tokens"], json(kMaxTokens));
      QCOMPARE(r.body["temperature"].get<double>(), 0.3);
      QCOMPARE(c.response().model, std::string("gpt-4o-2024-08-06"));  // the deployment's model
      QVERIFY(c.response().usage.reported);
      QCOMPARE(c.response().usage.reasoning_tokens, 0);
      QVERIFY(c.response().notes.empty());
    }

    // The profile's rules are real: without api-version 404, with the key as a Bearer 401.
    {
      LlmConformanceServer server(o);
      llm::HttpSettings s = user_spec("azure", server, "gpt-4o", stream).http;
      s.api_key_header = "api-key";  // as the preset would, but no api-version
      const Call no_version = call(*std::make_shared<llm::HttpBackend>(s), ask("hi"));
      QCOMPARE(no_version.result.error.code, std::string(llm::kTransportError));
      QCOMPARE(no_version.result.error.http_status, 404);
      QVERIFY2(contains(no_version.result.error.message, "Resource not found"), no_version.what().c_str());
      s.api_key_header = "Authorization";
      s.query = {{"api-version", "2024-10-21"}};
      const Call bearer = call(*std::make_shared<llm::HttpBackend>(s), ask("hi"));
      QCOMPARE(bearer.result.error.http_status, 401);
      QVERIFY2(contains(bearer.result.error.message, "Access denied"), bearer.what().c_str());
      QVERIFY(!contains(everything_shown(bearer), kKey));
    }

    // An api-version from before max_completion_tokens (docs/llm.md's 2024-06-01): refused
    // once, then max_tokens, remembered for the next request.
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      server.push_reply(kAnswer);
      llm::BackendSpec spec = user_spec("azure", server, "gpt-4o", stream);
      spec.http.query = {{"api-version", "2024-06-01"}};
      const auto backend = make(spec);
      const Call first = call(*backend, ask("Describe the scene."));
      CHECK_REPLY(first, stream);
      QCOMPARE(server.request_count(), std::size_t{2});
      QCOMPARE(server.requests()[0].status, 400);
      QCOMPARE(server.requests()[0].http.query_value("api-version").value_or(""), std::string("2024-06-01"));
      QCOMPARE(server.requests()[1].body["max_tokens"], json(kMaxTokens));
      QCOMPARE(first.response().notes.size(), std::size_t{1});
      QVERIFY2(contains(first.response().notes[0], "'max_completion_tokens': sent 'max_tokens' instead"),
               first.response().notes[0].c_str());
      const Call second = call(*backend, ask("Describe the scene again."));
      CHECK_REPLY(second, stream);
      QCOMPARE(server.request_count(), std::size_t{3});
      QCOMPARE(server.refused_count(), std::size_t{1});
      QVERIFY(second.response().notes.empty());
    }

    if (!stream) key_never_comes_back(o, "azure", "gpt-4o");
  }

  void openrouter_data() { openai_data(); }

  // OpenRouter: vendor/model names, processing comments before the data, `reasoning` beside
  // the answer, usage always in the last chunk.
  void openrouter() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::OpenRouter;
    o.key = kKey;
    o.reasoning = "The operator wants the scene; three blocks are visible.";
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c =
          call(*make(user_spec("openrouter", server, "deepseek/deepseek-r1", stream)), ask("Describe the scene.", 0.5));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.http.path, std::string("/api/v1/chat/completions"));
      QCOMPARE(r.http.header("authorization").value_or(""), std::string("Bearer ") + kKey);
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens));
      QVERIFY(!r.body.contains("max_completion_tokens"));
      QCOMPARE(r.body["temperature"].get<double>(), 0.5);
      // The reasoning is kept apart from the answer.
      QCOMPARE(c.response().reasoning, o.reasoning);
      QVERIFY(!contains(c.response().text, "operator wants"));
      if (stream) QCOMPARE(c.streamed_reasoning(), o.reasoning);
      QVERIFY(c.response().usage.reported);
      QCOMPARE(c.response().usage.reasoning_tokens, static_cast<int>((o.reasoning.size() + 3) / 4));
      QVERIFY(c.response().notes.empty());
      QCOMPARE(server.refused_count(), std::size_t{0});
    }
    // An OpenAI reasoning model behind the router: no temperature, max_tokens with the allowance.
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("openrouter", server, "openai/o3-mini", stream)), ask("Describe."));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QVERIFY(!r.body.contains("temperature"));
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens + kAllowance));
      QCOMPARE(server.refused_count(), std::size_t{0});
    }
    // A model named without its vendor is not one it knows: said, not retried.
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("openrouter", server, "gpt-4o", stream)), ask("Describe."));
      QCOMPARE(c.result.error.code, std::string(llm::kTransportError));
      QVERIFY2(contains(c.result.error.message, "gpt-4o is not a valid model ID"), c.what().c_str());
      QCOMPARE(server.request_count(), std::size_t{1});
    }
    if (!stream) key_never_comes_back(o, "openrouter", "anthropic/claude-sonnet-4");
  }

  void vllm_data() { openai_data(); }

  // vLLM: reasoning_content beside the answer, usage in streams when asked, a 404 for a model
  // it does not serve; no key unless started with --api-key.
  void vllm() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::Vllm;
    o.models = {"deepseek-ai/DeepSeek-R1-Distill-Qwen-7B", "o4-mini"};
    o.reasoning = "Looking at the image: red, green and blue blocks.";
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("vllm", server, "deepseek-ai/DeepSeek-R1-Distill-Qwen-7B", stream)),
                          ask("Describe the scene."));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.http.path, std::string("/v1/chat/completions"));
      QVERIFY(!r.http.header("authorization").has_value());  // the preset names no key
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens));
      QCOMPARE(r.body["temperature"].get<double>(), 0.0);
      QCOMPARE(c.response().reasoning, o.reasoning);
      QVERIFY(!contains(c.response().text, "Looking at the image"));
      if (stream) {
        QCOMPARE(c.streamed_reasoning(), o.reasoning);
        QCOMPARE(r.body["stream_options"], json({{"include_usage", true}}));
      }
      QVERIFY(c.response().usage.reported);
      QVERIFY(c.response().usage.completion_tokens > 0);
      QVERIFY(c.response().notes.empty());
    }
    // Lenient about fields: max_completion_tokens (a custom preset for an o-series name) is taken.
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("custom", server, "o4-mini", stream)), ask("Describe."));
      CHECK_REPLY(c, stream);
      QVERIFY(server.requests()[0].body.contains("max_completion_tokens"));
      QCOMPARE(server.refused_count(), std::size_t{0});
    }
    // A model it does not serve: 404 with vLLM's words, not retried.
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("vllm", server, "Qwen/Qwen2-VL-7B-Instruct", stream)), ask("Describe."));
      QCOMPARE(c.result.error.code, std::string(llm::kTransportError));
      QCOMPARE(c.result.error.http_status, 404);
      QVERIFY2(contains(c.result.error.message, "The model `Qwen/Qwen2-VL-7B-Instruct` does not exist."),
               c.what().c_str());
      QCOMPARE(c.result.error.attempts, 1);
    }
    if (!stream) {
      o.key = kKey;  // `vllm serve --api-key`: the user names the variable
      key_never_comes_back(o, "vllm", "o4-mini", kLocalKeyEnv);
    }
  }

  void llamacpp_data() { openai_data(); }

  // llama.cpp's server (an older one): max_tokens only, usage on the finishing chunk.
  void llamacpp() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::LlamaCpp;
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("llamacpp", server, "local", stream)), ask("Describe the scene."));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.refused_count(), std::size_t{0});  // the preset asks as it takes
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens));
      QVERIFY(!r.body.contains("max_completion_tokens"));
      QCOMPARE(r.body["temperature"].get<double>(), 0.0);
      QVERIFY(!r.http.header("authorization").has_value());
      QVERIFY(c.response().usage.reported);
      QVERIFY(c.response().usage.prompt_tokens > 0);
      QVERIFY(c.response().notes.empty());
    }
    // Its refusal of max_completion_tokens is real: a custom preset with an o-series name
    // is refused once and adapts.
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("custom", server, "gpt-5-nano", stream)), ask("Describe."));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.refused_count(), std::size_t{1});
      QCOMPARE(server.requests()[0].error,
               std::string("Unrecognized request argument supplied: max_completion_tokens"));
      QCOMPARE(server.requests()[1].body["max_tokens"], json(kMaxTokens + kAllowance));
      QCOMPARE(c.response().notes.size(), std::size_t{1});
      QVERIFY2(contains(c.response().notes[0], "Unrecognized request argument supplied"),
               c.response().notes[0].c_str());
    }
    if (!stream) {
      o.key = kKey;  // `llama-server --api-key`
      key_never_comes_back(o, "llamacpp", "local", kLocalKeyEnv);
    }
  }

  void ollama_data() { openai_data(); }

  // Ollama's /v1: no key; a stream ends without usage even when asked for it: unknown, not 0.
  void ollama() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::Ollama;
    o.models = {"llava"};
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("ollama", server, "llava", stream)), ask("Describe the scene."));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QVERIFY(!r.http.header("authorization").has_value());
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens));
      QCOMPARE(r.body["temperature"].get<double>(), 0.0);
      QVERIFY(c.response().notes.empty());
      const llm::Usage& u = c.response().usage;
      if (stream) {
        QCOMPARE(r.body["stream_options"], json({{"include_usage", true}}));  // asked, and not given
        QVERIFY(!u.reported);
        QCOMPARE(u.prompt_tokens, 0);
        QCOMPARE(u.completion_tokens, 0);
      } else {
        QVERIFY(u.reported);
        QVERIFY(u.completion_tokens > 0);
      }
    }
    {
      LlmConformanceServer server(o);
      const Call c = call(*make(user_spec("ollama", server, "llama3", stream)), ask("Describe."));
      QCOMPARE(c.result.error.http_status, 404);
      QVERIFY2(contains(c.result.error.message, "model \"llama3\" not found, try pulling it first"), c.what().c_str());
    }
    if (!stream) key_never_comes_back(o, "ollama", "llava", kLocalKeyEnv);
  }

  void gemini_data() { openai_data(); }

  // Gemini's OpenAI-compatible endpoint: /v1beta/openai, errors as a JSON list.
  void gemini() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::Gemini;
    o.key = kKey;
    o.models = {"gemini-2.5-flash", "gemini-1.5-flash"};
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("gemini", server, "gemini-2.5-flash", stream)), ask("Describe the scene."));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.http.path, std::string("/v1beta/openai/chat/completions"));
      QCOMPARE(r.http.header("authorization").value_or(""), std::string("Bearer ") + kKey);
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens));
      QCOMPARE(r.body["temperature"].get<double>(), 0.0);
      QVERIFY(c.response().usage.reported);  // on the finishing chunk when streamed
      QVERIFY(c.response().usage.completion_tokens > 0);
      QVERIFY(c.response().notes.empty());
    }
    // A wrong key is a 400 in a list: read, not retried, the key not repeated.
    {
      LlmConformanceServer server(o);
      llm::BackendSpec spec = user_spec("gemini", server, "gemini-2.5-flash", stream);
      spec.http.api_key_env = kWrongKeyEnv;
      const Call c = call(*make(spec), ask("Describe."));
      QCOMPARE(c.result.error.code, std::string(llm::kTransportError));
      QCOMPARE(c.result.error.http_status, 400);
      QVERIFY2(contains(c.result.error.message, ": API key not valid. Please pass a valid API key."), c.what().c_str());
      QCOMPARE(c.result.error.attempts, 1);
      QVERIFY(!contains(everything_shown(c), kWrongKey));
    }
    // A list error naming a field it does not know is adapted to, as OpenAI's are.
    {
      ConformanceOptions old = o;
      old.unknown_fields = {"reasoning_effort"};
      LlmConformanceServer server(old);
      server.push_reply(kAnswer);
      llm::BackendSpec spec = user_spec("gemini", server, "gemini-1.5-flash", stream);
      spec.http.reasoning_effort = "low";
      const Call c = call(*make(spec), ask("Describe."));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.request_count(), std::size_t{2});
      QVERIFY(!server.requests()[1].body.contains("reasoning_effort"));
      QCOMPARE(c.response().notes.size(), std::size_t{1});
      QVERIFY2(contains(c.response().notes[0], "Unknown name \"reasoning_effort\""), c.response().notes[0].c_str());
    }
    {
      LlmConformanceServer server(o);
      const Call c = call(*make(user_spec("gemini", server, "gemini-9-ultra", stream)), ask("Describe."));
      QCOMPARE(c.result.error.http_status, 404);
      QVERIFY2(contains(c.result.error.message, "models/gemini-9-ultra is not found"), c.what().c_str());
    }
    if (!stream) key_never_comes_back(o, "gemini", "gemini-2.5-flash");
  }

  void anthropic_data() { openai_data(); }

  // Anthropic's OpenAI-compatible endpoint: Bearer key, max_tokens, temperature 0..1.
  void anthropic() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::Anthropic;
    o.key = kKey;
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c =
          call(*make(user_spec("anthropic", server, "claude-sonnet-4-5", stream)), ask("Describe the scene.", 0.7));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.http.path, std::string("/v1/chat/completions"));
      QCOMPARE(r.http.header("authorization").value_or(""), std::string("Bearer ") + kKey);
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens));
      QCOMPARE(r.body["temperature"].get<double>(), 0.7);
      QVERIFY(c.response().usage.reported);
      QCOMPARE(server.refused_count(), std::size_t{0});
      QVERIFY(c.response().notes.empty());
    }
    // A temperature past its range is refused; the request is sent again without it, once.
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      server.push_reply(kAnswer);
      const auto backend = make(user_spec("anthropic", server, "claude-sonnet-4-5", stream));
      const Call c = call(*backend, ask("Describe the scene.", 1.5));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.request_count(), std::size_t{2});
      QCOMPARE(server.requests()[0].error, std::string("temperature: range: 0..1"));
      QVERIFY(!server.requests()[1].body.contains("temperature"));
      QCOMPARE(c.response().notes.size(), std::size_t{1});
      QVERIFY2(contains(c.response().notes[0], "'temperature'"), c.response().notes[0].c_str());
      const Call again = call(*backend, ask("Describe the scene again.", 1.5));
      CHECK_REPLY(again, stream);
      QCOMPARE(server.request_count(), std::size_t{3});
      QCOMPARE(server.refused_count(), std::size_t{1});
    }
    if (!stream) key_never_comes_back(o, "anthropic", "claude-sonnet-4-5");
  }

  void custom_data() { openai_data(); }

  // Custom (any other server, the preset of a URL it does not know): the token field by the
  // model's name, the default key variable, then whatever the server refuses is adapted to.
  void custom() {
    QFETCH(bool, stream);
    {
      ConformanceOptions o;
      o.profile = Profile::Vllm;
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      llm::BackendSpec spec = user_spec("custom", server, "Qwen/Qwen2.5-7B-Instruct", stream);
      spec.http.provider.clear();  // no --provider: the URL's (127.0.0.1 is custom's)
      spec.http.api_key_env = llm::HttpSettings{}.api_key_env;
      QCOMPARE(std::string(llm::provider_for_url(spec.http.base_url).id), std::string("custom"));
      const Call c = call(*make(spec), ask("Describe the scene.", 0.1));
      CHECK_REPLY(c, stream);
      const ServedRequest r = server.requests()[0];
      QCOMPARE(r.body["max_tokens"], json(kMaxTokens));
      QCOMPARE(r.body["temperature"].get<double>(), 0.1);
      QCOMPARE(r.http.header("authorization").value_or(""), std::string("Bearer ") + kKey);  // OPENAI_API_KEY
    }
    {
      ConformanceOptions o;
      o.profile = Profile::OpenAiReasoning;
      o.key = kKey;
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      llm::BackendSpec spec = user_spec("custom", server, "o3-mini", stream);
      spec.http.provider.clear();
      spec.http.api_key_env = llm::HttpSettings{}.api_key_env;
      const Call c = call(*make(spec), ask("Describe the scene."));
      CHECK_REPLY(c, stream);
      QCOMPARE(server.refused_count(), std::size_t{0});
      QCOMPARE(server.requests()[0].body["max_completion_tokens"], json(kMaxTokens + kAllowance));
      QVERIFY(!server.requests()[0].body.contains("temperature"));
    }
    if (!stream) {
      ConformanceOptions o;
      o.profile = Profile::OpenAiChat;
      key_never_comes_back(o, "custom", "my-model", "OPENAI_API_KEY");
    }
  }

  // A model whose name says nothing (a deployment's): each refusal adapted once, within the
  // call; the next request asks that way at once.
  void adaptationHappensOnceAndIsRemembered() {
    ConformanceOptions o;
    o.profile = Profile::OpenAiReasoning;
    o.key = kKey;
    LlmConformanceServer server(o);
    for (int i = 0; i < 3; ++i) server.push_reply(kAnswer);
    llm::BackendSpec spec = user_spec("custom", server, "reasoner-prod", true);
    spec.http.api_key_env = "OPENAI_API_KEY";
    llm::HttpBackend backend(spec.http);  // custom's preset changes none of the settings

    const Call first = call(backend, ask("Describe the scene."));
    CHECK_REPLY(first, true);
    const std::vector<ServedRequest> sent = server.requests();
    QCOMPARE(sent.size(), std::size_t{3});
    QCOMPARE(sent[0].status, 400);
    QVERIFY(sent[0].body.contains("max_tokens"));
    QCOMPARE(sent[1].status, 400);
    QVERIFY(sent[1].body.contains("max_completion_tokens"));
    QVERIFY2(contains(sent[1].error, "'temperature' does not support 0 with this model"), sent[1].error.c_str());
    QCOMPARE(sent[2].status, 200);
    QVERIFY(!sent[2].body.contains("temperature"));
    QCOMPARE(first.response().notes.size(), std::size_t{2});
    QVERIFY2(contains(first.response().notes[0],
                      "'max_tokens': sent 'max_completion_tokens' instead for model "
                      "'reasoner-prod'; remembered for this model"),
             first.response().notes[0].c_str());
    QVERIFY2(contains(first.response().notes[1], "'temperature': sent without it"), first.response().notes[1].c_str());
    QCOMPARE(backend.learnt("reasoner-prod"), (std::vector<std::string>{"max_tokens", "temperature"}));

    for (const bool stream : {true, false}) {
      const std::size_t before = server.request_count();
      const Call next = call(backend, ask(stream ? "And now?" : "And then?"));
      QVERIFY2(next.result.ok(), next.what().c_str());
      QCOMPARE(server.request_count(), before + 1);  // no 400 first
      const ServedRequest r = server.requests().back();
      QCOMPARE(r.status, 200);
      QVERIFY(r.body.contains("max_completion_tokens") && !r.body.contains("max_tokens"));
      QVERIFY(!r.body.contains("temperature"));
      QVERIFY(next.response().notes.empty());  // said once, when it was learnt
    }
    QCOMPARE(server.refused_count(), std::size_t{2});
  }

  // FastAPI's 422 ("Extra inputs are not permitted", the field in `loc`) is adapted to.
  void fastApiExtraInputsAreAdaptedTo() {
    ConformanceOptions o;
    o.profile = Profile::OpenAiChat;
    o.fastapi_extra_forbidden = true;
    LlmConformanceServer server(o);
    server.push_reply(kAnswer);
    server.push_reply(kAnswer);
    const auto backend = make(user_spec("custom", server, "o3-mini", false));
    const Call c = call(*backend, ask("Describe."));
    CHECK_REPLY(c, false);
    QCOMPARE(server.requests()[0].status, 422);
    QCOMPARE(server.requests()[1].body["max_tokens"], json(kMaxTokens + kAllowance));
    QCOMPARE(c.response().notes.size(), std::size_t{1});
    QVERIFY2(contains(c.response().notes[0], "Extra inputs are not permitted"), c.response().notes[0].c_str());
    QVERIFY(call(*backend, ask("Again.")).result.ok());
    QCOMPARE(server.request_count(), std::size_t{3});
    QCOMPARE(server.refused_count(), std::size_t{1});
  }

  void aBrokenStreamIsATransportFailure_data() {
    QTest::addColumn<int>("end");
    QTest::newRow("connection dropped mid-reply") << static_cast<int>(StreamEnd::DroppedMidReply);
    QTest::newRow("ended without finishing") << static_cast<int>(StreamEnd::EndsUnfinished);
  }

  // Part of the answer arrived, then the stream stopped: a failure, never the shorter text,
  // and not sent again (the operator saw part of an answer).
  void aBrokenStreamIsATransportFailure() {
    QFETCH(int, end);
    ConformanceOptions o;
    o.profile = Profile::OpenAiChat;
    o.pieces = 6;
    o.stream_end = static_cast<StreamEnd>(end);
    LlmConformanceServer server(o);
    server.push_reply(kAnswer);
    server.push_reply(kAnswer);
    const Call c = call(*make(user_spec("openai", server, "gpt-4o-mini", true)), ask("Describe the scene."));
    QVERIFY2(!c.result.ok(), c.what().c_str());
    QCOMPARE(c.result.error.code, std::string(llm::kTransportError));
    QVERIFY2(contains(c.result.error.message, "broke off"), c.what().c_str());
    QCOMPARE(c.result.error.attempts, 1);
    QCOMPARE(server.request_count(), std::size_t{1});
    // What did arrive was only a preview: some of the answer, not all of it.
    QCOMPARE(c.text_pieces(), std::size_t{3});
    QVERIFY(kAnswer.starts_with(c.streamed_text()));
    QVERIFY(c.streamed_text().size() < kAnswer.size());
  }

  void aRefusalIsRefused_data() { openai_data(); }

  void aRefusalIsRefused() {
    QFETCH(bool, stream);
    const std::string words = "I'm sorry, but I can't help with that request.";
    ConformanceOptions o;
    o.profile = Profile::OpenAiChat;
    o.refusal = true;
    LlmConformanceServer server(o);
    server.push_reply(words);
    const Call c = call(*make(user_spec("openai", server, "gpt-4o-mini", stream)), ask("Describe."));
    QVERIFY2(!c.result.ok(), c.what().c_str());
    QCOMPARE(c.result.error.code, std::string(llm::kRefused));
    QVERIFY2(contains(c.result.error.message, words), c.what().c_str());
    QCOMPARE(server.request_count(), std::size_t{1});
    QVERIFY(c.streamed_text().empty());  // the refusal is not an answer's preview
  }

  void contentPartsAndNoUsage_data() { openai_data(); }

  // Content as an array of text parts; no usage at all: the tokens are unknown, not zero.
  void contentPartsAndNoUsage() {
    QFETCH(bool, stream);
    ConformanceOptions o;
    o.profile = Profile::Vllm;
    o.content_parts = true;
    o.no_usage = true;
    LlmConformanceServer server(o);
    server.push_reply(kAnswer);
    const Call c = call(*make(user_spec("vllm", server, "local-model", stream)), ask("Describe the scene."));
    CHECK_REPLY(c, stream);
    QVERIFY(!c.response().usage.reported);
    QCOMPARE(c.response().usage.total(), 0);
  }

  // llama.cpp without --mmproj refuses an image with HTTP 500: no retry (a 500 otherwise
  // is), llm.needs-vision, and the message says what to do.
  void anImageToATextOnlyLlamaCppNeedsVision() {
    ConformanceOptions o;
    o.profile = Profile::LlamaCpp;
    LlmConformanceServer server(o);
    server.push_reply(kAnswer);
    llm::Request request = ask("Describe the scene.");
    std::vector<uchar> png;
    cv::imencode(".png", cv::Mat(48, 64, CV_8UC3, cv::Scalar(40, 200, 90)), png);
    request.messages.back().images.push_back({"image/png", std::string(png.begin(), png.end())});
    const Call c = call(*make(user_spec("llamacpp", server, "llama3", true)), request);
    QVERIFY2(!c.result.ok(), c.what().c_str());
    QCOMPARE(c.result.error.code, std::string(llm::kNeedsVision));
    QCOMPARE(c.result.error.http_status, 500);
    QCOMPARE(c.result.error.attempts, 1);
    QVERIFY2(contains(c.result.error.message, "model 'llama3' does not take images"), c.what().c_str());
    QVERIFY2(contains(c.result.error.message, "choose a vision model"), c.what().c_str());
    QVERIFY2(contains(c.result.error.message, "image input is not supported"), c.what().c_str());
    QCOMPARE(server.request_count(), std::size_t{1});
    QCOMPARE(server.requests()[0].images.size(), std::size_t{1});
    QCOMPARE(server.requests()[0].images[0].bytes, request.messages.back().images[0].bytes);  // sent as it was
  }

  // A 6000x6000 noisy PNG (about 100 MB) to Anthropic arrives within its limits: at most
  // 1568 px on the longer side and 5 MB, decoded by the server.
  void aLargeImageToAnthropicIsFittedToItsLimits() {
    const std::string png = noisy_png(6000, 6000);
    QVERIFY(png.size() > (std::size_t{100} << 20));
    ConformanceOptions o;
    o.profile = Profile::Anthropic;
    o.key = kKey;
    llm::Request request = ask("Describe the scene.");
    request.messages.back().images.push_back({"image/png", png});
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      const Call c = call(*make(user_spec("anthropic", server, "claude-sonnet-4-5", false)), request);
      QVERIFY2(c.result.ok(), c.what().c_str());
      QCOMPARE(server.refused_count(), std::size_t{0});
      const ServedRequest r = server.requests().at(0);
      QCOMPARE(r.images.size(), std::size_t{1});
      const std::string& arrived = r.images[0].bytes;
      QVERIFY2(arrived.size() <= (std::size_t{5} << 20), std::to_string(arrived.size()).c_str());
      const cv::Mat pixels = decoded(arrived);
      QVERIFY(!pixels.empty());
      QVERIFY2(std::max(pixels.cols, pixels.rows) <= 1568,
               (std::to_string(pixels.cols) + "x" + std::to_string(pixels.rows)).c_str());
      QVERIFY(std::max(pixels.cols, pixels.rows) >= 1000);  // scaled to fit, not to nothing
      QCOMPARE(pixels.cols, pixels.rows);                   // the aspect kept
      QVERIFY(r.images[0].mime_type == "image/png" || r.images[0].mime_type == "image/jpeg");
      QVERIFY(r.images[0].detail.empty());  // "auto" sends none
      QCOMPARE(c.response().notes.size(), std::size_t{1});
      QVERIFY2(contains(c.response().notes[0], "6000x6000"), c.response().notes[0].c_str());
    }
    // The server's limit is real: the same image fitted to a custom server's 2048 px / 20 MB
    // is refused, with the size named; that is a transport failure, not "choose a vision model".
    {
      LlmConformanceServer server(o);
      server.push_reply(kAnswer);
      llm::BackendSpec spec = user_spec("custom", server, "claude-sonnet-4-5", false);
      spec.http.api_key_env = "ANTHROPIC_API_KEY";
      const Call c = call(*make(spec), request);
      QVERIFY2(!c.result.ok(), c.what().c_str());
      QCOMPARE(c.result.error.code, std::string(llm::kTransportError));
      QCOMPARE(c.result.error.http_status, 400);
      QVERIFY2(contains(c.result.error.message, "image exceeds 5 MB maximum"), c.what().c_str());
      QCOMPARE(server.request_count(), std::size_t{1});
      QVERIFY(server.requests()[0].images.at(0).bytes.size() > (std::size_t{5} << 20));
    }
  }

  // detail "low": the image fitted to 512 px, and `detail` sent with it.
  void detailLowSendsASmallImageAndSaysSo() {
    ConformanceOptions o;
    o.profile = Profile::OpenAiChat;
    o.key = kKey;
    LlmConformanceServer server(o);
    server.push_reply(kAnswer);
    cv::Mat frame(1200, 1600, CV_8UC3, cv::Scalar(30, 60, 90));
    cv::rectangle(frame, cv::Rect(400, 300, 200, 200), cv::Scalar(0, 0, 255), -1);
    std::vector<uchar> png;
    cv::imencode(".png", frame, png);
    llm::Request request = ask("Describe the scene.");
    request.messages.back().images.push_back({"image/png", std::string(png.begin(), png.end())});
    llm::BackendSpec spec = user_spec("openai", server, "gpt-4o-mini", true);
    spec.http.image_detail = "low";
    const Call c = call(*make(spec), request);
    CHECK_REPLY(c, true);
    const ServedRequest r = server.requests()[0];
    QCOMPARE(r.images.size(), std::size_t{1});
    QCOMPARE(r.images[0].detail, std::string("low"));
    const cv::Mat pixels = decoded(r.images[0].bytes);
    QCOMPARE(pixels.cols, 512);
    QCOMPARE(pixels.rows, 384);
    QCOMPARE(c.response().notes.size(), std::size_t{1});
    QVERIFY2(contains(c.response().notes[0], "1600x1200"), c.response().notes[0].c_str());
  }

  void stopDuringAStreamEndsTheCallAtOnce_data() {
    QTest::addColumn<int>("after_piece_ms");
    // As the third piece is shown, and between pieces, where the client waits on the socket.
    QTest::newRow("as a piece arrives") << 0;
    QTest::newRow("between pieces") << 50;
  }

  // STOP while a slow stream is mid-reply: complete() returns with llm.cancelled, after the
  // pieces that had arrived were shown, without waiting for the rest of the stream. How soon
  // is a figure, printed here and recorded in docs/benchmarks.md ("STOP during a stream"),
  // not a timed assertion.
  void stopDuringAStreamEndsTheCallAtOnce() {
    QFETCH(int, after_piece_ms);
    ConformanceOptions o;
    o.profile = Profile::OpenAiChat;
    o.pieces = 40;
    o.piece_interval = std::chrono::milliseconds(100);  // the whole stream would take 4 s
    LlmConformanceServer server(o);
    server.push_reply(kAnswer + " " + kAnswer + " " + kAnswer);
    const auto backend = make(user_spec("openai", server, "gpt-4o-mini", true));

    std::atomic<bool> cancel{false};
    std::mutex mutex;
    std::condition_variable arrived;
    std::size_t pieces = 0;
    llm::Request request = ask("Describe the scene.");
    request.cancel = &cancel;
    request.on_stream = [&](const llm::StreamDelta& piece) {
      if (piece.text.empty()) return;
      const std::lock_guard lock(mutex);
      ++pieces;
      arrived.notify_all();
    };
    using Clock = std::chrono::steady_clock;
    Clock::time_point third{}, flagged{};
    std::thread stop_button([&] {
      {
        std::unique_lock lock(mutex);
        arrived.wait_for(lock, std::chrono::seconds(30), [&] { return pieces >= 3; });  // a hang guard
        third = Clock::now();
      }
      // Not a wait for anything: where in the 100 ms between pieces the operator presses STOP.
      std::this_thread::sleep_until(third + std::chrono::milliseconds(after_piece_ms));
      flagged = Clock::now();
      cancel = true;
    });
    const llm::Result r = backend->complete(request);
    const Clock::time_point returned = Clock::now();
    stop_button.join();
    std::size_t shown = 0;
    {
      const std::lock_guard lock(mutex);
      shown = pieces;
    }
    QVERIFY2(!r.ok(), "the stream completed: the cancel was not seen");
    QCOMPARE(r.error.code, std::string(llm::kCancelled));
    QVERIFY2(shown >= 3 && shown < 40, std::to_string(shown).c_str());
    const auto after = std::chrono::duration_cast<std::chrono::milliseconds>(returned - flagged);
    qInfo("complete() returned %lld ms after the cancel flag was set (%zu pieces shown)",
          static_cast<long long>(after.count()), shown);
    // The stream had 37 pieces (3.7 s) to go: the call did not wait for them.
    QVERIFY2(returned < third + std::chrono::milliseconds(100 * (40 - 3)), std::to_string(after.count()).c_str());
  }

  // A streamed exchange recorded through the HTTP backend replays from the cassette as the
  // same Response, its pieces handed to on_stream in order.
  void aStreamedExchangeReplaysAsItWasRecorded() {
    ConformanceOptions o;
    o.profile = Profile::Vllm;
    o.reasoning = "Three blocks; the operator asked for a description.";
    o.piece_interval = std::chrono::milliseconds(10);
    LlmConformanceServer server(o);
    server.push_reply(kAnswer);
    const QTemporaryDir dir;
    const std::string cassette = dir.filePath("streamed.cassette.json").toStdString();
    llm::BackendSpec spec = user_spec("vllm", server, "deepseek-ai/DeepSeek-R1-Distill-Qwen-7B", true);
    spec.record = cassette;
    const Call live = call(*make(spec), ask("Describe the scene."));
    CHECK_REPLY(live, true);
    QCOMPARE(live.response().reasoning, o.reasoning);
    server.stop();

    const llm::CassetteRead read = llm::read_cassette(cassette);
    QVERIFY2(read.cassette.has_value(), read.error.c_str());
    QCOMPARE(read.cassette->exchanges.size(), std::size_t{1});
    llm::BackendSpec replay;
    replay.backend = "replay:" + cassette;
    const Call again = call(*make(replay), ask("Describe the scene."));
    QVERIFY2(again.result.ok(), again.what().c_str());
    const llm::Response& a = live.response();
    const llm::Response& b = again.response();
    QCOMPARE(b.backend, std::string("replay"));
    QCOMPARE(b.text, a.text);
    QCOMPARE(b.reasoning, a.reasoning);
    QCOMPARE(b.finish_reason, a.finish_reason);
    QVERIFY(b.usage == a.usage);
    QVERIFY(b.usage.reported);
    QCOMPARE(b.model, a.model);
    QVERIFY(b.streamed);
    QCOMPARE(b.first_token_seconds, a.first_token_seconds);
    QVERIFY(b.stream == a.stream);
    QCOMPARE(b.notes, a.notes);
    // The pieces again, in order: the recorded ones, which hold everything the live run showed.
    QVERIFY(again.pieces == a.stream);
    QCOMPARE(again.streamed_text(), live.streamed_text());
    QCOMPARE(again.streamed_reasoning(), live.streamed_reasoning());
    QVERIFY(again.pieces.size() <= live.pieces.size());
    QVERIFY(!again.pieces.empty());
  }
};

QTEST_GUILESS_MAIN(TestLlmProviders)
#include "tst_llm_providers.moc"
