#pragma once

// Internal to the script floor: the recursive-descent Parser that parser*.cpp share (not for other floors).

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "script/ast.h"
#include "script/error.h"
#include "script/parser.h"
#include "script/token.h"

namespace nesy::script::detail {

// parser_errors.cpp: Python's keywords, and the constructs outside the subset, refused by name.
bool is_keyword(std::string_view word);
// The name the error uses for a keyword that starts a construct outside the subset, or "".
std::string_view unsupported_keyword(std::string_view word);
// "'import' is not supported ...", "list comprehensions are not supported ...".
[[noreturn]] void unsupported(std::string_view construct, int line, bool plural = false);

class Parser {
 public:
  Parser(std::vector<Token> tokens, const ParseLimits& limits, int line_offset = 0)
      : tokens_(std::move(tokens)), limits_(limits), line_offset_(line_offset) {}

  ast::Module module();
  // An f-string field: one expression and nothing after it.
  ast::ExprPtr lone_expression();

 private:
  // --- tokens ---
  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  bool at(TokenKind kind) const { return peek().kind == kind; }
  bool at_op(std::string_view op) const { return peek().kind == TokenKind::Op && peek().text == op; }
  bool at_word(std::string_view word) const { return peek().kind == TokenKind::Name && peek().text == word; }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  bool accept_op(std::string_view op) {
    if (!at_op(op)) return false;
    ++pos_;
    return true;
  }
  bool accept_word(std::string_view word) {
    if (!at_word(word)) return false;
    ++pos_;
    return true;
  }
  int line() const { return peek().line + line_offset_; }

  // --- errors (parser_errors.cpp) ---
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void invalid() const;
  void expect_op(std::string_view op);
  void invalid_or(std::string_view op) const;
  [[noreturn]] static void cannot_assign(std::string_view what, int line, bool augmented);
  void check_target(const ast::Expr& e, bool augmented) const;

  // --- nodes and the depth limit (parser.cpp) ---
  ast::ExprPtr node(ast::ExprKind kind, int at_line) const {
    auto e = std::make_unique<ast::Expr>();
    e->kind = kind;
    e->line = at_line;
    return e;
  }
  ast::ExprPtr sealed(ast::ExprPtr e) const;

  // Bounds the parser's own recursion (the grammar nests through test()); see ParseLimits.
  struct Nest {
    explicit Nest(Parser& p) : parser(p) {
      if (++parser.nesting_ > 2 * parser.limits_.max_expression_depth) {
        throw ScriptError("RecursionError", "maximum recursion depth exceeded during compilation", parser.line());
      }
    }
    ~Nest() { --parser.nesting_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
    Parser& parser;
  };

  // --- statements (parser_statements.cpp) ---
  void statement(ast::Block& out);
  void simple_statements(ast::Block& out);
  ast::StmtPtr small_statement();
  ast::Block suite(std::string_view what, int header_line);
  ast::StmtPtr if_statement();
  ast::StmtPtr while_statement();
  ast::StmtPtr for_statement();
  ast::ExprPtr target_list();
  ast::StmtPtr def_statement();

  // --- expressions (parser_expressions.cpp) ---
  ast::ExprPtr named_test();
  ast::ExprPtr test_list();
  bool ends_list() const;
  ast::ExprPtr test();
  ast::ExprPtr bool_chain(std::string_view word, ast::ExprPtr (Parser::*operand)());
  ast::ExprPtr or_test();
  ast::ExprPtr and_test();
  ast::ExprPtr not_test();
  std::string comparison_op();
  ast::ExprPtr comparison();
  ast::ExprPtr or_expression();
  ast::ExprPtr binary_chain(std::initializer_list<std::string_view> ops, ast::ExprPtr (Parser::*operand)());
  ast::ExprPtr arith();
  ast::ExprPtr term();
  ast::ExprPtr factor();
  ast::ExprPtr power();
  ast::ExprPtr atom_expression();
  ast::ExprPtr call(ast::ExprPtr callee);
  ast::ExprPtr subscript(ast::ExprPtr target);
  ast::ExprPtr slice_or_index();
  ast::ExprPtr atom();
  ast::ExprPtr parenthesised();
  ast::ExprPtr list_display();
  ast::ExprPtr dict_display();

  // --- string literals and f-strings (parser_strings.cpp) ---
  ast::ExprPtr strings();
  void flush_literal(std::string& text, ast::Expr& f, int l) const;
  void fstring_parts(const Token& t, std::string& literal, ast::Expr& f);

  std::vector<Token> tokens_;
  ParseLimits limits_;
  int line_offset_ = 0;
  std::size_t pos_ = 0;
  int nesting_ = 0;
  int loops_ = 0;
  int functions_ = 0;
};

}  // namespace nesy::script::detail
