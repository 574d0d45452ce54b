#pragma once

// The tokens of a robot program, as Python's tokenizer produces them: indentation becomes
// explicit Indent/Dedent tokens and logical lines end in Newline.

#include <cstdint>
#include <string>

namespace nesy::script {

enum class TokenKind { Name, Int, Float, String, Op, Newline, Indent, Dedent, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;  // Name/Op: the spelling; String: the decoded value
  int line = 0;
  int column = 0;  // 1-based, in bytes
  std::int64_t int_value = 0;
  double float_value = 0;
  bool fstring = false;  // String: an f-string; `text` still holds its {fields}
};

}  // namespace nesy::script
