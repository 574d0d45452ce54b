#pragma once

// The one interface every LLM backend implements (README "Layout" core/llm): a chat request
// in, a reply or a located error out. Synchronous; callers that must not block (the GUI)
// call it from a worker thread and cancel through the token.

#include <atomic>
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

struct Request {
  std::vector<Message> messages;
  double temperature = 0.0;
  int max_tokens = 2048;
  std::vector<std::string> stop;
  bool json_mode = false;                     // response_format {"type": "json_object"}
  double timeout_seconds = 120.0;             // whole request, retries included
  const std::atomic<bool>* cancel = nullptr;  // polled while waiting; true aborts
  std::string purpose;                        // the prompt's template name ("formulate", ...): logs, sim
  std::shared_ptr<const SimulationContext> simulation;
};

struct Usage {
  int prompt_tokens = 0;
  int completion_tokens = 0;
  [[nodiscard]] int total() const { return prompt_tokens + completion_tokens; }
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
};

// Stable error codes (docs/pipeline.md failure taxonomy).
inline constexpr const char* kTransportError = "llm.transport";  // network, HTTP status, timeout, cap
inline constexpr const char* kFormatError = "llm.format";        // a reply we cannot read
inline constexpr const char* kCancelled = "llm.cancelled";
// The simulated backend could not read the operator's goal against the scene: the message
// says which words and gives phrasings it does read. Re-asking would get the same answer.
inline constexpr const char* kNotUnderstood = "llm.not-understood";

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
