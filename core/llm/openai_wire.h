#pragma once

// The OpenAI chat-completions wire format (POST /v1/chat/completions), apart from any
// transport: the JSON body we send for a Request, and the Response we read from a reply.
// Kept separate from the curl code so the format is testable and reusable as it is.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "llm/chat.h"
#include "llm/wire_parameters.h"

namespace nesy::llm::wire {

[[nodiscard]] const char* role_name(Role role);

// The request body. Messages with images become content parts, each image a
// `data:MIME;base64,...` URL; text-only messages keep plain string content, which every
// OpenAI-compatible server accepts. `parameters` says which optional fields appear
// (the token limit's name, temperature, reasoning_effort, stream, response_format,
// the images' detail); `stop` appears only when set.
[[nodiscard]] std::string chat_request_body(const Request& request, const std::string& model,
                                            const WireParameters& parameters);

// A 2xx reply's body as a Response (text, finish_reason, usage, model, reasoning), or an
// error: llm.refused when the model declined (`refusal`), llm.format saying what is wrong
// with the body otherwise. Transport fields (latency, backend) are left unset.
[[nodiscard]] Result parse_chat_reply(std::string_view body);

// Usage as a reply (or a stream's last chunk) gives it; reported = false when absent, or
// when a count is impossible (negative, fractional, over kMaxTokenCount), which is said in
// `notes`.
inline constexpr int kMaxTokenCount = 1'000'000'000;
[[nodiscard]] Usage read_usage(const nlohmann::json& reply, std::vector<std::string>* notes = nullptr);
// A message's or a delta's text: a string, or the text parts of an array; "" otherwise.
[[nodiscard]] std::string content_text(const nlohmann::json& content);
// The reasoning beside the answer: `reasoning_content` (vLLM, DeepSeek) or `reasoning`
// (OpenRouter, Ollama) when it is a string.
[[nodiscard]] std::string reasoning_text(const nlohmann::json& message);

}  // namespace nesy::llm::wire
