#include "script/utf8.h"

namespace nesy::script::utf8 {

std::size_t code_points(std::string_view text) {
  std::size_t n = 0;
  for (const char c : text) n += is_lead(c) ? 1 : 0;
  return n;
}

void append(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

std::vector<std::size_t> offsets(std::string_view text) {
  std::vector<std::size_t> out;
  bool ascii = true;
  for (const char c : text) {
    if (static_cast<unsigned char>(c) >= 0x80) {
      ascii = false;
      break;
    }
  }
  if (ascii) return out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (is_lead(text[i])) out.push_back(i);
  }
  out.push_back(text.size());
  return out;
}

// The checks of CPython's UTF-8 decoder (Objects/stringlib/codecs.h): no overlong forms,
// no surrogates, nothing above U+10FFFF.
std::optional<DecodeError> validate(std::string_view text) {
  const auto at = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = at(i);
    if (b < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (b >= 0xC2 && b <= 0xDF) {
      len = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      len = 3;
      if (b == 0xE0) lo = 0xA0;
      if (b == 0xED) hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
      len = 4;
      if (b == 0xF0) lo = 0x90;
      if (b == 0xF4) hi = 0x8F;
    } else {
      return DecodeError{i, "invalid start byte"};
    }
    for (std::size_t k = 1; k < len; ++k) {
      if (i + k >= text.size()) return DecodeError{i, "unexpected end of data"};
      const unsigned char c = at(i + k);
      const bool ok = k == 1 ? (c >= lo && c <= hi) : (c & 0xC0) == 0x80;
      if (!ok) return DecodeError{i, "invalid continuation byte"};
    }
    i += len;
  }
  return std::nullopt;
}

std::optional<Surrogate> find_surrogate(std::string_view text) {
  std::size_t index = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!is_lead(text[i])) continue;
    if (static_cast<unsigned char>(text[i]) == 0xED && i + 2 < text.size() &&
        static_cast<unsigned char>(text[i + 1]) >= 0xA0) {
      const char32_t cp = ((0xED & 0x0F) << 12) | ((static_cast<unsigned char>(text[i + 1]) & 0x3F) << 6) |
                          (static_cast<unsigned char>(text[i + 2]) & 0x3F);
      return Surrogate{cp, index};
    }
    ++index;
  }
  return std::nullopt;
}

}  // namespace nesy::script::utf8
