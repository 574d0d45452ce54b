#pragma once

// A streamed chat-completions reply (server-sent events, `stream: true`) read as it
// arrives: each `data:` event's delta handed on at once, the whole reply assembled, and a
// stream that ends without finishing told apart from one that finished. Comments
// (OpenRouter's ": OPENROUTER PROCESSING"), CRLF line ends, chunks without choices (Azure's
// prompt filter results, the final usage chunk) and `usage: null` on every chunk are all
// read as OpenAI-compatible servers send them. No transport here: bytes in, deltas out.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "llm/chat.h"

namespace nesy::llm::wire {

class ChatStreamReader {
 public:
  // Called for every delta that carries text or reasoning, in order.
  using OnDelta = std::function<void(const std::string& text, const std::string& reasoning)>;
  explicit ChatStreamReader(OnDelta on_delta) : on_delta_(std::move(on_delta)) {}

  // The next bytes of the body, cut anywhere. False once the stream has said something
  // that ends it (an error event, an event that is not JSON): error() says what.
  bool feed(std::string_view bytes);
  // Whether any event has been read (a body that is not an event stream has none).
  [[nodiscard]] bool saw_events() const { return events_ > 0; }
  [[nodiscard]] const Error& error() const { return error_; }

  // The transfer ended without a transport error: the reply, or why it is not one — a
  // stream that stopped before `[DONE]` or a finish_reason broke off (llm.transport), a
  // refusal (llm.refused), an error event.
  [[nodiscard]] Result finish();

 private:
  bool line(std::string_view line);
  bool dispatch();
  bool fail(const char* code, std::string message);

  OnDelta on_delta_;
  std::string pending_;  // an incomplete line
  std::string data_;     // the current event's data lines
  bool has_data_ = false;
  bool error_event_ = false;  // "event: error"
  std::size_t events_ = 0;
  bool done_ = false;
  Error error_;
  Response response_;
  std::string refusal_;
  bool usage_seen_ = false;
};

}  // namespace nesy::llm::wire
