#include "pddl/lexer.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "pddl/utf8.h"

namespace nesy::pddl {
namespace {

enum CharClass : unsigned char { kInvalid, kSpace, kNewline, kName, kOpen, kClose, kComment, kQuestion, kColon };

constexpr std::array<unsigned char, 256> make_classes() {
  std::array<unsigned char, 256> c{};
  for (auto& v : c) v = kInvalid;
  c[' '] = c['\t'] = c['\r'] = c['\f'] = c['\v'] = kSpace;
  c['\n'] = kNewline;
  for (int ch = 'a'; ch <= 'z'; ++ch) c[static_cast<unsigned>(ch)] = kName;
  for (int ch = 'A'; ch <= 'Z'; ++ch) c[static_cast<unsigned>(ch)] = kName;
  for (int ch = '0'; ch <= '9'; ++ch) c[static_cast<unsigned>(ch)] = kName;
  c['-'] = c['_'] = c['.'] = kName;
  c['='] = kName;  // '(= a b)' and '(= (total-cost) 0)': a one-character name
  c['('] = kOpen;
  c[')'] = kClose;
  c[';'] = kComment;
  c['?'] = kQuestion;
  c[':'] = kColon;
  return c;
}
constexpr std::array<unsigned char, 256> kClasses = make_classes();

unsigned char class_of(char ch) {
  return kClasses[static_cast<unsigned char>(ch)];
}

bool is_digit(char ch) {
  return ch >= '0' && ch <= '9';
}

bool is_number(std::string_view s) {
  std::size_t i = (!s.empty() && s[0] == '-') ? 1 : 0;
  if (i >= s.size() || !is_digit(s[i])) return false;
  bool dot = false;
  for (; i < s.size(); ++i) {
    if (s[i] == '.' && !dot) {
      dot = true;
    } else if (!is_digit(s[i])) {
      return false;
    }
  }
  return s.back() != '.';
}

}  // namespace

std::string_view describe(TokenKind kind) {
  switch (kind) {
    case TokenKind::LParen:
      return "'('";
    case TokenKind::RParen:
      return "')'";
    case TokenKind::Name:
      return "name";
    case TokenKind::Variable:
      return "variable";
    case TokenKind::Keyword:
      return "keyword";
    case TokenKind::Number:
      return "number";
    case TokenKind::End:
      return "end of file";
  }
  return "token";
}

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& ch : out) {
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  }
  return out;
}

Lexer::Lexer(std::string_view text, std::string file, Diagnostics& diagnostics)
    : text_(text), file_(std::move(file)), diagnostics_(diagnostics) {}

SourcePos Lexer::pos_at(std::size_t offset) const {
  return SourcePos{line_, static_cast<std::uint32_t>(offset - line_start_ + 1), static_cast<std::uint32_t>(offset)};
}

SourceRange Lexer::range(std::size_t begin, std::size_t end) const {
  return SourceRange{pos_at(begin), pos_at(end)};
}

void Lexer::newline() {
  ++pos_;
  ++line_;
  line_start_ = pos_;
}

Token Lexer::next() {
  const std::size_t n = text_.size();
  while (pos_ < n) {
    const char ch = text_[pos_];
    switch (class_of(ch)) {
      case kSpace:
        ++pos_;
        continue;
      case kNewline:
        newline();
        continue;
      case kComment:
        skip_comment();
        continue;
      case kOpen:
        ++pos_;
        return Token{TokenKind::LParen, text_.substr(pos_ - 1, 1), range(pos_ - 1, pos_)};
      case kClose:
        ++pos_;
        return Token{TokenKind::RParen, text_.substr(pos_ - 1, 1), range(pos_ - 1, pos_)};
      case kName:
      case kQuestion:
      case kColon: {
        const std::size_t begin = pos_++;
        while (pos_ < n && class_of(text_[pos_]) == kName) ++pos_;
        const std::string_view word = text_.substr(begin, pos_ - begin);
        if (ch == '?' || ch == ':') {
          if (word.size() == 1) {
            diagnostics_.error("pddl.syntax.unexpected-char", file_, range(begin, pos_),
                               std::string("'") + ch + "' must be followed by a name",
                               ch == '?' ? "variables are written '?x'" : "keywords are written ':init'");
            continue;
          }
          return Token{ch == '?' ? TokenKind::Variable : TokenKind::Keyword, word, range(begin, pos_)};
        }
        return Token{is_number(word) ? TokenKind::Number : TokenKind::Name, word, range(begin, pos_)};
      }
      default:
        skip_invalid();
        continue;
    }
  }
  return Token{TokenKind::End, {}, range(n, n)};
}

