#include "script/lexer.h"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <string>

#include "script/error.h"
#include "script/string_escapes.h"
#include "script/utf8.h"

namespace nesy::script {

namespace {

// CPython's own limits (Parser/tokenizer.h): MAXINDENT, "too many levels of indentation"
// (99 indented blocks); MAXLEVEL, "too many nested parentheses" (200 open brackets).
constexpr std::size_t kMaxIndentLevels = 100;
constexpr int kMaxBracketLevels = 200;

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || is_digit(c);
}

// Three-, two- and one-character operators, longest first.
constexpr std::string_view kOps3[] = {"**=", "//=", ">>=", "<<=", "..."};
constexpr std::string_view kOps2[] = {
    "**", "//", "==", "!=", "<=", ">=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "->", "<<", ">>", ":=", "@="};
constexpr std::string_view kOps1 = "+-*/%<>=()[]{},:.;@&|^~";

class Lexer {
 public:
  Lexer(std::string_view src, std::size_t max_string) : src_(src), max_string_(max_string) {}

  std::vector<Token> run() {
    indents_.push_back({0, 0});
    while (pos_ < src_.size()) {
      if (at_line_start_ && depth_ == 0) {
        if (!indentation()) continue;  // a blank or comment-only line
      }
      lex_one();
    }
    if (!tokens_.empty() && tokens_.back().kind != TokenKind::Newline && tokens_.back().kind != TokenKind::Dedent) {
      push(TokenKind::Newline, "", line_, column());
    }
    if (depth_ > 0) {
      throw ScriptError("SyntaxError", fmt::format("'{}' was never closed", bracket_char_), bracket_line_);
    }
    while (indents_.size() > 1) {
      indents_.pop_back();
      push(TokenKind::Dedent, "", line_, 1);
    }
    push(TokenKind::End, "", line_, column());
    return std::move(tokens_);
  }

 private:
  [[noreturn]] void fail(const std::string& message, int line = 0) const {
    throw ScriptError("SyntaxError", message, line > 0 ? line : line_);
  }

  int column() const { return static_cast<int>(pos_ - line_start_) + 1; }

  void push(TokenKind kind, std::string text, int line, int col) {
    Token t;
    t.kind = kind;
    t.text = std::move(text);
    t.line = line;
    t.column = col;
    tokens_.push_back(std::move(t));
  }

  // Measures the indentation at the start of a line and emits Indent/Dedent. Returns false
  // (having consumed the line) for blank and comment-only lines, which do not count.
  // CPython's rule: the width with tabs to multiples of 8 (`col`) and of 1 (`alt`) must order
  // the lines the same way, or the indentation depends on the tab size: TabError. A form feed
  // resets both to 0.
  bool indentation() {
    std::size_t col = 0;
    std::size_t alt = 0;
    while (pos_ < src_.size() && (src_[pos_] == ' ' || src_[pos_] == '\t' || src_[pos_] == '\f')) {
      if (src_[pos_] == ' ') {
        ++col;
        ++alt;
      } else if (src_[pos_] == '\t') {
        col = (col / 8 + 1) * 8;
        ++alt;
      } else {
        col = alt = 0;
      }
      ++pos_;
    }
    if (pos_ >= src_.size()) return false;
    const char c = src_[pos_];
    if (c == '#' || c == '\n') {
      while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
      if (pos_ < src_.size()) newline();
      return false;
    }
    at_line_start_ = false;
    const auto tab_error = [&] {
      throw ScriptError("TabError", "inconsistent use of tabs and spaces in indentation", line_);
    };
    if (col > indents_.back().col) {
      if (indents_.size() >= kMaxIndentLevels) {
        throw ScriptError("IndentationError", "too many levels of indentation", line_);
      }
      if (alt <= indents_.back().alt) tab_error();
      indents_.push_back({col, alt});
      push(TokenKind::Indent, "", line_, 1);
    } else {
      while (col < indents_.back().col) {
        indents_.pop_back();
        push(TokenKind::Dedent, "", line_, 1);
      }
      if (col != indents_.back().col) {
        throw ScriptError("IndentationError", "unindent does not match any outer indentation level", line_);
      }
      if (alt != indents_.back().alt) tab_error();
    }
    return true;
  }

  void newline() {
    ++pos_;
    ++line_;
    line_start_ = pos_;
  }

  void lex_one() {
    const char c = src_[pos_];
    if (c == ' ' || c == '\t' || c == '\f') {
      ++pos_;
      return;
    }
    if (c == '#') {
      while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
      return;
    }
    if (c == '\n') {
      if (depth_ == 0) {
        push(TokenKind::Newline, "", line_, column());
        at_line_start_ = true;
      }
      newline();
      return;
    }
    if (c == '\\') {
      if (pos_ + 1 < src_.size() && src_[pos_ + 1] == '\n') {
        ++pos_;
        newline();
        return;
      }
      fail("unexpected character after line continuation character");
    }
    if (c == '\0') fail("source code cannot contain null bytes");
    if (is_ident_start(c)) return name_or_string();
    if (is_digit(c) || (c == '.' && pos_ + 1 < src_.size() && is_digit(src_[pos_ + 1]))) return number();
    if (c == '"' || c == '\'') return string(false, false);
    operator_token();
  }

  void name_or_string() {
    const std::size_t start = pos_;
    const int col = column();
    while (pos_ < src_.size() && is_ident_char(src_[pos_])) ++pos_;
    std::string word(src_.substr(start, pos_ - start));
    // A string prefix: f, r, b, u and their combinations, directly followed by a quote.
    if (pos_ < src_.size() && (src_[pos_] == '"' || src_[pos_] == '\'') && word.size() <= 2) {
      bool f = false, r = false, b = false, ok = true;
      for (char p : word) {
        const char lower = static_cast<char>(p | 0x20);
        if (lower == 'f')
          f = true;
        else if (lower == 'r')
          r = true;
        else if (lower == 'b')
          b = true;
        else if (lower != 'u')
          ok = false;
      }
      if (ok) {
        if (b) fail("bytes literals are not supported in robot programs");
        return string(f, r, col);
      }
    }
    push(TokenKind::Name, std::move(word), line_, col);
  }

  void number() {
    const std::size_t start = pos_;
    const int col = column();
    std::string digits;
    bool is_float = false;
    int base = 10;
    if (src_[pos_] == '0' && pos_ + 1 < src_.size()) {
      const char x = static_cast<char>(src_[pos_ + 1] | 0x20);
      if (x == 'x' || x == 'o' || x == 'b') {
        base = x == 'x' ? 16 : x == 'o' ? 8 : 2;
        pos_ += 2;
      }
    }
    const auto take_digits = [&] {
      while (pos_ < src_.size() && (std::isxdigit(static_cast<unsigned char>(src_[pos_])) != 0 || src_[pos_] == '_')) {
        if (base == 10 && !is_digit(src_[pos_]) && src_[pos_] != '_') break;
        if (src_[pos_] != '_') digits += src_[pos_];
        ++pos_;
      }
    };
    take_digits();
    if (base == 10) {
      if (pos_ < src_.size() && src_[pos_] == '.') {
        is_float = true;
        digits += '.';
        ++pos_;
        take_digits();
      }
      if (pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E')) {
        std::size_t p = pos_ + 1;
        if (p < src_.size() && (src_[p] == '+' || src_[p] == '-')) ++p;
        if (p < src_.size() && is_digit(src_[p])) {
          is_float = true;
          digits += 'e';
          digits += src_.substr(pos_ + 1, p - pos_ - 1);
          pos_ = p;
          take_digits();
        }
      }
      if (pos_ < src_.size() && (src_[pos_] == 'j' || src_[pos_] == 'J')) {
        fail("complex numbers are not supported in robot programs");
      }
    }
    if (pos_ < src_.size() && is_ident_start(src_[pos_])) fail("invalid decimal literal");
    if (digits.empty() || digits == ".") fail("invalid syntax");
    Token t;
    t.line = line_;
    t.column = col;
    t.text = std::string(src_.substr(start, pos_ - start));
    errno = 0;
    if (is_float) {
      t.kind = TokenKind::Float;
      t.float_value = std::strtod(digits.c_str(), nullptr);
    } else {
      t.kind = TokenKind::Int;
      const unsigned long long v = std::strtoull(digits.c_str(), nullptr, base);
      if (errno == ERANGE || v > static_cast<unsigned long long>(std::numeric_limits<std::int64_t>::max())) {
        throw ScriptError("OverflowError", "integer literal is too large for a robot program (64-bit)", line_);
      }
      t.int_value = static_cast<std::int64_t>(v);
    }
    tokens_.push_back(std::move(t));
  }

  void string(bool f, bool raw, int col = 0) {
    if (col == 0) col = column();
    const int start_line = line_;
    const char quote = src_[pos_];
    const bool triple = pos_ + 2 < src_.size() && src_[pos_ + 1] == quote && src_[pos_ + 2] == quote;
    pos_ += triple ? 3 : 1;
    std::string value;
    std::size_t chars = 0;     // code points in `value`: the budget counts what len() counts
    std::size_t counted = 0;   // bytes of `value` already counted
    std::size_t position = 0;  // CPython's position in the literal, for escape errors
    std::string escape_error;  // reported once the literal is closed, on its last line, as CPython does
    while (true) {
      if (pos_ >= src_.size() || (!triple && src_[pos_] == '\n')) {
        fail(fmt::format("unterminated {}string literal (detected at line {})", triple ? "triple-quoted " : "", line_),
             start_line);
      }
      const char c = src_[pos_];
      if (c == quote && (!triple || (pos_ + 2 < src_.size() && src_[pos_ + 1] == quote && src_[pos_ + 2] == quote))) {
        pos_ += triple ? 3 : 1;
        break;
      }
      for (; counted < value.size(); ++counted) chars += utf8::is_lead(value[counted]) ? 1 : 0;
      if (chars >= max_string_) {
        throw ScriptError(
            "RuntimeError",
            fmt::format("string length budget exceeded: a string literal longer than {} characters", max_string_),
            start_line);
      }
      if (c == '\n') {
        value += c;
        ++position;
        newline();
        continue;
      }
      if (c == '\\' && pos_ + 1 < src_.size()) {
        if (src_[pos_ + 1] == '\n') {
          // A backslash-newline: the raw string keeps both, the plain one neither.
          if (raw) value += "\\\n";
          position += 2;
          ++pos_;
          newline();
          continue;
        }
        if (raw) {
          // The backslash and the character after it (a quote does not end the literal).
          value += c;
          ++pos_;
          ++position;
        } else {
          EscapeResult e = decode_escape(src_.substr(pos_), position, quote, value);
          if (!e.error.empty() && escape_error.empty()) escape_error = std::move(e.error);
          pos_ += e.length;
          position += e.length;
          continue;
        }
      }
      // CPython counts a non-ASCII character as the ten bytes of its \UXXXXXXXX form.
      const auto byte = static_cast<unsigned char>(src_[pos_]);
      position += byte < 0x80 ? 1 : utf8::is_lead(src_[pos_]) ? 10 : 0;
      if (f && src_[pos_] == '}') position = 0;  // f-string literal parts are decoded one by one
      value += src_[pos_++];
    }
    if (!escape_error.empty()) fail(escape_error);
    Token t;
    t.kind = TokenKind::String;
    t.text = std::move(value);
    t.line = start_line;
    t.column = col;
    t.fstring = f;
    tokens_.push_back(std::move(t));
  }

  void operator_token() {
    const int col = column();
    const std::string_view rest = src_.substr(pos_);
    for (std::string_view op : kOps3) {
      if (rest.substr(0, 3) == op) return emit_op(op, col);
    }
    for (std::string_view op : kOps2) {
      if (rest.substr(0, 2) == op) return emit_op(op, col);
    }
    if (kOps1.find(rest[0]) != std::string_view::npos) return emit_op(rest.substr(0, 1), col);
    invalid_character();
  }

  void emit_op(std::string_view op, int col) {
    pos_ += op.size();
    if (op == "(" || op == "[" || op == "{") {
      if (depth_ >= kMaxBracketLevels) fail("too many nested parentheses");
      if (depth_ == 0) {
        bracket_char_ = op[0];
        bracket_line_ = line_;
      }
      ++depth_;
    } else if (op == ")" || op == "]" || op == "}") {
      if (depth_ == 0) fail(fmt::format("unmatched '{}'", op));
      --depth_;
    }
    push(TokenKind::Op, std::string(op), line_, col);
  }

  // CPython: "invalid character '€' (U+20AC)"; ASCII punctuation it does not know
  // ('$', '?', '`') is plain "invalid syntax".
  [[noreturn]] void invalid_character() {
    const auto byte = static_cast<unsigned char>(src_[pos_]);
    if (byte < 0x80) {
      if (byte < 0x20 || byte == 0x7F) fail(fmt::format("invalid non-printable character U+{:04X}", byte));
      fail("invalid syntax");
    }
    // Decode one UTF-8 sequence for the message.
    const int len = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC0 ? 2 : 1;
    unsigned cp = len == 1 ? byte : byte & (0x7F >> len);
    bool valid = len > 1 && pos_ + static_cast<std::size_t>(len) <= src_.size();
    for (int i = 1; valid && i < len; ++i) {
      const auto b = static_cast<unsigned char>(src_[pos_ + static_cast<std::size_t>(i)]);
      if ((b & 0xC0) != 0x80) valid = false;
      cp = (cp << 6) | (b & 0x3F);
    }
    if (!valid) fail(fmt::format("invalid UTF-8 byte 0x{:02x} in the program", byte));
    fail(fmt::format("invalid character '{}' (U+{:04X})", src_.substr(pos_, static_cast<std::size_t>(len)), cp));
  }

  std::string_view src_;
  std::size_t max_string_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
  int depth_ = 0;  // open brackets: newlines inside them do not end the line
  char bracket_char_ = '(';
  int bracket_line_ = 1;
  bool at_line_start_ = true;
  struct Indent {
    std::size_t col = 0;  // tabs to multiples of 8
    std::size_t alt = 0;  // tabs as one column
  };
  std::vector<Indent> indents_;
  std::vector<Token> tokens_;
};

}  // namespace

namespace {

// CPython refuses a program that is not UTF-8 before tokenizing it; so do we, at the byte.
void check_utf8(std::string_view source) {
  const auto bad = utf8::validate(source);
  if (!bad) return;
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < bad->offset; ++i) {
    if (source[i] == '\r' && i + 1 < bad->offset && source[i + 1] == '\n') ++i;
    if (source[i] == '\n' || source[i] == '\r') {
      ++line;
      line_start = i + 1;
    }
  }
  const std::size_t column = utf8::code_points(source.substr(line_start, bad->offset - line_start)) + 1;
  throw ScriptError("SyntaxError",
                    fmt::format("(unicode error) 'utf-8' codec can't decode byte 0x{:02x} in column {}: {}",
                                static_cast<unsigned char>(source[bad->offset]), column, bad->reason),
                    line);
}

// Python reads "\r\n" and a lone "\r" as "\n" (universal newlines), in strings too.
std::string universal_newlines(std::string_view source) {
  std::string out;
  out.reserve(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (source[i] != '\r') {
      out += source[i];
      continue;
    }
    out += '\n';
    if (i + 1 < source.size() && source[i + 1] == '\n') ++i;
  }
  return out;
}

}  // namespace

std::vector<Token> tokenize(std::string_view source, std::size_t max_string_length) {
  if (source.starts_with("\xEF\xBB\xBF")) source.remove_prefix(3);  // a UTF-8 BOM, skipped as CPython does
  check_utf8(source);
  if (source.find('\r') == std::string_view::npos) return Lexer(source, max_string_length).run();
  const std::string text = universal_newlines(source);
  return Lexer(text, max_string_length).run();
}

}  // namespace nesy::script
