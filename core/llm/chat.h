#pragma once

// The one interface every LLM backend implements (README "Layout" core/llm): a chat request
// in, a reply or a located error out. Synchronous; callers that must not block (the GUI)
// call it from a worker thread and cancel through the token.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nesy::llm {

enum class Role { System, User, Assistant };

struct Image {
  std::string mime_type = "image/png";
  std::string bytes;  // the encoded file (PNG, JPEG), not base64
};

struct Message {
  Role role = Role::User;
  std::string text;
  std::vector<Image> images;  // sent as base64 data: URLs in content parts
};

// Ground truth the pipeline hands the simulated backend beside the prompt (defined in
// llm/simulation_context.h). Real backends ignore it; it never reaches a wire or a cassette.
struct SimulationContext;

// A piece of a reply as it arrives (a streamed reply, docs/llm.md "Streaming").
struct StreamDelta {
  double at_seconds = 0;  // since the request was sent
  std::string text;       // the answer's next characters
  std::string reasoning;  // the model's reasoning, where the server streams it apart
  friend bool operator==(const StreamDelta&, const StreamDelta&) = default;
};

struct Request {
  std::vector<Message> messages;
  // What the caller wants. The HTTP backend leaves out a temperature the model does not
  // take (reasoning models take only their default), and for such a model adds its
  // reasoning allowance to max_tokens, which there counts the reasoning too.
  double temperature = 0.0;
  int max_tokens = 2048;
  std::vector<std::string> stop;
  bool json_mode = false;                     // response_format {"type": "json_object"}
  double timeout_seconds = 120.0;             // whole request, retries included
  const std::atomic<bool>* cancel = nullptr;  // polled while waiting; true aborts
  std::string purpose;                        // the prompt's template name ("formulate", ...): logs, sim
  std::shared_ptr<const SimulationContext> simulation;
  // Called on the calling thread with each piece of the reply as it arrives, when the
  // backend streams (HTTP with streaming on, the simulator, a replayed streamed exchange).
  // Only a preview: the Result is the answer, and a stream that breaks off is an error.
  std::function<void(const StreamDelta&)> on_stream;
};

struct Usage {
  int prompt_tokens = 0;
  int completion_tokens = 0;  // the reasoning tokens included, as OpenAI counts them
  int reasoning_tokens = 0;   // of completion_tokens: spent thinking, billed as output
  // False when the server reported no usage (some local servers, a stream without
  // stream_options): the counts are then unknown, not zero.
  bool reported = true;
  [[nodiscard]] int total() const { return prompt_tokens + completion_tokens; }
  friend bool operator==(const Usage&, const Usage&) = default;
};

struct Response {
  std::string text;
  std::string finish_reason;  // as the server says: "stop", "length", "content_filter", ...
  Usage usage;
  double latency_seconds = 0;  // wall time of the whole call, retries included
  std::string model;
  std::string backend;         // "http", "replay", "sim"
  bool simulated = false;      // true for every answer of the simulated backend
  std::string injected_fault;  // sim only: the fault kind injected into this answer, "" = none
  // The model's reasoning where the server returns it apart from the answer
  // (reasoning_content: vLLM, DeepSeek; reasoning: OpenRouter). Kept, never the artifact.
  std::string reasoning;
  bool streamed = false;
  double first_token_seconds = 0;   // streamed: from sending to the first piece of the answer
  std::vector<StreamDelta> stream;  // streamed: the pieces, merged to about 20 a second
  // What the backend changed to be understood ("o3 does not take 'temperature': sent
  // without it, and will be for this model"): the pipeline logs each.
  std::vector<std::string> notes;
};

// Stable error codes (docs/pipeline.md failure taxonomy).
inline constexpr const char* kTransportError = "llm.transport";  // network, HTTP status, timeout, cap
inline constexpr const char* kFormatError = "llm.format";        // a reply we cannot read
inline constexpr const char* kCancelled = "llm.cancelled";
// The simulated backend could not read the operator's goal against the scene: the message
// says which words and gives phrasings it does read. Re-asking would get the same answer.
inline constexpr const char* kNotUnderstood = "llm.not-understood";
// The model declined to answer (OpenAI's `refusal`): the message carries its words.
inline constexpr const char* kRefused = "llm.refused";
// The reply was cut at the token limit (finish_reason "length"): not the model's answer.
inline constexpr const char* kTruncated = "llm.truncated";
// An image was sent to a model that takes none: the message says to choose a vision model.
inline constexpr const char* kNeedsVision = "llm.needs-vision";

struct Error {
  std::string code;     // one of the constants above
  std::string message;  // one line; carries the server's own message where there is one
  int http_status = 0;  // 0 when no HTTP response was received
  int attempts = 0;     // requests sent, retries included
};

struct Result {
  std::optional<Response> response;
  Error error;  // meaningful when !ok()
  [[nodiscard]] bool ok() const { return response.has_value(); }
};

class Backend {
 public:
  virtual ~Backend() = default;
  [[nodiscard]] virtual Result complete(const Request& request) = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace nesy::llm
