#include "llm/openai_wire.h"

#include <absl/strings/escaping.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

#include "pddl/utf8.h"
#include "platform/http_error_body.h"

namespace nesy::llm::wire {
namespace {

using nlohmann::json;

json content_of(const Message& message, const std::string& detail) {
  if (message.images.empty()) return message.text;
  json parts = json::array();
  if (!message.text.empty()) parts.push_back({{"type", "text"}, {"text", message.text}});
  for (const Image& image : message.images) {
    json url = {{"url", "data:" + image.mime_type + ";base64," + absl::Base64Escape(image.bytes)}};
    if (!detail.empty()) url["detail"] = detail;
    parts.push_back({{"type", "image_url"}, {"image_url", std::move(url)}});
  }
  return parts;
}

Result format_error(std::string message) {
  Result r;
  r.error = Error{kFormatError, std::move(message), 0, 0};
  return r;
}

// A count the server left out is 0; one it cannot mean (negative, fractional, past a
// billion — a number past 64 bits arrives as a float) is no count: nullopt.
std::optional<int> token_count(const json& usage, const char* key) {
  const auto it = usage.find(key);
  if (it == usage.end() || it->is_null()) return 0;
  if (it->is_number_unsigned()) {
    const auto n = it->get<std::uint64_t>();
    return n <= kMaxTokenCount ? std::optional<int>(static_cast<int>(n)) : std::nullopt;
  }
  return std::nullopt;  // negative, a float, a string, ...
}

Result refused(std::string text) {
  Result r;
  r.error = Error{kRefused, "the model refused: " + (text.empty() ? std::string("(no reason given)") : text), 0, 0};
  return r;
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

std::string chat_request_body(const Request& request, const std::string& model, const WireParameters& p) {
  json messages = json::array();
  for (const Message& m : request.messages)
    messages.push_back({{"role", role_name(m.role)}, {"content", content_of(m, p.image_detail)}});
  json body = {{"model", model}, {"messages", std::move(messages)}};
  if (p.send_temperature) body["temperature"] = request.temperature;
  if (p.send_token_limit) body[p.max_completion_tokens ? "max_completion_tokens" : "max_tokens"] = p.token_limit;
  if (!p.reasoning_effort.empty()) body["reasoning_effort"] = p.reasoning_effort;
  if (!request.stop.empty()) body["stop"] = request.stop;
  if (p.json_mode) body["response_format"] = {{"type", "json_object"}};
  if (p.stream) {
    body["stream"] = true;
    if (p.stream_usage) body["stream_options"] = {{"include_usage", true}};
  }
  // Invalid UTF-8 in a prompt is replaced rather than thrown on: the prompt came from a
  // file or an operator, and U+FFFD is what a server would have made of it anyway.
  return body.dump(-1, ' ', false, json::error_handler_t::replace);
}

Usage read_usage(const json& reply, std::vector<std::string>* notes) {
  Usage usage;
  const auto u = reply.find("usage");
  if (u == reply.end() || !u->is_object()) {
    usage.reported = false;
    return usage;
  }
  const std::optional<int> prompt = token_count(*u, "prompt_tokens");
  const std::optional<int> completion = token_count(*u, "completion_tokens");
  std::optional<int> reasoning = 0;
  if (const auto details = u->find("completion_tokens_details"); details != u->end() && details->is_object())
    reasoning = token_count(*details, "reasoning_tokens");
  if (!prompt || !completion || !reasoning) {
    // Printed as "-5 tokens" or summed into a bill, a figure like that would be a lie.
    if (notes != nullptr) {
      notes->push_back(
          fmt::format("the server's token counts are impossible (negative, fractional or over {}): "
                      "tokens unknown",
                      kMaxTokenCount));
    }
    return Usage{0, 0, 0, false};
  }
  usage.prompt_tokens = *prompt;
  usage.completion_tokens = *completion;
  usage.reasoning_tokens = std::min(*reasoning, usage.completion_tokens);
  return usage;
}

std::string content_text(const json& content) {
  if (content.is_string()) return content.get<std::string>();
  std::string text;
  if (!content.is_array()) return text;
  // Some servers answer in content parts, as requests may be sent.
  for (const json& part : content) {
    if (!part.is_object()) continue;
    const auto t = part.find("text");
    const std::string type = part.value("type", "text");
    if ((type == "text" || type == "output_text") && t != part.end() && t->is_string()) text += t->get<std::string>();
  }
  return text;
}

std::string reasoning_text(const json& message) {
  for (const char* key : {"reasoning_content", "reasoning"}) {
    if (const auto it = message.find(key); it != message.end() && it->is_string()) return it->get<std::string>();
  }
  return {};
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
  if (!reply.is_object()) {
    if (const std::string server = platform::server_error_message(body); !server.empty())
      return format_error("server reported an error: " + server);
    return format_error("reply is not a JSON object");
  }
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
  if (const auto refusal = message->find("refusal"); refusal != message->end() && refusal->is_string())
    return refused(refusal->get<std::string>());
  const auto content = message->find("content");
  if (content != message->end() && (content->is_string() || content->is_array())) {
    response.text = content_text(*content);
  } else {
    return format_error(fmt::format("reply has no message text (finish_reason: {})",
                                    response.finish_reason.empty() ? "none" : response.finish_reason));
  }
  response.reasoning = reasoning_text(*message);
  response.usage = read_usage(reply, &response.notes);
  if (const auto m = reply.find("model"); m != reply.end() && m->is_string()) response.model = *m;

  Result r;
  r.response = std::move(response);
  return r;
}

}  // namespace nesy::llm::wire
