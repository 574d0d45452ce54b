#pragma once

// The OpenAI chat-completions wire format (POST /v1/chat/completions), apart from any
// transport: the JSON body we send for a Request, and the Response we read from a reply.
// Kept separate from the curl code so the format is testable and reusable as it is.

#include <string>
#include <string_view>

#include "llm/chat.h"

namespace nesy::llm::wire {

[[nodiscard]] const char* role_name(Role role);

// The request body. Messages with images become content parts, each image a
// `data:MIME;base64,...` URL; text-only messages keep plain string content, which every
// OpenAI-compatible server accepts. `stop` and `response_format` appear only when set.
[[nodiscard]] std::string chat_request_body(const Request& request, const std::string& model);

// A 2xx reply's body as a Response (text, finish_reason, usage, model), or an llm.format
// error saying what is wrong with it. Transport fields (latency, backend) are left unset.
[[nodiscard]] Result parse_chat_reply(std::string_view body);

}  // namespace nesy::llm::wire
