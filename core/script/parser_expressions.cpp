// The expression grammar, a function a precedence level: conditional, boolean, comparison, arithmetic, atoms.

#include <fmt/format.h>

#include <algorithm>

#include "script/error.h"
#include "script/parser_internal.h"

namespace nesy::script::detail {

using ast::ExprKind;
using ast::ExprPtr;

ExprPtr Parser::named_test() {
  ExprPtr e = test();
  if (at_op(":=")) unsupported("the ':=' operator", line());
  return e;
}

// test (',' test)* [','] — a tuple when there is a comma.
ExprPtr Parser::test_list() {
  const int l = line();
  if (at_op("*")) unsupported("starred expressions", line(), true);
  ExprPtr first = test();
  if (!at_op(",")) return first;
  ExprPtr tuple = node(ExprKind::Tuple, l);
  tuple->items.push_back(std::move(first));
  while (accept_op(",")) {
    if (ends_list()) break;
    tuple->items.push_back(test());
  }
  return sealed(std::move(tuple));
}
bool Parser::ends_list() const {
  return at(TokenKind::Newline) || at(TokenKind::End) || at_op("=") || at_op(")") || at_op(";") ||
         (at(TokenKind::Op) && peek().text.size() >= 2 && peek().text.back() == '=' && peek().text != "==");
}

ExprPtr Parser::test() {
  Nest nest(*this);
  if (at_word("lambda")) unsupported("'lambda'", line());
  ExprPtr body = or_test();
  if (!at_word("if")) return body;
  const int l = line();
  next();
  ExprPtr cond = or_test();
  if (!accept_word("else")) fail("expected 'else' after 'if' expression");
  ExprPtr orelse = test();
  ExprPtr e = node(ExprKind::IfExp, l);
  e->items.push_back(std::move(body));
  e->items.push_back(std::move(cond));
  e->items.push_back(std::move(orelse));
  return sealed(std::move(e));
}

ExprPtr Parser::bool_chain(std::string_view word, ExprPtr (Parser::*operand)()) {
  ExprPtr left = (this->*operand)();
  while (at_word(word)) {
    const int l = line();
    next();
    ExprPtr e = node(ExprKind::BoolOp, l);
    e->text = std::string(word);
    e->items.push_back(std::move(left));
    e->items.push_back((this->*operand)());
    left = sealed(std::move(e));
  }
  return left;
}
ExprPtr Parser::or_test() {
  return bool_chain("or", &Parser::and_test);
}
ExprPtr Parser::and_test() {
  return bool_chain("and", &Parser::not_test);
}

ExprPtr Parser::not_test() {
  if (!at_word("not")) return comparison();
  Nest nest(*this);
  const int l = line();
  next();
  ExprPtr e = node(ExprKind::Unary, l);
  e->text = "not";
  e->items.push_back(not_test());
  return sealed(std::move(e));
}

std::string Parser::comparison_op() {
  const Token& t = peek();
  if (t.kind == TokenKind::Op &&
      (t.text == "<" || t.text == ">" || t.text == "==" || t.text == "!=" || t.text == "<=" || t.text == ">=")) {
    next();
    return t.text;
  }
  if (at_word("in")) {
    next();
    return "in";
  }
  if (at_word("not") && peek(1).kind == TokenKind::Name && peek(1).text == "in") {
    pos_ += 2;
    return "not in";
  }
  if (at_word("is")) {
    next();
    return accept_word("not") ? "is not" : "is";
  }
  return {};
}

ExprPtr Parser::comparison() {
  const int l = line();
  ExprPtr first = or_expression();
  std::string op = comparison_op();
  if (op.empty()) return first;
  ExprPtr e = node(ExprKind::Compare, l);
  e->items.push_back(std::move(first));
  while (!op.empty()) {
    e->ops.push_back(op);
    e->items.push_back(or_expression());
    op = comparison_op();
  }
  return sealed(std::move(e));
}

// The bitwise levels exist only to refuse them by name.
ExprPtr Parser::or_expression() {
  ExprPtr e = arith();
  if (at_op("|") || at_op("^") || at_op("&") || at_op("<<") || at_op(">>")) invalid();
  return e;
}

ExprPtr Parser::binary_chain(std::initializer_list<std::string_view> ops, ExprPtr (Parser::*operand)()) {
  ExprPtr left = (this->*operand)();
  while (true) {
    const auto it = std::find_if(ops.begin(), ops.end(), [&](std::string_view op) { return at_op(op); });
    if (it == ops.end()) break;
    const int l = line();
    next();
    ExprPtr e = node(ExprKind::Binary, l);
    e->text = std::string(*it);
    e->items.push_back(std::move(left));
    e->items.push_back((this->*operand)());
    left = sealed(std::move(e));
  }
  if (at_op("@")) invalid();
  return left;
}
ExprPtr Parser::arith() {
  return binary_chain({"+", "-"}, &Parser::term);
}
ExprPtr Parser::term() {
  return binary_chain({"*", "/", "//", "%"}, &Parser::factor);
}

ExprPtr Parser::factor() {
  if (at_op("-") || at_op("+")) {
    Nest nest(*this);
    const int l = line();
    ExprPtr e = node(ExprKind::Unary, l);
    e->text = next().text;
    e->items.push_back(factor());
    return sealed(std::move(e));
  }
  if (at_op("~")) invalid();
  return power();
}

ExprPtr Parser::power() {
  ExprPtr base = atom_expression();
  if (!at_op("**")) return base;
  Nest nest(*this);
  const int l = line();
  next();
  ExprPtr e = node(ExprKind::Binary, l);
  e->text = "**";
  e->items.push_back(std::move(base));
  e->items.push_back(factor());
  return sealed(std::move(e));
}

ExprPtr Parser::atom_expression() {
  if (at_word("await")) unsupported("'await'", line());
  ExprPtr e = atom();
  while (true) {
    if (at_op("(")) {
      e = call(std::move(e));
    } else if (at_op("[")) {
      e = subscript(std::move(e));
    } else if (at_op(".")) {
      const int l = line();
      next();
      if (!at(TokenKind::Name) || is_keyword(peek().text)) fail("invalid syntax");
      ExprPtr a = node(ExprKind::Attribute, l);
      a->text = next().text;
      a->items.push_back(std::move(e));
      e = sealed(std::move(a));
    } else {
      return e;
    }
  }
}

ExprPtr Parser::call(ExprPtr callee) {
  Nest nest(*this);
  ExprPtr c = node(ExprKind::Call, line());
  next();  // (
  c->items.push_back(std::move(callee));
  while (!at_op(")")) {
    if (at_op("*") || at_op("**")) unsupported("'*' and '**' arguments", line(), true);
    if (at(TokenKind::Name) && peek(1).kind == TokenKind::Op && peek(1).text == "=") {
      ast::Keyword k;
      k.line = line();
      k.name = next().text;
      next();  // =
      for (const ast::Keyword& other : c->keywords) {
        if (other.name == k.name) fail(fmt::format("keyword argument repeated: {}", k.name));
      }
      k.value = test();
      c->keywords.push_back(std::move(k));
    } else {
      if (!c->keywords.empty()) fail("positional argument follows keyword argument");
      c->items.push_back(test());
      if (at_word("for")) unsupported("generator expressions", line(), true);
    }
    if (!accept_op(",")) break;
  }
  expect_op(")");
  return sealed(std::move(c));
}

ExprPtr Parser::subscript(ExprPtr target) {
  Nest nest(*this);
  ExprPtr s = node(ExprKind::Subscript, line());
  next();  // [
  s->items.push_back(std::move(target));
  s->items.push_back(slice_or_index());
  expect_op("]");
  return sealed(std::move(s));
}

ExprPtr Parser::slice_or_index() {
  const int l = line();
  ExprPtr lower;
  if (!at_op(":")) {
    lower = test_list();
    if (!at_op(":")) return lower;
  }
  ExprPtr slice = node(ExprKind::Slice, l);
  next();  // :
  ExprPtr upper;
  ExprPtr step;
  if (!at_op("]") && !at_op(":")) upper = test();
  if (accept_op(":")) {
    if (!at_op("]")) step = test();
  }
  slice->items.push_back(std::move(lower));
  slice->items.push_back(std::move(upper));
  slice->items.push_back(std::move(step));
  return sealed(std::move(slice));
}

ExprPtr Parser::atom() {
  const Token& t = peek();
  const int l = line();
  switch (t.kind) {
    case TokenKind::Int: {
      ExprPtr e = node(ExprKind::Int, l);
      e->int_value = next().int_value;
      return e;
    }
    case TokenKind::Float: {
      ExprPtr e = node(ExprKind::Float, l);
      e->float_value = next().float_value;
      return e;
    }
    case TokenKind::String:
      return strings();
    case TokenKind::Name: {
      if (t.text == "True" || t.text == "False") {
        ExprPtr e = node(ExprKind::Bool, l);
        e->int_value = next().text == "True" ? 1 : 0;
        return e;
      }
      if (t.text == "None") {
        next();
        return node(ExprKind::None, l);
      }
      if (is_keyword(t.text)) invalid();
      ExprPtr e = node(ExprKind::Name, l);
      e->column = t.column;
      e->text = next().text;
      return e;
    }
    case TokenKind::Op:
      if (t.text == "(") return parenthesised();
      if (t.text == "[") return list_display();
      if (t.text == "{") return dict_display();
      invalid();
    case TokenKind::Indent:
      throw ScriptError("IndentationError", "unexpected indent", l);
    default:
      invalid();
  }
}

ExprPtr Parser::parenthesised() {
  Nest nest(*this);
  const int l = line();
  next();  // (
  if (accept_op(")")) return node(ExprKind::Tuple, l);
  if (at_op("*")) unsupported("starred expressions", line(), true);
  ExprPtr first = test();
  if (at_op(":=")) unsupported("the ':=' operator", line());
  if (at_word("for")) unsupported("generator expressions", line(), true);
  if (accept_op(")")) return first;
  ExprPtr tuple = node(ExprKind::Tuple, l);
  tuple->items.push_back(std::move(first));
  while (accept_op(",")) {
    if (at_op(")")) break;
    tuple->items.push_back(test());
  }
  expect_op(")");
  return sealed(std::move(tuple));
}

ExprPtr Parser::list_display() {
  Nest nest(*this);
  ExprPtr list = node(ExprKind::List, line());
  next();  // [
  while (!at_op("]")) {
    if (at_op("*")) unsupported("starred expressions", line(), true);
    list->items.push_back(test());
    if (at_word("for")) unsupported("list comprehensions", line(), true);
    if (!accept_op(",")) break;
  }
  expect_op("]");
  return sealed(std::move(list));
}

ExprPtr Parser::dict_display() {
  Nest nest(*this);
  ExprPtr dict = node(ExprKind::Dict, line());
  next();  // {
  while (!at_op("}")) {
    if (at_op("**")) unsupported("'**' in dict displays", line());
    dict->items.push_back(test());
    if (at_word("for")) unsupported("comprehensions", line(), true);
    if (!at_op(":")) {
      if (at_op(",") || at_op("}")) unsupported("set literals", line(), true);
      expect_op(":");
    }
    next();
    dict->items.push_back(test());
    if (at_word("for")) unsupported("dict comprehensions", line(), true);
    if (!accept_op(",")) break;
  }
  expect_op("}");
  return sealed(std::move(dict));
}

}  // namespace nesy::script::detail
