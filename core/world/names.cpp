#include "world/names.h"

#include <fmt/format.h>

#include <array>

#include "pddl/lexer.h"

namespace nesy::world {

namespace {

bool letter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

bool name_char(char c) {
  return letter(c) || (c >= '0' && c <= '9') || c == '-' || c == '_';
}

// The bare words of the PDDL grammar that may stand where a name does: formula heads,
// typed-list words and the define form's own.
constexpr std::array<std::string_view, 12> kReserved = {"and",  "or",     "not",    "imply",  "exists", "forall",
                                                        "when", "either", "object", "define", "domain", "problem"};

// The length of the control character at the start of `s` (1 for C0 and DEL, 2 for a C1
// in UTF-8: U+0080…U+009F, which terminals read as escape sequences too), 0 for none.
std::size_t control_length(std::string_view s) {
  const auto c = static_cast<unsigned char>(s[0]);
  if (c < 0x20 || c == 0x7f) return 1;
  if (c == 0xc2 && s.size() > 1 && static_cast<unsigned char>(s[1]) >= 0x80 && static_cast<unsigned char>(s[1]) <= 0x9f)
    return 2;
  return 0;
}

std::string control_code(std::string_view s, std::size_t length) {
  if (length == 1) return fmt::format("\\x{:02x}", static_cast<unsigned char>(s[0]));
  return fmt::format("\\u{:04x}", static_cast<unsigned>(static_cast<unsigned char>(s[1])));
}

}  // namespace

std::string shown(std::string_view text, std::size_t max) {
  bool cut = false;
  if (text.size() > max) {
    std::size_t end = max;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xc0) == 0x80) --end;  // not inside a character
    text = text.substr(0, end);
    cut = true;
  }
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (const std::size_t n = control_length(text.substr(i)); n > 0) {
      out += control_code(text.substr(i), n);
      i += n;
    } else {
      out += text[i++];
    }
  }
  return cut ? out + "…" : out;
}

std::string pddl_name_problem(std::string_view name) {
  constexpr const char* kRule = "a PDDL name starts with an ASCII letter and goes on with letters, digits, '-' and '_'";
  if (name.empty()) return std::string("an empty name: ") + kRule;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (i == 0 ? letter(name[0]) : name_char(name[i])) continue;
    const std::size_t n = control_length(name.substr(i));
    const std::string what = n > 0 ? "the control character " + control_code(name.substr(i), n)
                             : static_cast<unsigned char>(name[i]) >= 0x80 ? std::string("a non-ASCII character")
                                                                           : fmt::format("'{}'", name[i]);
    return fmt::format("'{}' is not a PDDL name (it {} {}): {}", shown(name), i == 0 ? "starts with" : "has", what,
                       kRule);
  }
  const std::string lower = pddl::lowercase(name);
  for (std::string_view word : kReserved) {
    if (lower == word)
      return fmt::format("'{}' is a word of the PDDL grammar and cannot name a thing of the scene", name);
  }
  return {};
}

std::string text_problem(std::string_view text, bool multiline) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (multiline && (text[i] == '\n' || text[i] == '\t')) continue;
    if (const std::size_t n = control_length(text.substr(i)); n > 0)
      return fmt::format("'{}' has a control character ({}): text here goes into prompts and messages", shown(text),
                         control_code(text.substr(i), n));
  }
  return {};
}

}  // namespace nesy::world
