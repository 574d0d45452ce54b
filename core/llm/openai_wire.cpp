#include "llm/openai_wire.h"

#include <absl/strings/escaping.h>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "pddl/utf8.h"
#include "platform/http_error_body.h"

namespace nesy::llm::wire {
namespace {

using nlohmann::json;

json content_of(const Message& message) {
  if (message.images.empty()) return message.text;
  json parts = json::array();
  if (!message.text.empty()) parts.push_back({{"type", "text"}, {"text", message.text}});
  for (const Image& image : message.images) {
    const std::string url = "data:" + image.mime_type + ";base64," + absl::Base64Escape(image.bytes);
    parts.push_back({{"type", "image_url"}, {"image_url", {{"url", url}}}});
  }
  return parts;
}

Result format_error(std::string message) {
  Result r;
  r.error = Error{kFormatError, std::move(message), 0, 0};
  return r;
}

int token_count(const json& usage, const char* key) {
  const auto it = usage.find(key);
  return it != usage.end() && it->is_number_integer() ? it->get<int>() : 0;
}

}  // namespace

const char* role_name(Role role) {
  switch (role) {
    case Role::System:
      return "system";
    case Role::User:
      return "user";
    case Role::Assistant:
      return "assistant";
  }
  return "user";
}

std::string chat_request_body(const Request& request, const std::string& model) {
  json messages = json::array();
  for (const Message& m : request.messages)
    messages.push_back({{"role", role_name(m.role)}, {"content", content_of(m)}});
  json body = {{"model", model},
               {"messages", std::move(messages)},
               {"temperature", request.temperature},
               {"max_tokens", request.max_tokens}};
  if (!request.stop.empty()) body["stop"] = request.stop;
  if (request.json_mode) body["response_format"] = {{"type", "json_object"}};
  // Invalid UTF-8 in a prompt is replaced rather than thrown on: the prompt came from a
  // file or an operator, and U+FFFD is what a server would have made of it anyway.
  return body.dump(-1, ' ', false, json::error_handler_t::replace);
}

Result parse_chat_reply(std::string_view body) {
  // Checked before parsing, so the error names the real problem; nlohmann would report
  // it as a generic syntax error.
  if (const std::size_t bad = pddl::first_invalid_utf8(body); bad != std::string_view::npos)
    return format_error(fmt::format("reply is not valid UTF-8 (byte {} of {})", bad, body.size()));
  const json reply = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (reply.is_discarded()) {
    return format_error(body.empty()
                            ? std::string("reply is empty")
                            : fmt::format("reply is not valid JSON ({} bytes; truncated or not JSON)", body.size()));
  }
  if (!reply.is_object()) return format_error("reply is not a JSON object");
  if (const std::string server = platform::server_error_message(body); !server.empty() && !reply.contains("choices"))
    return format_error("server reported an error: " + server);

  const auto choices = reply.find("choices");
  if (choices == reply.end() || !choices->is_array() || choices->empty()) return format_error("reply has no choices");
  const json& choice = (*choices)[0];
  if (!choice.is_object()) return format_error("reply's first choice is not an object");

  Response response;
  if (const auto f = choice.find("finish_reason"); f != choice.end() && f->is_string()) response.finish_reason = *f;

  const auto message = choice.find("message");
  if (message == choice.end() || !message->is_object()) return format_error("reply's first choice has no message");
  const auto content = message->find("content");
  if (content != message->end() && content->is_string()) {
    response.text = *content;
  } else if (content != message->end() && content->is_array()) {
    // Some servers answer in content parts, as requests may be sent.
    for (const json& part : *content) {
      if (part.is_object() && part.value("type", "") == "text" && part.contains("text") && part["text"].is_string())
        response.text += part["text"].get<std::string>();
    }
  } else {
    return format_error(fmt::format("reply has no message text (finish_reason: {})",
                                    response.finish_reason.empty() ? "none" : response.finish_reason));
  }

  if (const auto usage = reply.find("usage"); usage != reply.end() && usage->is_object()) {
    response.usage.prompt_tokens = token_count(*usage, "prompt_tokens");
    response.usage.completion_tokens = token_count(*usage, "completion_tokens");
  }
  if (const auto m = reply.find("model"); m != reply.end() && m->is_string()) response.model = *m;

  Result r;
  r.response = std::move(response);
  return r;
}

}  // namespace nesy::llm::wire
