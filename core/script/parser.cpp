// The parser's entry points and node depth limit; the grammar is in parser_statements/expressions/strings.cpp.

#include "script/parser.h"

#include <algorithm>

#include "script/error.h"
#include "script/lexer.h"
#include "script/parser_internal.h"

namespace nesy::script {

namespace detail {

using ast::ExprPtr;

ast::Module Parser::module() {
  ast::Module m;
  while (!at(TokenKind::End)) {
    if (at(TokenKind::Newline)) {
      ++pos_;
      continue;
    }
    if (at(TokenKind::Indent)) throw ScriptError("IndentationError", "unexpected indent", peek().line);
    statement(m.body);
  }
  return m;
}

// An f-string field: one expression and nothing after it.
ExprPtr Parser::lone_expression() {
  while (at(TokenKind::Newline) || at(TokenKind::Indent) || at(TokenKind::Dedent)) ++pos_;
  ExprPtr e = test();
  while (at(TokenKind::Newline) || at(TokenKind::Dedent)) ++pos_;
  if (!at(TokenKind::End)) fail("f-string: expecting '}'");
  return e;
}

// Sets the node's depth from its children and refuses trees too deep to evaluate.
ExprPtr Parser::sealed(ExprPtr e) const {
  int d = 0;
  for (const ExprPtr& c : e->items)
    if (c) d = std::max(d, c->depth);
  for (const ast::Keyword& k : e->keywords) d = std::max(d, k.value->depth);
  e->depth = d + 1;
  if (e->depth > limits_.max_expression_depth) {
    throw ScriptError("RecursionError", "maximum recursion depth exceeded during compilation", e->line);
  }
  return e;
}

}  // namespace detail

ast::Module parse_program(std::string_view source, const ParseLimits& limits) {
  return detail::Parser(tokenize(source, limits.max_string_length), limits).module();
}

}  // namespace nesy::script
