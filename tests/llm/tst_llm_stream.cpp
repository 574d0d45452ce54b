// Streamed replies, the request's optional fields and the providers' presets as pure
// functions: server-sent events cut anywhere, every shape of delta OpenAI-compatible
// servers send, which fields a first request carries for which model, how an error reply
// is read for the parameter it refuses, and images fitted to a provider's limits.

#include <QtTest>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "llm/accounting.h"
#include "llm/chat_stream.h"
#include "llm/image_fit.h"
#include "llm/openai_wire.h"
#include "llm/provider.h"
#include "llm/wire_parameters.h"

using nesy::llm::Result;
using nlohmann::json;
namespace llm = nesy::llm;
namespace wire = nesy::llm::wire;

namespace {

std::string sse_event(const json& chunk) {
  return "data: " + chunk.dump() + "\n\n";
}

json delta_chunk(const json& delta, const json& finish_reason = nullptr) {
  return {{"id", "c1"},
          {"object", "chat.completion.chunk"},
          {"model", "o3-mini-2025-01-31"},
          {"choices", {{{"index", 0}, {"delta", delta}, {"finish_reason", finish_reason}}}}};
}

// A stream as OpenAI sends it with include_usage: role, three pieces, the finish, a
// usage chunk without choices, [DONE].
std::string openai_stream() {
  return sse_event(delta_chunk({{"role", "assistant"}, {"content", ""}})) +
         sse_event(delta_chunk({{"content", "(define "}})) + sse_event(delta_chunk({{"content", "(problem "}})) +
         sse_event(delta_chunk({{"content", "p))"}})) + sse_event(delta_chunk(json::object(), "stop")) +
         sse_event({{"choices", json::array()},
                    {"usage",
                     {{"prompt_tokens", 120},
                      {"completion_tokens", 300},
                      {"completion_tokens_details", {{"reasoning_tokens", 256}}}}}}) +
         "data: [DONE]\n\n";
}

struct Read {
  Result result;
  std::vector<std::string> texts;
  std::vector<std::string> reasonings;
};

// Feeds `body` in slices of `slice` bytes (1: byte by byte).
Read read_stream(const std::string& body, std::size_t slice) {
  Read read;
  wire::ChatStreamReader reader([&](const std::string& text, const std::string& reasoning) {
    read.texts.push_back(text);
    read.reasonings.push_back(reasoning);
  });
  for (std::size_t at = 0; at < body.size(); at += slice) (void)reader.feed(std::string_view(body).substr(at, slice));
  read.result = reader.finish();
  return read;
}

std::string png_of(int width, int height) {
  cv::Mat noise(height, width, CV_8UC3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(255));  // noise: PNG cannot compress it
  std::vector<uchar> bytes;
  cv::imencode(".png", noise, bytes);
  return {bytes.begin(), bytes.end()};
}

cv::Size size_of(const std::string& bytes) {
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  const cv::Mat decoded = cv::imdecode(raw, cv::IMREAD_COLOR);
  return decoded.size();
}

llm::Request ask(int max_tokens = 2048) {
  llm::Request r;
  r.messages = {{llm::Role::User, "hi", {}}};
  r.max_tokens = max_tokens;
  return r;
}

}  // namespace

class TestLlmStream : public QObject {
  Q_OBJECT

 private slots:
  void openAiStreamCutAnywhereReadsTheSame() {
    for (const std::size_t slice : {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{1} << 20}) {
      const Read r = read_stream(openai_stream(), slice);
      QVERIFY2(r.result.ok(), r.result.error.message.c_str());
      const llm::Response& response = *r.result.response;
      QCOMPARE(response.text, std::string("(define (problem p))"));
      QCOMPARE(response.finish_reason, std::string("stop"));
      QCOMPARE(response.model, std::string("o3-mini-2025-01-31"));
      QVERIFY(response.streamed);
      QVERIFY(response.usage.reported);
      QCOMPARE(response.usage.prompt_tokens, 120);
      QCOMPARE(response.usage.completion_tokens, 300);
      QCOMPARE(response.usage.reasoning_tokens, 256);
      QCOMPARE(r.texts, (std::vector<std::string>{"(define ", "(problem ", "p))"}));  // the empty first is no piece
    }
  }

