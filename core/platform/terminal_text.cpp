#include "platform/terminal_text.h"

#include <cstddef>
#include <utility>

namespace nesy::platform {
namespace {

// Length of the UTF-8 sequence a lead byte starts (0: not a lead byte).
std::size_t sequence_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

bool is_continuation(unsigned char c) {
  return (c & 0xC0) == 0x80;
}

// A complete, well-formed sequence at `s` of length `n` (no overlong forms, no surrogates).
bool well_formed(std::string_view s, std::size_t n) {
  for (std::size_t i = 1; i < n; ++i) {
    if (!is_continuation(static_cast<unsigned char>(s[i]))) return false;
  }
  const auto b0 = static_cast<unsigned char>(s[0]);
  const auto b1 = static_cast<unsigned char>(s[1]);
  if (n == 3 && b0 == 0xE0 && b1 < 0xA0) return false;   // overlong
  if (n == 3 && b0 == 0xED && b1 >= 0xA0) return false;  // a surrogate
  if (n == 4 && b0 == 0xF0 && b1 < 0x90) return false;   // overlong
  if (n == 4 && b0 == 0xF4 && b1 >= 0x90) return false;  // past U+10FFFF
  return true;
}

}  // namespace

std::string TerminalText::feed(std::string_view piece) {
  std::string text = std::move(pending_);
  pending_.clear();
  text.append(piece);
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      out += (c < 0x20 && c != '\n' && c != '\t') || c == 0x7F ? '?' : static_cast<char>(c);
      ++i;
      continue;
    }
    const std::size_t n = sequence_length(c);
    if (n == 0) {
      out += '?';
      ++i;
      continue;
    }
    if (i + n > text.size()) {
      // Possibly completed by the next piece, if what is here so far could start one.
      bool could_continue = true;
      for (std::size_t k = i + 1; k < text.size(); ++k) {
        could_continue = could_continue && is_continuation(static_cast<unsigned char>(text[k]));
      }
      if (could_continue) {
        pending_ = text.substr(i);
        return out;
      }
      out += '?';
      ++i;
      continue;
    }
    const std::string_view sequence(text.data() + i, n);
    if (!well_formed(sequence, n)) {
      out += '?';
      ++i;
      continue;
    }
    // C1 controls (U+0080..U+009F, two bytes C2 80..C2 9F) act like ESC sequences.
    if (n == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
      out += '?';
    } else {
      out.append(sequence);
    }
    i += n;
  }
  return out;
}

std::string TerminalText::finish() {
  std::string out = pending_.empty() ? "" : "?";
  pending_.clear();
  return out;
}

std::string terminal_safe(std::string_view text) {
  TerminalText t;
  std::string out = t.feed(text);
  return out + t.finish();
}

}  // namespace nesy::platform
