#pragma once

// Strings of the sandbox are UTF-8 bytes, but Python counts, indexes and slices them in code
// points: these helpers do that arithmetic. A lone surrogate from a "\ud800" escape is kept as
// its three-byte form (as CPython keeps it in a str), so it counts as one code point too.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nesy::script::utf8 {

// A lead byte (or ASCII): the first byte of a code point.
inline bool is_lead(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
}

// The number of code points in well-formed text.
std::size_t code_points(std::string_view text);

// Appends `cp` (up to U+10FFFF; surrogates as their three-byte form).
void append(std::string& out, char32_t cp);

// The byte offset where each code point starts, plus text.size() at the end; empty for
// all-ASCII text (then code point i is byte i).
std::vector<std::size_t> offsets(std::string_view text);

// Why `text` is not UTF-8, worded like CPython's codec ("invalid start byte",
// "invalid continuation byte", "unexpected end of data"), and the offending byte's offset.
struct DecodeError {
  std::size_t offset = 0;
  const char* reason = "";
};
std::optional<DecodeError> validate(std::string_view text);

// The first surrogate code point (U+D800..U+DFFF) in `text` and its code point index.
struct Surrogate {
  char32_t cp = 0;
  std::size_t index = 0;
};
std::optional<Surrogate> find_surrogate(std::string_view text);

}  // namespace nesy::script::utf8