  void crlfCommentsAndChunksWithoutChoices() {
    // OpenRouter's processing comments, Azure's opening prompt-filter chunk, CRLF line ends,
    // `usage: null` on every chunk and an event split over two data lines.
    std::string body = ": OPENROUTER PROCESSING\r\n\r\n";
    body += "data: " + json{{"choices", json::array()}, {"prompt_filter_results", json::array()}}.dump() + "\r\n\r\n";
    json piece = delta_chunk({{"content", "a"}});
    piece["usage"] = nullptr;
    body += "data: " + piece.dump() + "\r\n\r\n";
    body +=
        "event: message\r\ndata: {\"choices\": [{\"delta\": {\"content\": \"b\"},\r\ndata: \"finish_reason\": "
        "\"stop\"}]}\r\n\r\n";
    body += "data: [DONE]\r\n\r\n";
    const Read r = read_stream(body, 3);
    QVERIFY2(r.result.ok(), r.result.error.message.c_str());
    QCOMPARE(r.result.response->text, std::string("ab"));
    QVERIFY(!r.result.response->usage.reported);  // no usage chunk: unknown, not zero
  }

  void reasoningIsKeptApartFromTheAnswer() {
    const std::string body = sse_event(delta_chunk({{"reasoning_content", "Red is on t1. "}})) +  // vLLM, DeepSeek
                             sse_event(delta_chunk({{"reasoning", "So: "}})) +                    // OpenRouter
                             sse_event(delta_chunk({{"content", "(on red t1)"}}, "stop")) + "data: [DONE]\n\n";
    const Read r = read_stream(body, 5);
    QVERIFY2(r.result.ok(), r.result.error.message.c_str());
    QCOMPARE(r.result.response->text, std::string("(on red t1)"));
    QCOMPARE(r.result.response->reasoning, std::string("Red is on t1. So: "));
    QCOMPARE(r.reasonings.front(), std::string("Red is on t1. "));

    // Whole replies too: reasoning_content beside content, content as an array of parts.
    const Result whole = wire::parse_chat_reply(json{
        {"choices",
         {{{"message",
            {{"content", {{{"type", "text"}, {"text", "(on "}}, {{"type", "text"}, {"text", "red t1)"}}}},
             {"reasoning_content", "thinking"}}},
           {"finish_reason", "stop"}}}}}.dump());
    QVERIFY2(whole.ok(), whole.error.message.c_str());
    QCOMPARE(whole.response->text, std::string("(on red t1)"));
    QCOMPARE(whole.response->reasoning, std::string("thinking"));
    QVERIFY(!whole.response->usage.reported);
  }

  void aStreamThatBreaksOffIsNotAnAnswer() {
    const std::string full = openai_stream();
    const std::string cut = full.substr(0, full.find("p))"));  // before the finish and [DONE]
    const Read r = read_stream(cut, 16);
    QVERIFY(!r.result.ok());
    QCOMPARE(r.result.error.code, std::string(llm::kTransportError));
    QVERIFY2(r.result.error.message.find("broke off") != std::string::npos, r.result.error.message.c_str());
    QCOMPARE(r.texts.size(), std::size_t{2});  // what came was shown as it came, but is no reply

    // A finish_reason without [DONE] is a finished reply (some servers end so).
    const std::string no_done = full.substr(0, full.find("data: [DONE]"));
    QVERIFY(read_stream(no_done, 100).result.ok());
  }

  void errorsRefusalsAndGarbageInAStream() {
    const Read error = read_stream(
        sse_event(delta_chunk({{"content", "a"}})) + sse_event({{"error", {{"message", "The server had an error"}}}}),
        4);
    QCOMPARE(error.result.error.code, std::string(llm::kTransportError));
    QVERIFY(error.result.error.message.find("The server had an error") != std::string::npos);

    const Read refused = read_stream(sse_event(delta_chunk({{"refusal", "I can't help "}})) +
                                         sse_event(delta_chunk({{"refusal", "with that."}})) +
                                         sse_event(delta_chunk(json::object(), "stop")) + "data: [DONE]\n\n",
                                     9);
    QCOMPARE(refused.result.error.code, std::string(llm::kRefused));
    QVERIFY2(refused.result.error.message.find("I can't help with that.") != std::string::npos,
             refused.result.error.message.c_str());

    const Read garbage = read_stream("data: {not json\n\n", 2);
    QCOMPARE(garbage.result.error.code, std::string(llm::kFormatError));

    const Result whole_refusal = wire::parse_chat_reply(
        json{{"choices", {{{"message", {{"content", nullptr}, {"refusal", "No."}}}, {"finish_reason", "stop"}}}}}
            .dump());
    QCOMPARE(whole_refusal.error.code, std::string(llm::kRefused));
    QVERIFY(whole_refusal.error.message.find("No.") != std::string::npos);
  }

