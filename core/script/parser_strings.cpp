// String literals: adjacent ones joined, f-strings split into text and fields, each field a sub-parse.

#include <string>

#include "script/error.h"
#include "script/lexer.h"
#include "script/parser_internal.h"

namespace nesy::script::detail {

using ast::Expr;
using ast::ExprKind;
using ast::ExprPtr;

// Adjacent literals concatenate; one f-string among them makes the whole an f-string.
ExprPtr Parser::strings() {
  const int l = line();
  ExprPtr f = node(ExprKind::FString, l);
  bool any_f = false;
  std::string plain;
  while (at(TokenKind::String)) {
    const Token& t = next();
    if (!t.fstring) {
      plain += t.text;
      continue;
    }
    any_f = true;
    fstring_parts(t, plain, *f);
  }
  if (!any_f) {
    ExprPtr s = node(ExprKind::Str, l);
    s->text = std::move(plain);
    return s;
  }
  flush_literal(plain, *f, l);
  return sealed(std::move(f));
}

void Parser::flush_literal(std::string& text, Expr& f, int l) const {
  if (text.empty()) return;
  ExprPtr s = node(ExprKind::Str, l);
  s->text = std::move(text);
  text.clear();
  f.items.push_back(std::move(s));
}

void Parser::fstring_parts(const Token& t, std::string& literal, Expr& f) {
  const std::string& s = t.text;
  const int l = t.line + line_offset_;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '}') {
      if (i + 1 < s.size() && s[i + 1] == '}') {
        literal += '}';
        ++i;
        continue;
      }
      throw ScriptError("SyntaxError", "f-string: single '}' is not allowed", l);
    }
    if (c != '{') {
      literal += c;
      continue;
    }
    if (i + 1 < s.size() && s[i + 1] == '{') {
      literal += '{';
      ++i;
      continue;
    }
    // The field runs to the '}' that closes it at bracket depth zero, outside quotes.
    std::size_t j = i + 1;
    int depth = 0;
    char quote = 0;
    for (; j < s.size(); ++j) {
      const char d = s[j];
      if (quote != 0) {
        if (d == quote) quote = 0;
        continue;
      }
      if (d == '\'' || d == '"')
        quote = d;
      else if (d == '(' || d == '[' || d == '{')
        ++depth;
      else if (d == ')' || d == ']' || (d == '}' && depth > 0))
        --depth;
      else if (d == '}' && depth == 0)
        break;
      else if ((d == ':' || d == '!') && depth == 0 && !(d == '!' && j + 1 < s.size() && s[j + 1] == '=')) {
        unsupported("f-string format specs and conversions", l, true);
      }
    }
    if (j >= s.size()) throw ScriptError("SyntaxError", "f-string: expecting '}'", l);
    const std::string_view field(s.data() + i + 1, j - i - 1);
    if (field.find_first_not_of(" \t\n") == std::string_view::npos) {
      throw ScriptError("SyntaxError", "f-string: empty expression not allowed", l);
    }
    flush_literal(literal, f, l);
    // Parentheses make a multi-line field one logical line, as in CPython.
    const std::string wrapped = "(" + std::string(field) + ")";
    Parser sub(tokenize(wrapped, limits_.max_string_length), limits_, l - 1);
    sub.nesting_ = nesting_;
    f.items.push_back(sub.lone_expression());
    i = j;
  }
}

}  // namespace nesy::script::detail
