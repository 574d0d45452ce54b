#include "script/parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string>

#include "script/error.h"
#include "script/lexer.h"

namespace nesy::script {

namespace {

using ast::Expr;
using ast::ExprKind;
using ast::ExprPtr;
using ast::Stmt;
using ast::StmtKind;
using ast::StmtPtr;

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

// "'import' is not supported ...", "list comprehensions are not supported ...".
[[noreturn]] void unsupported(std::string_view construct, int line, bool plural = false) {
  throw ScriptError("SyntaxError",
                    fmt::format("{} {} not supported in robot programs", construct, plural ? "are" : "is"), line);
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, const ParseLimits& limits, int line_offset = 0)
      : tokens_(std::move(tokens)), limits_(limits), line_offset_(line_offset) {}

  ast::Module module() {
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
  ExprPtr lone_expression() {
    while (at(TokenKind::Newline) || at(TokenKind::Indent) || at(TokenKind::Dedent)) ++pos_;
    ExprPtr e = test();
    while (at(TokenKind::Newline) || at(TokenKind::Dedent)) ++pos_;
    if (!at(TokenKind::End)) fail("f-string: expecting '}'");
    return e;
  }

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

  [[noreturn]] void fail(const std::string& message) const { throw ScriptError("SyntaxError", message, line()); }

  // What CPython says about the token it stopped at.
  [[noreturn]] void invalid() const {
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

  void expect_op(std::string_view op) {
    if (accept_op(op)) return;
    if (op == ":" || op == ")" || op == "]" || op == "}" || op == "(") {
      if (at(TokenKind::Op) || at(TokenKind::Name) || at(TokenKind::Int) || at(TokenKind::String)) invalid_or(op);
      fail(fmt::format("expected '{}'", op));
    }
    invalid();
  }
  void invalid_or(std::string_view op) const {
    const Token& t = peek();
    if (t.kind == TokenKind::Name && !unsupported_keyword(t.text).empty()) invalid();
    if (t.kind == TokenKind::Op && (t.text == "@" || t.text == ":=" || t.text == "&" || t.text == "|" ||
                                    t.text == "^" || t.text == "~" || t.text == "<<" || t.text == ">>"))
      invalid();
    throw ScriptError("SyntaxError", fmt::format("expected '{}'", op), line());
  }

  ExprPtr node(ExprKind kind, int at_line) const {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->line = at_line;
    return e;
  }
  // Sets the node's depth from its children and refuses trees too deep to evaluate.
  ExprPtr sealed(ExprPtr e) const {
    int d = 0;
    for (const ExprPtr& c : e->items)
      if (c) d = std::max(d, c->depth);
    for (const ast::Keyword& k : e->keywords) d = std::max(d, k.value->depth);
    e->depth = d + 1;
    if (e->depth > limits_.max_expression_depth) {
      throw ScriptError("SyntaxError", "too many nested parentheses or operators in one expression", e->line);
    }
    return e;
  }

  // Bounds the parser's own recursion (the grammar nests through test()).
  struct Nest {
    explicit Nest(Parser& p) : parser(p) {
      if (++parser.nesting_ > parser.limits_.max_expression_depth) {
        throw ScriptError("SyntaxError", "too many nested parentheses or operators in one expression", parser.line());
      }
    }
    ~Nest() { --parser.nesting_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
    Parser& parser;
  };

  // --- statements ---
  void statement(ast::Block& out) {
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

  void simple_statements(ast::Block& out) {
    while (true) {
      out.push_back(small_statement());
      if (!accept_op(";")) break;
      if (at(TokenKind::Newline)) break;
    }
    if (!at(TokenKind::Newline) && !at(TokenKind::End)) invalid();
    if (at(TokenKind::Newline)) ++pos_;
  }

  StmtPtr small_statement() {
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

  // CPython 3.11's messages for what cannot be assigned to.
  [[noreturn]] static void cannot_assign(std::string_view what, int line, bool augmented) {
    if (augmented) {
      throw ScriptError("SyntaxError", fmt::format("'{}' is an illegal expression for augmented assignment", what),
                        line);
    }
    throw ScriptError("SyntaxError",
                      fmt::format("cannot assign to {} here. Maybe you meant '==' instead of '='?", what), line);
  }

  // CPython's messages for what cannot be assigned to.
  void check_target(const Expr& e, bool augmented) const {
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

  // After ':' — one line of simple statements, or an indented block.
  ast::Block suite(std::string_view what, int header_line) {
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

  StmtPtr if_statement() {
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

  StmtPtr while_statement() {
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

  StmtPtr for_statement() {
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
  ExprPtr target_list() {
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

  StmtPtr def_statement() {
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

  // --- expressions ---
  ExprPtr named_test() {
    ExprPtr e = test();
    if (at_op(":=")) unsupported("the ':=' operator", line());
    return e;
  }

  // test (',' test)* [','] — a tuple when there is a comma.
  ExprPtr test_list() {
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
  bool ends_list() const {
    return at(TokenKind::Newline) || at(TokenKind::End) || at_op("=") || at_op(")") || at_op(";") ||
           (at(TokenKind::Op) && peek().text.size() >= 2 && peek().text.back() == '=' && peek().text != "==");
  }

  ExprPtr test() {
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

  ExprPtr bool_chain(std::string_view word, ExprPtr (Parser::*operand)()) {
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
  ExprPtr or_test() { return bool_chain("or", &Parser::and_test); }
  ExprPtr and_test() { return bool_chain("and", &Parser::not_test); }

  ExprPtr not_test() {
    if (!at_word("not")) return comparison();
    Nest nest(*this);
    const int l = line();
    next();
    ExprPtr e = node(ExprKind::Unary, l);
    e->text = "not";
    e->items.push_back(not_test());
    return sealed(std::move(e));
  }

  std::string comparison_op() {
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

  ExprPtr comparison() {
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
  ExprPtr or_expression() {
    ExprPtr e = arith();
    if (at_op("|") || at_op("^") || at_op("&") || at_op("<<") || at_op(">>")) invalid();
    return e;
  }

  ExprPtr binary_chain(std::initializer_list<std::string_view> ops, ExprPtr (Parser::*operand)()) {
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
  ExprPtr arith() { return binary_chain({"+", "-"}, &Parser::term); }
  ExprPtr term() { return binary_chain({"*", "/", "//", "%"}, &Parser::factor); }

  ExprPtr factor() {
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

  ExprPtr power() {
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

  ExprPtr atom_expression() {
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

  ExprPtr call(ExprPtr callee) {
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

  ExprPtr subscript(ExprPtr target) {
    Nest nest(*this);
    ExprPtr s = node(ExprKind::Subscript, line());
    next();  // [
    s->items.push_back(std::move(target));
    s->items.push_back(slice_or_index());
    expect_op("]");
    return sealed(std::move(s));
  }

  ExprPtr slice_or_index() {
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

  ExprPtr atom() {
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

  ExprPtr parenthesised() {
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

  ExprPtr list_display() {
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

  ExprPtr dict_display() {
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

  // Adjacent literals concatenate; one f-string among them makes the whole an f-string.
  ExprPtr strings() {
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

  void flush_literal(std::string& text, Expr& f, int l) const {
    if (text.empty()) return;
    ExprPtr s = node(ExprKind::Str, l);
    s->text = std::move(text);
    text.clear();
    f.items.push_back(std::move(s));
  }

  void fstring_parts(const Token& t, std::string& literal, Expr& f) {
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

  std::vector<Token> tokens_;
  ParseLimits limits_;
  int line_offset_ = 0;
  std::size_t pos_ = 0;
  int nesting_ = 0;
  int loops_ = 0;
  int functions_ = 0;
};

}  // namespace

ast::Module parse_program(std::string_view source, const ParseLimits& limits) {
  return Parser(tokenize(source, limits.max_string_length), limits).module();
}

}  // namespace nesy::script
