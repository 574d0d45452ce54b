// The parser's refusals in one place: constructs outside the subset by name, CPython's syntax error messages.

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "script/error.h"
#include "script/parser_internal.h"

namespace nesy::script::detail {

using ast::Expr;
using ast::ExprKind;
using ast::ExprPtr;

constexpr std::array<std::string_view, 35> kKeywords = {
    "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
    "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
    "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
    "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};

// Keywords that start a construct outside the subset, with the name the error uses.
std::string_view unsupported_keyword(std::string_view word) {
  if (word == "import") return "'import'";
  if (word == "from") return "'from ... import'";
  if (word == "class") return "'class'";
  if (word == "lambda") return "'lambda'";
  if (word == "with") return "'with'";
  if (word == "try" || word == "except" || word == "finally") return "'try'";
  if (word == "raise") return "'raise'";
  if (word == "global") return "'global'";
  if (word == "nonlocal") return "'nonlocal'";
  if (word == "del") return "'del'";
  if (word == "yield") return "'yield'";
  if (word == "assert") return "'assert'";
  if (word == "async") return "'async'";
  if (word == "await") return "'await'";
  return {};
}

bool is_keyword(std::string_view word) {
  return std::find(kKeywords.begin(), kKeywords.end(), word) != kKeywords.end();
}

[[noreturn]] void unsupported(std::string_view construct, int line, bool plural) {
  throw ScriptError("SyntaxError",
                    fmt::format("{} {} not supported in robot programs", construct, plural ? "are" : "is"), line);
}

[[noreturn]] void Parser::fail(const std::string& message) const {
  throw ScriptError("SyntaxError", message, line());
}

// What CPython says about the token it stopped at.
[[noreturn]] void Parser::invalid() const {
  const Token& t = peek();
  if (t.kind == TokenKind::Op) {
    if (t.text == "@") unsupported("the '@' operator (and decorators)", line(), true);
    if (t.text == ":=") unsupported("the ':=' operator", line());
    if (t.text == "...") unsupported("'...' (Ellipsis)", line());
    if (t.text == "&" || t.text == "|" || t.text == "^" || t.text == "~" || t.text == "<<" || t.text == ">>")
      unsupported(fmt::format("the '{}' operator", t.text), line());
    if (t.text == "->") unsupported("return annotations ('->')", line(), true);
    if (t.text.size() == 2 && t.text.back() == '=' && t.text != "==" && t.text != "!=" && t.text != "<=" &&
        t.text != ">=")
      unsupported(fmt::format("the '{}' operator", t.text), line());
  }
  if (t.kind == TokenKind::Name) {
    const std::string_view u = unsupported_keyword(t.text);
    if (!u.empty()) unsupported(u, line());
  }
  if (t.kind == TokenKind::Indent) throw ScriptError("IndentationError", "unexpected indent", line());
  fail("invalid syntax");
}

void Parser::expect_op(std::string_view op) {
  if (accept_op(op)) return;
  if (op == ":" || op == ")" || op == "]" || op == "}" || op == "(") {
    if (at(TokenKind::Op) || at(TokenKind::Name) || at(TokenKind::Int) || at(TokenKind::String)) invalid_or(op);
    fail(fmt::format("expected '{}'", op));
  }
  invalid();
}
void Parser::invalid_or(std::string_view op) const {
  const Token& t = peek();
  if (t.kind == TokenKind::Name && !unsupported_keyword(t.text).empty()) invalid();
  if (t.kind == TokenKind::Op && (t.text == "@" || t.text == ":=" || t.text == "&" || t.text == "|" || t.text == "^" ||
                                  t.text == "~" || t.text == "<<" || t.text == ">>"))
    invalid();
  throw ScriptError("SyntaxError", fmt::format("expected '{}'", op), line());
}

// CPython 3.11's messages for what cannot be assigned to.
[[noreturn]] void Parser::cannot_assign(std::string_view what, int line, bool augmented) {
  if (augmented) {
    throw ScriptError("SyntaxError", fmt::format("'{}' is an illegal expression for augmented assignment", what), line);
  }
  throw ScriptError("SyntaxError", fmt::format("cannot assign to {} here. Maybe you meant '==' instead of '='?", what),
                    line);
}

// CPython's messages for what cannot be assigned to.
void Parser::check_target(const Expr& e, bool augmented) const {
  switch (e.kind) {
    case ExprKind::Name:
      if (e.text == "True" || e.text == "False" || e.text == "None") {
        throw ScriptError("SyntaxError", fmt::format("cannot assign to {}", e.text), e.line);
      }
      return;
    case ExprKind::Subscript:
      return;
    case ExprKind::Attribute:
      throw ScriptError("SyntaxError", "assigning to attributes is not supported in robot programs", e.line);
    case ExprKind::Tuple:
    case ExprKind::List:
      if (augmented) {
        throw ScriptError("SyntaxError",
                          fmt::format("'{}' is an illegal expression for augmented assignment",
                                      e.kind == ExprKind::Tuple ? "tuple" : "list"),
                          e.line);
      }
      for (const ExprPtr& item : e.items) check_target(*item, false);
      return;
    case ExprKind::Call:
      cannot_assign("function call", e.line, augmented);
    case ExprKind::Int:
    case ExprKind::Float:
    case ExprKind::Str:
    case ExprKind::FString:
    case ExprKind::Bool:
    case ExprKind::None:
      cannot_assign("literal", e.line, augmented);
    default:
      cannot_assign("expression", e.line, augmented);
  }
}

}  // namespace nesy::script::detail
