#pragma once

// A loopback server that behaves as one provider's OpenAI-compatible chat endpoint
// (docs/llm.md "Providers"), for tst_llm_providers and tst_run_providers: the path and
// query it serves, how it wants the key, which parameters it refuses and with which error
// body, the shape of its replies (reasoning fields, refusals, content parts, usage) and of
// its event streams (Azure's opening chunk, OpenRouter's comments, where usage comes, or
// that it never comes). Each quirk is the profile's; the generic misbehaviours a test can
// switch on (a stream that breaks off, a slow one, a refusal, no usage, a 422, the key
// echoed back) are options.
//
// It answers from a brain: by default a queue of reply texts, or a callback from the
// request's JSON to the text. It records every request (path, query, headers, body, the
// images decoded from their data: URLs, and what it answered) for the test to inspect.
// A real HTTP server on 127.0.0.1 (cpp-httplib, kept inside the .cpp), never a mock.

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "support/http_test_server.h"

namespace nesy::test {

enum class Profile {
  OpenAiReasoning,  // o3-mini, gpt-5…: refuses max_tokens and a temperature but 1; reasoning tokens
  OpenAiChat,       // gpt-4o-mini: takes both token fields and any temperature
  Azure,            // /openai/deployments/{deployment}/chat/completions?api-version=…, api-key header
  OpenRouter,       // vendor/model names, ": OPENROUTER PROCESSING" comments, `reasoning`, usage always
  Vllm,             // reasoning_content, lenient about fields, 404 for a model it does not serve
  LlamaCpp,         // an older server: max_tokens only; images refused (HTTP 500) without --mmproj
  Ollama,           // streams end without usage, whatever was asked; no key
  Gemini,           // errors as a JSON list of error objects
  Anthropic,        // images ≤ 5 MB and ≤ 8000 px; temperature 0..1
};

[[nodiscard]] const char* profile_name(Profile profile);

// How a stream ends.
enum class StreamEnd {
  Done,             // finish_reason, then data: [DONE]
  DroppedMidReply,  // the connection drops after half the answer's pieces
  EndsUnfinished,   // the stream ends cleanly after half the pieces, with no finish_reason or [DONE]
};

// A server that repeats the key it was sent (it happens: "Incorrect API key provided: sk-…").
enum class KeyEcho { None, InError, InReply };

struct ConformanceOptions {
  Profile profile = Profile::OpenAiChat;
  // The key the server requires, travelling as the profile wants it (Azure: api-key; the
  // rest: Authorization: Bearer). "" requires none. Ollama never looks.
  std::string key;
  std::string deployment = "gpt-4o";  // Azure: the deployment in the path
  std::vector<std::string> models;    // vLLM, Ollama, Gemini: the models served ({} any)
  // Refuses max_tokens (400 unsupported_parameter) and a temperature but 1 (400
  // unsupported_value), reports reasoning tokens. Default: OpenAiReasoning only.
  std::optional<bool> reasoning_model;
  std::optional<bool> vision;  // takes images; default: all but LlamaCpp (started without --mmproj)
  // Returned beside the answer by the profiles that do (vLLM reasoning_content, OpenRouter
  // reasoning), streamed before the answer's pieces.
  std::string reasoning;
  int reasoning_tokens = 192;                   // usage.completion_tokens_details.reasoning_tokens of a reasoning model
  std::string reply_model;                      // "model" in replies; "" the request's (Azure: the deployment's model)
  std::vector<std::string> unknown_fields;      // top-level fields refused as unknown, in the profile's words
  int pieces = 4;                               // content deltas a streamed answer is cut into
  std::chrono::milliseconds piece_interval{0};  // between stream events: a slow stream
  StreamEnd stream_end = StreamEnd::Done;
  bool refusal = false;                  // the answer is message.refusal / delta.refusal
  bool content_parts = false;            // content as an array of text parts
  bool no_usage = false;                 // no usage at all, streamed or not
  bool fastapi_extra_forbidden = false;  // 422 {"detail":[…"Extra inputs are not permitted"]} for max_completion_tokens
  KeyEcho echo_key = KeyEcho::None;
};

struct SentImage {
  std::string mime_type;
  std::string bytes;   // decoded from base64
  std::string detail;  // image_url.detail, "" when not sent
};

struct ServedRequest {
  ReceivedRequest http;  // method, path, query, headers (lower-case names), body
  nlohmann::json body;   // parsed; discarded when the body is not JSON
  std::vector<SentImage> images;
  int status = 0;         // what the server answered
  bool streamed = false;  // answered as an event stream
  std::string error;      // the refusal's message when status is not 200
};

// The answer to a request, from its JSON body; nullopt: "no answer" (HTTP 400, counted
// as refused), so a brain that does not recognise a request fails the run loudly.
using Brain = std::function<std::optional<std::string>(const nlohmann::json& request)>;

class LlmConformanceServer {
 public:
  explicit LlmConformanceServer(ConformanceOptions options = {});  // listening when constructed
  ~LlmConformanceServer();
  LlmConformanceServer(const LlmConformanceServer&) = delete;
  LlmConformanceServer& operator=(const LlmConformanceServer&) = delete;

  [[nodiscard]] int port() const;
  [[nodiscard]] std::string root_url() const;  // http://127.0.0.1:PORT
  // What a user gives as the base URL: /v1, OpenRouter's /api/v1, Gemini's /v1beta/openai,
  // Azure's /openai/deployments/{deployment}.
  [[nodiscard]] std::string base_url() const;
  [[nodiscard]] const ConformanceOptions& options() const;

  void push_reply(std::string text);  // the queue, used when no brain is set
  void set_brain(Brain brain);

  [[nodiscard]] std::vector<ServedRequest> requests() const;
  [[nodiscard]] std::size_t request_count() const;
  [[nodiscard]] std::size_t refused_count() const;  // answered with a status other than 200
  // Waits until `count` requests have been answered (or their stream begun); false after
  // `guard_seconds` (a hang guard).
  [[nodiscard]] bool wait_for_requests(std::size_t count, double guard_seconds = 30) const;

  void stop();  // pending waits end, the port closes; called by the destructor

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace nesy::test