  void firstRequestFollowsTheProviderAndTheModel() {
    const auto first = [](const char* provider, const char* model) {
      llm::HttpSettings s;
      s.model = model;
      return llm::initial_parameters(ask(), s, *llm::find_provider(provider));
    };
    const llm::WireParameters o3 = first("openai", "o3-mini");
    QVERIFY(o3.max_completion_tokens);
    QVERIFY(!o3.send_temperature);
    QCOMPARE(o3.token_limit, 2048 + llm::HttpSettings{}.reasoning_token_allowance);
    const llm::WireParameters gpt4o = first("openai", "gpt-4o-mini");
    QVERIFY(gpt4o.max_completion_tokens);
    QVERIFY(gpt4o.send_temperature);
    QCOMPARE(gpt4o.token_limit, 2048);
    const llm::WireParameters llama = first("custom", "llama3.1:8b");
    QVERIFY(!llama.max_completion_tokens);
    QVERIFY(llama.send_temperature);
    QVERIFY(first("custom", "gpt-5-mini").max_completion_tokens);
    QVERIFY(!first("custom", "gpt-5-mini").send_temperature);
    QVERIFY(!first("openrouter", "openai/o4-mini").send_temperature);
    QVERIFY(!first("openrouter", "openai/o4-mini").max_completion_tokens);  // OpenRouter takes max_tokens
    QVERIFY(first("vllm", "o3-mini").send_temperature);  // a local server's model named so is its own

    QVERIFY(llm::is_reasoning_model("o1"));
    QVERIFY(llm::is_reasoning_model("o3-2025-04-16"));
    QVERIFY(llm::is_reasoning_model("O4-MINI"));
    QVERIFY(llm::is_reasoning_model("gpt-5"));
    QVERIFY(llm::is_reasoning_model("gpt-5.1-codex"));
    QVERIFY(llm::is_reasoning_model("openai/gpt-5-nano"));
    QVERIFY(!llm::is_reasoning_model("gpt-5-chat-latest"));
    QVERIFY(!llm::is_reasoning_model("gpt-4o"));
    QVERIFY(!llm::is_reasoning_model("o1x"));
    QVERIFY(!llm::is_reasoning_model("llama-o3"));
  }

  void theBodyCarriesWhatTheParametersSay() {
    llm::Request request = ask(100);
    request.temperature = 0.2;
    request.messages.front().images = {{"image/png", "PNG"}};
    llm::WireParameters p;
    p.max_completion_tokens = true;
    p.token_limit = 100;
    p.send_temperature = false;
    p.reasoning_effort = "low";
    p.stream = true;
    p.stream_usage = true;
    p.image_detail = "low";
    const json body = json::parse(wire::chat_request_body(request, "o3", p));
    QCOMPARE(body["max_completion_tokens"], json(100));
    QVERIFY(!body.contains("max_tokens"));
    QVERIFY(!body.contains("temperature"));
    QCOMPARE(body["reasoning_effort"], json("low"));
    QCOMPARE(body["stream"], json(true));
    QCOMPARE(body["stream_options"]["include_usage"], json(true));
    QCOMPARE(body["messages"][0]["content"][1]["image_url"]["detail"], json("low"));

    p = llm::WireParameters{};
    p.token_limit = 100;
    const json plain = json::parse(wire::chat_request_body(request, "llama", p));
    QCOMPARE(plain["max_tokens"], json(100));
    QCOMPARE(plain["temperature"], json(0.2));
    for (const char* absent : {"max_completion_tokens", "reasoning_effort", "stream", "stream_options"})
      QVERIFY2(!plain.contains(absent), absent);
    QVERIFY(!plain["messages"][0]["content"][1]["image_url"].contains("detail"));
  }

