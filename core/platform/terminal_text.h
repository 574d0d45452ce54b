#pragma once

// Text from outside (a model's reply, a server's words) made safe to print on a terminal:
// control characters would act on it — ESC [2J clears the screen, ESC ] 52 writes the
// clipboard, BEL rings, a C1 CSI (U+009B) starts a sequence as ESC [ does, CR overwrites
// the line — so each is shown as '?', as are bytes that are not UTF-8. Newlines and tabs
// stay. A streamed reply arrives in pieces that may split a character: TerminalText holds
// an incomplete sequence until the next piece.

#include <string>
#include <string_view>

namespace nesy::platform {

class TerminalText {
 public:
  // The printable form of `piece`, minus a trailing incomplete UTF-8 sequence kept for later.
  [[nodiscard]] std::string feed(std::string_view piece);
  // What is left at the end ('?' for an incomplete sequence).
  [[nodiscard]] std::string finish();

 private:
  std::string pending_;
};

// The whole text at once.
[[nodiscard]] std::string terminal_safe(std::string_view text);

}  // namespace nesy::platform
