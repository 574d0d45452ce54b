#include "llm/chat_stream.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "llm/openai_wire.h"
#include "platform/http_error_body.h"

namespace nesy::llm::wire {

using nlohmann::json;

bool ChatStreamReader::fail(const char* code, std::string message) {
  if (error_.code.empty()) error_ = Error{code, std::move(message), 0, 0};
  return false;
}

bool ChatStreamReader::feed(std::string_view bytes) {
  if (!error_.code.empty()) return false;
  pending_.append(bytes);
  std::size_t start = 0;
  for (std::size_t nl = pending_.find('\n', start); nl != std::string::npos; nl = pending_.find('\n', start)) {
    std::string_view l(pending_.data() + start, nl - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    start = nl + 1;
    if (!line(l)) {
      pending_.clear();
      return false;
    }
  }
  pending_.erase(0, start);
  return true;
}

bool ChatStreamReader::line(std::string_view l) {
  if (l.empty()) return dispatch();
  if (l.front() == ':') return true;  // a comment: a keep-alive or a router's "processing"
  const std::size_t colon = l.find(':');
  const std::string_view field = l.substr(0, colon);
  std::string_view value = colon == std::string_view::npos ? std::string_view() : l.substr(colon + 1);
  if (!value.empty() && value.front() == ' ') value.remove_prefix(1);
  if (field == "data") {
    if (has_data_) data_ += '\n';
    data_.append(value);
    has_data_ = true;
  } else if (field == "event") {
    error_event_ = value == "error";
  }
  return true;  // id:, retry: and unknown fields are ignored, as the SSE rules say
}

bool ChatStreamReader::dispatch() {
  if (!has_data_) return true;
  const std::string data = std::move(data_);
  data_.clear();
  has_data_ = false;
  ++events_;
  if (data == "[DONE]") {
    done_ = true;
    return true;
  }
  const json chunk = json::parse(data, nullptr, /*allow_exceptions=*/false);
  if (chunk.is_discarded())
    return fail(kFormatError, fmt::format("stream event {} is not JSON ({} bytes)", events_, data.size()));
  if (error_event_ || (chunk.is_object() && chunk.contains("error")) || chunk.is_array()) {
    const std::string server = platform::server_error_message(data);
    return fail(kTransportError, "the server ended the stream with an error: " +
                                     (server.empty() ? std::string("(no message)") : server));
  }
  if (!chunk.is_object()) return fail(kFormatError, fmt::format("stream event {} is not a JSON object", events_));

  if (const auto model = chunk.find("model"); model != chunk.end() && model->is_string() && response_.model.empty())
    response_.model = *model;
  if (const auto usage = chunk.find("usage"); usage != chunk.end() && usage->is_object()) {
    response_.usage = read_usage(chunk, &response_.notes);
    usage_seen_ = response_.usage.reported;
  }
  const auto choices = chunk.find("choices");
  if (choices == chunk.end() || !choices->is_array() || choices->empty()) return true;
  const json& choice = (*choices)[0];
  if (!choice.is_object()) return true;
  if (const auto f = choice.find("finish_reason"); f != choice.end() && f->is_string()) response_.finish_reason = *f;
  const auto delta = choice.find("delta");
  if (delta == choice.end() || !delta->is_object()) return true;
  if (const auto r = delta->find("refusal"); r != delta->end() && r->is_string()) refusal_ += r->get<std::string>();
  std::string text;
  if (const auto c = delta->find("content"); c != delta->end()) text = content_text(*c);
  const std::string reasoning = reasoning_text(*delta);
  response_.text += text;
  response_.reasoning += reasoning;
  if ((!text.empty() || !reasoning.empty()) && on_delta_) on_delta_(text, reasoning);
  return true;
}

Result ChatStreamReader::finish() {
  if (error_.code.empty() && has_data_) (void)dispatch();  // a last event without its blank line
  Result r;
  if (!error_.code.empty()) {
    r.error = error_;
    return r;
  }
  if (!refusal_.empty()) {
    r.error = Error{kRefused, "the model refused: " + refusal_, 0, 0};
    return r;
  }
  if (!done_ && response_.finish_reason.empty()) {
    r.error = Error{kTransportError,
                    fmt::format("the stream broke off after {} events, before the reply finished ({} characters "
                                "received)",
                                events_, response_.text.size()),
                    0, 0};
    return r;
  }
  response_.usage.reported = usage_seen_;
  if (!usage_seen_) response_.usage = Usage{0, 0, 0, false};
  response_.streamed = true;
  r.response = std::move(response_);
  response_ = {};
  return r;
}

}  // namespace nesy::llm::wire
