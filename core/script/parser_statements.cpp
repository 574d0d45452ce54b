// The statement grammar: simple statements and assignments, indented blocks, if, while, for and def.

#include <fmt/format.h>

#include <algorithm>

#include "script/error.h"
#include "script/parser_internal.h"

namespace nesy::script::detail {

using ast::ExprKind;
using ast::ExprPtr;
using ast::Stmt;
using ast::StmtKind;
using ast::StmtPtr;

void Parser::statement(ast::Block& out) {
  const Token& t = peek();
  if (t.kind == TokenKind::Name) {
    if (t.text == "if") return out.push_back(if_statement());
    if (t.text == "while") return out.push_back(while_statement());
    if (t.text == "for") return out.push_back(for_statement());
    if (t.text == "def") return out.push_back(def_statement());
    if (t.text == "elif" || t.text == "else") fail("invalid syntax");
  }
  if (at_op("@")) unsupported("decorators", line(), true);
  simple_statements(out);
}

void Parser::simple_statements(ast::Block& out) {
  while (true) {
    out.push_back(small_statement());
    if (!accept_op(";")) break;
    if (at(TokenKind::Newline)) break;
  }
  if (!at(TokenKind::Newline) && !at(TokenKind::End)) invalid();
  if (at(TokenKind::Newline)) ++pos_;
}

StmtPtr Parser::small_statement() {
  auto s = std::make_unique<Stmt>();
  s->line = line();
  const Token& t = peek();
  if (t.kind == TokenKind::Name) {
    const std::string_view u = unsupported_keyword(t.text);
    if (!u.empty()) unsupported(u, line());
    if (accept_word("pass")) {
      s->kind = StmtKind::Pass;
      return s;
    }
    if (t.text == "break" || t.text == "continue") {
      const bool brk = t.text == "break";
      next();
      if (loops_ == 0) fail(brk ? "'break' outside loop" : "'continue' not properly in loop");
      s->kind = brk ? StmtKind::Break : StmtKind::Continue;
      return s;
    }
    if (accept_word("return")) {
      if (functions_ == 0) fail("'return' outside function");
      s->kind = StmtKind::Return;
      if (!at(TokenKind::Newline) && !at_op(";") && !at(TokenKind::End)) s->value = test_list();
      return s;
    }
  }
  ExprPtr first = test_list();
  if (at(TokenKind::Op) && peek().text.size() >= 2 && peek().text.back() == '=' && peek().text != "==" &&
      peek().text != "!=" && peek().text != "<=" && peek().text != ">=") {
    const std::string op = peek().text.substr(0, peek().text.size() - 1);
    if (op != "+" && op != "-" && op != "*" && op != "/" && op != "//" && op != "%" && op != "**") invalid();
    next();
    check_target(*first, true);
    s->kind = StmtKind::AugAssign;
    s->text = op;
    s->targets.push_back(std::move(first));
    s->value = test_list();
    return s;
  }
  if (at_op(":")) unsupported("variable annotations", line(), true);
  if (at_op("=")) {
    s->kind = StmtKind::Assign;
    ExprPtr value = std::move(first);
    while (accept_op("=")) {
      check_target(*value, false);
      s->targets.push_back(std::move(value));
      value = test_list();
    }
    s->value = std::move(value);
    return s;
  }
  s->kind = StmtKind::Expr;
  s->value = std::move(first);
  return s;
}

// After ':' — one line of simple statements, or an indented block.
ast::Block Parser::suite(std::string_view what, int header_line) {
  expect_op(":");
  ast::Block body;
  if (!at(TokenKind::Newline)) {
    if (at(TokenKind::Name) &&
        (peek().text == "if" || peek().text == "while" || peek().text == "for" || peek().text == "def"))
      fail("invalid syntax");
    simple_statements(body);
    return body;
  }
  ++pos_;
  if (!at(TokenKind::Indent)) {
    throw ScriptError("IndentationError",
                      fmt::format("expected an indented block after {} on line {}", what, header_line), line());
  }
  ++pos_;
  while (!at(TokenKind::Dedent) && !at(TokenKind::End)) {
    if (at(TokenKind::Newline)) {
      ++pos_;
      continue;
    }
    if (at(TokenKind::Indent)) throw ScriptError("IndentationError", "unexpected indent", line());
    statement(body);
  }
  if (at(TokenKind::Dedent)) ++pos_;
  return body;
}

StmtPtr Parser::if_statement() {
  auto s = std::make_unique<Stmt>();
  s->kind = StmtKind::If;
  s->line = line();
  const std::string what = peek().text == "if" ? "'if' statement" : "'elif' statement";
  next();
  s->test = named_test();
  s->body = suite(what, s->line);
  if (at_word("elif")) {
    s->orelse.push_back(if_statement());
  } else if (at_word("else")) {
    const int else_line = line();
    next();
    s->orelse = suite("'else' statement", else_line);
  }
  return s;
}

StmtPtr Parser::while_statement() {
  auto s = std::make_unique<Stmt>();
  s->kind = StmtKind::While;
  s->line = line();
  next();
  s->test = named_test();
  ++loops_;
  s->body = suite("'while' statement", s->line);
  --loops_;
  if (at_word("else")) unsupported("'else' after a loop", line());
  return s;
}

StmtPtr Parser::for_statement() {
  auto s = std::make_unique<Stmt>();
  s->kind = StmtKind::For;
  s->line = line();
  next();
  ExprPtr target = target_list();
  check_target(*target, false);
  s->targets.push_back(std::move(target));
  if (!accept_word("in")) fail("invalid syntax");
  s->value = test_list();
  ++loops_;
  s->body = suite("'for' statement", s->line);
  --loops_;
  if (at_word("else")) unsupported("'else' after a loop", line());
  return s;
}

// `a, b` in a for header: stops before `in`.
ExprPtr Parser::target_list() {
  const int l = line();
  ExprPtr first = or_expression();
  if (!at_op(",")) return first;
  ExprPtr tuple = node(ExprKind::Tuple, l);
  tuple->items.push_back(std::move(first));
  while (accept_op(",")) {
    if (at_word("in")) break;
    tuple->items.push_back(or_expression());
  }
  return sealed(std::move(tuple));
}

StmtPtr Parser::def_statement() {
  auto s = std::make_unique<Stmt>();
  s->kind = StmtKind::Def;
  s->line = line();
  next();
  if (!at(TokenKind::Name) || is_keyword(peek().text)) fail("invalid syntax");
  s->text = next().text;
  expect_op("(");
  while (!at_op(")")) {
    if (at_op("*") || at_op("**")) unsupported("'*' parameters", line(), true);
    if (!at(TokenKind::Name) || is_keyword(peek().text)) fail("invalid syntax");
    const std::string name = next().text;
    if (std::find(s->params.begin(), s->params.end(), name) != s->params.end()) {
      fail(fmt::format("duplicate argument '{}' in function definition", name));
    }
    s->params.push_back(name);
    if (at_op("=")) unsupported("default parameter values", line(), true);
    if (at_op(":")) unsupported("parameter annotations", line(), true);
    if (!accept_op(",")) break;
  }
  expect_op(")");
  if (at_op("->")) unsupported("return annotations ('->')", line(), true);
  ++functions_;
  const int saved_loops = loops_;
  loops_ = 0;
  s->body = suite("function definition", s->line);
  loops_ = saved_loops;
  --functions_;
  return s;
}

}  // namespace nesy::script::detail
