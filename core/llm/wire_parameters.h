#pragma once

// Which optional fields a chat request carries, and how they change when a server refuses
// one (docs/llm.md "Adapting to a server"). The provider's preset and the model's name
// decide the first request: a reasoning model gets max_completion_tokens and no
// temperature. A server that answers 400 (or 422) naming a parameter it does not take —
// OpenAI's `unsupported_parameter` / `unsupported_value`, vLLM's and FastAPI's "extra
// inputs are not permitted", a local server's "unrecognized argument" — gets the request
// again without it, and the HTTP backend remembers that for the model.

#include <optional>
#include <string>
#include <string_view>

#include "llm/chat.h"
#include "llm/http_settings.h"
#include "llm/provider.h"

namespace nesy::llm {

struct WireParameters {
  bool max_completion_tokens = false;  // the token limit's field; else max_tokens
  bool send_token_limit = true;
  int token_limit = 0;
  bool send_temperature = true;
  std::string reasoning_effort;  // "" sends none
  bool stream = false;
  bool stream_usage = false;  // stream_options.include_usage
  bool json_mode = false;     // response_format {"type": "json_object"}
  std::string image_detail;   // "" sends none (the server's "auto")
  friend bool operator==(const WireParameters&, const WireParameters&) = default;
};

// The first request's fields for `request` to `settings.model` at `provider`.
[[nodiscard]] WireParameters initial_parameters(const Request& request, const HttpSettings& settings,
                                                const Provider& provider);

// The parameter an error reply refuses, when it names one this request sent and says it
// is not taken: "max_tokens", "max_completion_tokens", "temperature", "reasoning_effort",
// "stream_options", "stream", "response_format" or "detail". nullopt otherwise (an error
// about anything else is not ours to adapt to).
[[nodiscard]] std::optional<std::string> refused_parameter(long status, std::string_view body,
                                                           const WireParameters& sent);

// `sent` without `parameter` (or with its alternative: max_tokens for max_completion_tokens
// and back). False when it changes nothing. `note` says what changed, for the log.
[[nodiscard]] bool adapt(WireParameters& parameters, std::string_view parameter, const std::string& model,
                         std::string& note);

}  // namespace nesy::llm
