#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "pddl/diagnostic.h"
#include "pddl/source_range.h"

namespace nesy::pddl {

enum class TokenKind : unsigned char { LParen, RParen, Name, Variable, Keyword, Number, End };

[[nodiscard]] std::string_view describe(TokenKind kind);

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;  // a view into the lexer's source text; names keep their case
  SourceRange range;
};

// Turns PDDL text into tokens on demand (it never materialises a token array, so 100 MB
// of '(' costs no more memory than the text itself). Characters that cannot appear in
// PDDL are reported once per run and skipped, so the parser sees the rest of the text:
// `(on a, b)` gives one diagnostic about the comma and still parses as `(on a b)`.
class Lexer {
 public:
  Lexer(std::string_view text, std::string file, Diagnostics& diagnostics);

  [[nodiscard]] Token next();

  // Called with the text after ';' for every comment (plan files read "; cost = N").
  void set_comment_handler(std::function<void(std::string_view, SourceRange)> handler) {
    on_comment_ = std::move(handler);
  }

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::string_view text() const { return text_; }
  [[nodiscard]] SourcePos position() const { return pos_at(pos_); }
  // Moves forward to `offset` without producing tokens or diagnostics (the parser has
  // already reported what lies between, e.g. prose before '(define').
  void skip_to(std::size_t offset);

 private:
  [[nodiscard]] SourcePos pos_at(std::size_t offset) const;
  [[nodiscard]] SourceRange range(std::size_t begin, std::size_t end) const;
  void skip_comment();
  void skip_line();
  void skip_invalid();
  void newline();

  std::string_view text_;
  std::string file_;
  Diagnostics& diagnostics_;
  std::function<void(std::string_view, SourceRange)> on_comment_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  std::uint32_t line_ = 1;
};

// Lower-cases ASCII letters: PDDL names and keywords are case-insensitive.
[[nodiscard]] std::string lowercase(std::string_view text);

}  // namespace nesy::pddl
