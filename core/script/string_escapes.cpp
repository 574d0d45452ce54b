#include "script/string_escapes.h"

#include <fmt/format.h>

#include "script/utf8.h"

namespace nesy::script {

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// CPython's wording: "(unicode error) 'unicodeescape' codec can't decode bytes in position
// 2-5: truncated \uXXXX escape", the range covering the backslash to the last byte read.
std::string codec_error(std::size_t position, std::size_t length, std::string_view reason) {
  return fmt::format("(unicode error) 'unicodeescape' codec can't decode bytes in position {}-{}: {}", position,
                     position + length - 1, reason);
}

}  // namespace

EscapeResult decode_escape(std::string_view text, std::size_t position, char quote, std::string& out) {
  if (text.size() < 2) {
    out += '\\';
    return {1, {}};
  }
  const char e = text[1];
  const auto simple = [&](char c) {
    out += c;
    return EscapeResult{2, {}};
  };
  switch (e) {
    case '\\':
      return simple('\\');
    case '\'':
      return simple('\'');
    case '"':
      return simple('"');
    case 'a':
      return simple('\a');
    case 'b':
      return simple('\b');
    case 'f':
      return simple('\f');
    case 'n':
      return simple('\n');
    case 'r':
      return simple('\r');
    case 't':
      return simple('\t');
    case 'v':
      return simple('\v');
    default:
      break;
  }
  if (e >= '0' && e <= '7') {
    // Up to three octal digits; values above 0o377 are still chr(value) in 3.11 (with a warning).
    char32_t v = 0;
    std::size_t n = 1;
    while (n < 4 && n < text.size() && text[n] >= '0' && text[n] <= '7') {
      v = v * 8 + static_cast<char32_t>(text[n] - '0');
      ++n;
    }
    utf8::append(out, v);
    return {n, {}};
  }
  if (e == 'x' || e == 'u' || e == 'U') {
    const std::size_t digits = e == 'x' ? 2 : e == 'u' ? 4 : 8;
    char32_t v = 0;
    std::size_t n = 0;
    while (n < digits && 2 + n < text.size() && hex_value(text[2 + n]) >= 0) {
      v = v * 16 + static_cast<char32_t>(hex_value(text[2 + n]));
      ++n;
    }
    if (n < digits) {
      const char* what = e == 'x'   ? "truncated \\xXX escape"
                         : e == 'u' ? "truncated \\uXXXX escape"
                                    : "truncated \\UXXXXXXXX escape";
      return {2 + n, codec_error(position, 2 + n, what)};
    }
    if (v > 0x10FFFF) return {2 + n, codec_error(position, 2 + n, "illegal Unicode character")};
    utf8::append(out, v);
    return {2 + n, {}};
  }
  if (e == 'N') {
    // The braces as CPython checks them; a well-formed name is then refused, not looked up.
    std::size_t n = 2;
    if (n < text.size() && text[n] == '{') {
      std::size_t close = n + 1;
      while (close < text.size() && text[close] != '}' && text[close] != quote && text[close] != '\n') ++close;
      const bool closed = close < text.size() && text[close] == '}';
      if (closed && close > n + 1) {
        return {close + 1,
                "\\N{...} escapes (Unicode character names) are not supported in robot programs; "
                "write the character as \\uXXXX"};
      }
      n = closed ? close + 1 : close;
    }
    return {n, codec_error(position, n, "malformed \\N character escape")};
  }
  // An unknown escape stays as written: backslash and the character (all its bytes).
  std::size_t n = 2;
  while (n < text.size() && !utf8::is_lead(text[n])) ++n;
  out.append(text.substr(0, n));
  return {n, {}};
}

}  // namespace nesy::script