void Lexer::skip_to(std::size_t offset) {
  while (pos_ < offset && pos_ < text_.size()) {
    if (text_[pos_] == '\n') {
      newline();
    } else {
      ++pos_;
    }
  }
}

void Lexer::skip_comment() {
  const std::size_t begin = pos_;
  const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
  const std::string_view body = text_.substr(begin + 1, end - begin - 1);
  if (const std::size_t bad = first_invalid_utf8(body); bad != std::string_view::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(body[bad])));
    diagnostics_.error("pddl.input.encoding", file_, range(begin + 1 + bad, begin + 2 + bad),
                       std::string("invalid UTF-8 byte ") + byte + " in a comment", "save the file as UTF-8");
  }
  if (on_comment_) on_comment_(body, range(begin, end));
  pos_ = end;
}

void Lexer::skip_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
}

// Reports a run of characters that cannot appear in PDDL as one diagnostic and skips it.
void Lexer::skip_invalid() {
  const std::size_t begin = pos_;
  const char first = text_[pos_];

  if (first == '`') {
    // An LLM wrapped the PDDL in a Markdown code fence (```pddl ... ```).
    const bool fence = text_.substr(pos_, 3) == "```";
    skip_line();
    if (fence) {
      diagnostics_.error("pddl.syntax.markdown-fence", file_, range(begin, pos_), "Markdown code fence in PDDL text",
                         "send only the PDDL, without ``` lines");
    } else {
      diagnostics_.error("pddl.syntax.unexpected-char", file_, range(begin, begin + 1), "unexpected character '`'",
                         "remove Markdown formatting");
      pos_ = begin + 1;
    }
    return;
  }

  // Consume the run of invalid characters (whole UTF-8 sequences when they are valid).
  bool bad_encoding = false;
  std::size_t bad_at = begin;
  while (pos_ < text_.size() && class_of(text_[pos_]) == kInvalid && text_[pos_] != '`') {
    const std::size_t len = utf8_sequence_length(text_.substr(pos_));
    if (len == 0) {
      if (!bad_encoding) bad_at = pos_;
      bad_encoding = true;
      ++pos_;
    } else {
      pos_ += len;
    }
  }
  const SourceRange where = range(begin, pos_);
  if (bad_encoding) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text_[bad_at])));
    diagnostics_.error("pddl.input.encoding", file_, range(bad_at, bad_at + 1),
                       std::string("invalid UTF-8 byte ") + byte, "save the file as UTF-8 text");
    return;
  }
  const std::string_view run = text_.substr(begin, pos_ - begin);
  std::string message = "unexpected ";
  std::string hint;
  if (run.size() == 1 && first == ',') {
    message += "',' in PDDL";
    hint = "PDDL separates arguments with spaces, not commas";
  } else if (static_cast<unsigned char>(first) >= 0x80) {
    message += "non-ASCII text '" + std::string(run) + "'";
    hint = "PDDL names use ASCII letters, digits, '-' and '_'";
  } else if (first == '"' || first == '\'') {
    message += "quote in PDDL";
    hint = "PDDL names are written without quotes";
  } else {
    message += "character" + std::string(run.size() > 1 ? "s '" : " '") + std::string(run) + "'";
    hint = "PDDL text consists of parentheses, names, ?variables, :keywords and numbers";
  }
  diagnostics_.error("pddl.syntax.unexpected-char", file_, where, std::move(message), std::move(hint));
}

}  // namespace nesy::pddl