  void theRefusedParameterIsReadFromTheError() {
    llm::WireParameters sent;
    sent.max_completion_tokens = false;
    sent.reasoning_effort = "high";
    sent.stream = true;
    sent.stream_usage = true;
    const auto refused = [&](long status, const json& body) {
      return llm::refused_parameter(status, body.dump(), sent);
    };
    // OpenAI names both fields in its message; `param` says which.
    QCOMPARE(refused(400, {{"error",
                            {{"message",
                              "Unsupported parameter: 'max_tokens' is not supported with this model. Use "
                              "'max_completion_tokens' instead."},
                             {"param", "max_tokens"},
                             {"code", "unsupported_parameter"}}}})
                 .value_or("-"),
             std::string("max_tokens"));
    // Without `param`, the first sent field the message names.
    QCOMPARE(refused(400, {{"error",
                            {{"message",
                              "Unsupported parameter: 'max_tokens' is not supported with this model. Use "
                              "'max_completion_tokens' instead."}}}})
                 .value_or("-"),
             std::string("max_tokens"));
    QCOMPARE(refused(400, {{"error",
                            {{"message", "Unsupported value: 'temperature' does not support 0 with this model."},
                             {"param", "temperature"},
                             {"code", "unsupported_value"}}}})
                 .value_or("-"),
             std::string("temperature"));
    QCOMPARE(refused(400, {{"error", {{"message", "Unrecognized request argument supplied: reasoning_effort"}}}})
                 .value_or("-"),
             std::string("reasoning_effort"));
    // FastAPI / pydantic validation (vLLM and others), 422.
    QCOMPARE(
        refused(422, {{"detail", {{{"loc", {"body", "stream_options"}}, {"msg", "Extra inputs are not permitted"}}}}})
            .value_or("-"),
        std::string("stream_options"));
    // Gemini's list of errors.
    const json gemini = json::array(
        {{{"error", {{"code", 400}, {"message", "Unknown name \"reasoning_effort\": Cannot find field."}}}}});
    QCOMPARE(refused(400, gemini).value_or("-"), std::string("reasoning_effort"));
    // Not ours to adapt to: another status, another problem, a field not sent.
    QVERIFY(!refused(500, {{"error", {{"message", "Unsupported parameter: 'max_tokens'"}}}}));
    QVERIFY(!refused(400, {{"error", {{"message", "This model's maximum context length is 8192 tokens."}}}}));
    QVERIFY(!refused(400, {{"error", {{"message", "Unsupported parameter: 'max_completion_tokens'"}}}}));
    QVERIFY(!refused(400, {{"error", {{"message", "Unsupported parameter: 'top_p'"}}}}));
  }

  void adaptingChangesOneThingAndSaysSo() {
    llm::WireParameters p;
    p.max_completion_tokens = false;
    p.stream = true;
    p.stream_usage = true;
    std::string note;
    QVERIFY(llm::adapt(p, "max_tokens", "o3", note));
    QVERIFY(p.max_completion_tokens);
    QVERIFY2(note.find("max_completion_tokens") != std::string::npos && note.find("'o3'") != std::string::npos,
             note.c_str());
    QVERIFY(llm::adapt(p, "temperature", "o3", note));
    QVERIFY(!p.send_temperature);
    QVERIFY(!llm::adapt(p, "temperature", "o3", note));  // nothing left to change
    QVERIFY(llm::adapt(p, "stream_options", "o3", note));
    QVERIFY(p.stream && !p.stream_usage);
    QVERIFY(llm::adapt(p, "stream", "o3", note));
    QVERIFY(!p.stream);
    QVERIFY(!llm::adapt(p, "top_p", "o3", note));
  }

