#include "script/lexer.h"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <string>

#include "script/error.h"

namespace nesy::script {

namespace {

// CPython's own limit ("too many levels of indentation") and our parser's nesting bound.
constexpr std::size_t kMaxIndentLevels = 100;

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
    indents_.push_back(0);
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
  bool indentation() {
    std::size_t width = 0;
    while (pos_ < src_.size() && (src_[pos_] == ' ' || src_[pos_] == '\t' || src_[pos_] == '\f')) {
      width = src_[pos_] == '\t' ? (width / 8 + 1) * 8 : width + 1;
      ++pos_;
    }
    if (pos_ >= src_.size()) return false;
    const char c = src_[pos_];
    if (c == '#' || c == '\n' || c == '\r') {
      while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
      if (pos_ < src_.size()) newline();
      return false;
    }
    at_line_start_ = false;
    if (width > indents_.back()) {
      if (indents_.size() >= kMaxIndentLevels) {
        throw ScriptError("IndentationError", "too many levels of indentation", line_);
      }
      indents_.push_back(width);
      push(TokenKind::Indent, "", line_, 1);
    } else {
      while (width < indents_.back()) {
        indents_.pop_back();
        push(TokenKind::Dedent, "", line_, 1);
      }
      if (width != indents_.back()) {
        throw ScriptError("IndentationError", "unindent does not match any outer indentation level", line_);
      }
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
    if (c == ' ' || c == '\t' || c == '\f' || c == '\r') {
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
      std::size_t next = pos_ + 1;
      if (next < src_.size() && src_[next] == '\r') ++next;
      if (next < src_.size() && src_[next] == '\n') {
        pos_ = next;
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
      if (value.size() >= max_string_) {
        throw ScriptError(
            "RuntimeError",
            fmt::format("string length budget exceeded: a string literal longer than {} characters", max_string_),
            start_line);
      }
      if (c == '\n') {
        value += c;
        newline();
        continue;
      }
      if (c == '\\' && !raw && pos_ + 1 < src_.size()) {
        escape(value);
        continue;
      }
      if (c == '\\' && raw && pos_ + 1 < src_.size()) {
        value += c;
        ++pos_;
        if (src_[pos_] == '\n') {
          value += '\n';
          newline();
          continue;
        }
      }
      value += src_[pos_++];
    }
    Token t;
    t.kind = TokenKind::String;
    t.text = std::move(value);
    t.line = start_line;
    t.column = col;
    t.fstring = f;
    tokens_.push_back(std::move(t));
  }

  void escape(std::string& out) {
    const char e = src_[pos_ + 1];
    pos_ += 2;
    switch (e) {
      case '\n':
        --pos_;
        newline();
        return;
      case 'n':
        out += '\n';
        return;
      case 't':
        out += '\t';
        return;
      case 'r':
        out += '\r';
        return;
      case '0':
        out += '\0';
        return;
      case '\\':
        out += '\\';
        return;
      case '\'':
        out += '\'';
        return;
      case '"':
        out += '"';
        return;
      case 'a':
        out += '\a';
        return;
      case 'b':
        out += '\b';
        return;
      case 'f':
        out += '\f';
        return;
      case 'v':
        out += '\v';
        return;
      case 'x': {
        if (pos_ + 2 > src_.size() || std::isxdigit(static_cast<unsigned char>(src_[pos_])) == 0 ||
            std::isxdigit(static_cast<unsigned char>(src_[pos_ + 1])) == 0) {
          fail("(unicode error) 'unicodeescape' codec can't decode bytes: truncated \\xXX escape");
        }
        const unsigned v = static_cast<unsigned>(std::strtoul(std::string(src_.substr(pos_, 2)).c_str(), nullptr, 16));
        pos_ += 2;
        append_utf8(out, v);
        return;
      }
      default:
        // Python keeps unknown escapes as written (with a warning).
        out += '\\';
        out += e;
        return;
    }
  }

  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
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
  std::vector<std::size_t> indents_;
  std::vector<Token> tokens_;
};

}  // namespace

std::vector<Token> tokenize(std::string_view source, std::size_t max_string_length) {
  return Lexer(source, max_string_length).run();
}

}  // namespace nesy::script