  void providersByTheirUrls() {
    const auto id = [](const char* url) { return std::string(llm::provider_for_url(url).id); };
    QCOMPARE(id("https://api.openai.com/v1"), std::string("openai"));
    QCOMPARE(id("https://my-res.openai.azure.com/openai/deployments/gpt4o"), std::string("azure"));
    QCOMPARE(id("https://openrouter.ai/api/v1"), std::string("openrouter"));
    QCOMPARE(id("https://generativelanguage.googleapis.com/v1beta/openai/"), std::string("gemini"));
    QCOMPARE(id("https://api.anthropic.com/v1/"), std::string("anthropic"));
    QCOMPARE(id("http://localhost:11434/v1"), std::string("ollama"));
    QCOMPARE(id("http://127.0.0.1:8000/v1"), std::string("custom"));
    QCOMPARE(id("http://[::1]:11434/v1"), std::string("ollama"));
    QCOMPARE(id("https://api.openai.com.evil.example/v1"), std::string("custom"));
    QCOMPARE(id("not a url"), std::string("custom"));
    QVERIFY(llm::find_provider("azure")->api_key_header == "api-key");
    QVERIFY(llm::resolve_provider("nope", "") == nullptr);
    QCOMPARE(std::string(llm::resolve_provider("", "https://openrouter.ai/api/v1")->id), std::string("openrouter"));
    QCOMPARE(std::string(llm::providers().back().id), std::string("custom"));
  }

  void imagesAreFittedToTheLimits() {
    const std::string big = png_of(3000, 1500);
    const llm::FittedImage fitted = llm::fit_image({"image/png", big}, {1568, std::size_t{5} << 20});
    QVERIFY2(fitted.error.empty(), fitted.error.c_str());
    QVERIFY(fitted.image.bytes.size() <= std::size_t{5} << 20);
    const cv::Size size = size_of(fitted.image.bytes);
    QCOMPARE(size.width, 1568);
    QCOMPARE(size.height, 784);
    QVERIFY2(fitted.note.find("3000x1500") != std::string::npos, fitted.note.c_str());

    // Within both limits: sent as it is, byte for byte.
    const std::string small = png_of(64, 32);
    const llm::FittedImage same = llm::fit_image({"image/png", small}, {});
    QCOMPARE(same.image.bytes, small);
    QVERIFY(same.note.empty());

    // Too many bytes at that size (noise does not compress): smaller still, until it fits.
    const llm::FittedImage tight = llm::fit_image({"image/png", png_of(1000, 1000)}, {2048, 400'000});
    QVERIFY2(tight.error.empty(), tight.error.c_str());
    QCOMPARE(tight.image.mime_type, std::string("image/png"));
    QVERIFY(tight.image.bytes.size() <= 400'000);
    QVERIFY(size_of(tight.image.bytes).width < 1000);

    // Bytes that are no image: small ones are the server's to judge; big ones cannot be fitted.
    QCOMPARE(llm::fit_image({"image/png", "not a png"}, {}).image.bytes, std::string("not a png"));
    const llm::FittedImage junk = llm::fit_image({"image/png", std::string(2000, 'x')}, {2048, 1000});
    QVERIFY(!junk.error.empty());
  }

  void accountingKnowsUnknownTokensAndReasoning() {
    llm::PriceTable prices;
    prices.set("o3-mini", {1.1, 4.4});
    llm::Account account(prices);
    llm::Response priced;
    priced.model = "o3-mini";
    priced.usage = {1000, 3000, 2500, true};
    (void)account.add(priced);
    QVERIFY(account.total_usd().has_value());
    QCOMPARE(*account.total_usd(), (1.1 * 1000 + 4.4 * 3000) / 1e6);  // reasoning billed as output, once
    QVERIFY2(account.summary().find("of which 2,500 reasoning") != std::string::npos, account.summary().c_str());

    llm::Response silent;
    silent.model = "o3-mini";
    silent.usage = {0, 0, 0, false};
    (void)account.add(silent);
    QVERIFY(!account.total_usd().has_value());  // one attempt's cost is unknown
    QCOMPARE(account.unreported_attempts(), std::size_t{1});
    QVERIFY2(account.summary().find("1 attempt of unknown tokens") != std::string::npos, account.summary().c_str());
    QVERIFY2(account.summary().find("no usage reported") != std::string::npos, account.summary().c_str());
  }
};

QTEST_GUILESS_MAIN(TestLlmStream)
#include "tst_llm_stream.moc"
