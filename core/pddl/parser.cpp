// The token cursor: lookahead, parenthesis depth, recovery and the diagnostics helpers.

#include "pddl/parser.h"

#include <algorithm>
#include <utility>

namespace nesy::pddl::detail {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

Parser::Parser(std::string_view text, const std::string& file, Diagnostics& diagnostics, const ParseOptions& options,
               CommentHandler on_comment, std::size_t start)
    : file_(file), diagnostics_(diagnostics), options_(options), lexer_(text, file, diagnostics) {
  if (on_comment) lexer_.set_comment_handler(std::move(on_comment));
  lexer_.skip_to(start);
  cur_ = lexer_.next();
}

const Token& Parser::ahead() const {
  // Lexed on demand, so that the lexer never reports on text the parser does not reach
  // (prose after the final ')') before the parser has said what is wrong.
  if (!have_ahead_) {
    ahead_ = lexer_.next();
    have_ahead_ = true;
  }
  return ahead_;
}

bool Parser::at_form(std::string_view word) const {
  return cur_.kind == TokenKind::LParen && (ahead().kind == TokenKind::Keyword || ahead().kind == TokenKind::Name) &&
         iequals(ahead().text, word);
}

Token Parser::advance() {
  Token t = cur_;
  if (t.kind != TokenKind::End) last_end_ = t.range.end;
  if (t.kind == TokenKind::LParen) {
    ++depth_;
    if (depth_ <= kMaxOpeners) openers_.push_back(t.range);
  } else if (t.kind == TokenKind::RParen) {
    if (depth_ <= kMaxOpeners && !openers_.empty()) openers_.pop_back();
    if (depth_ > 0) --depth_;  // an unmatched ')' is reported by the caller
  } else if (t.kind == TokenKind::End) {
    return t;  // stay at the end
  }
  cur_ = have_ahead_ ? ahead_ : lexer_.next();
  have_ahead_ = false;
  return t;
}

SourceRange Parser::opener(int depth) const {
  if (depth < 1 || depth > static_cast<int>(openers_.size())) return {};
  return openers_[static_cast<std::size_t>(depth - 1)];
}

void Parser::close_final() {
  if (!at(TokenKind::RParen)) return;
  last_end_ = cur_.range.end;
  if (depth_ <= kMaxOpeners && !openers_.empty()) openers_.pop_back();
  if (depth_ > 0) --depth_;
  cur_ = Token{TokenKind::End, {}, SourceRange{last_end_, last_end_}};
  have_ahead_ = false;
}

void Parser::restart_at(std::size_t offset) {
  lexer_.skip_to(offset);
  cur_ = lexer_.next();
  have_ahead_ = false;
}

bool Parser::open(std::string_view what) {
  if (at(TokenKind::LParen)) {
    advance();
    return true;
  }
  expected("'(' to start " + std::string(what));
  return false;
}

bool Parser::close(std::string_view what) {
  if (at(TokenKind::RParen)) {
    advance();
    return true;
  }
  if (at(TokenKind::End)) {
    report_unclosed_at_end();
    return false;
  }
  Diagnostic* d = error("pddl.syntax.unbalanced", cur_.range,
                        "expected ')' to close " + std::string(what) + ", found " + describe_token(cur_));
  if (d != nullptr && opener(depth_).valid()) {
    d->notes.push_back({file_, opener(depth_), "'(' opened here"});
  }
  return false;
}

void Parser::skip_to_depth(int target) {
  while (depth_ > target && !at(TokenKind::End)) advance();
  if (at(TokenKind::End) && depth_ > target) report_unclosed_at_end();
}

void Parser::skip_form_or_token() {
  if (!at(TokenKind::LParen)) {
    advance();
    return;
  }
  const int before = depth_;
  advance();
  skip_to_depth(before);
}

void Parser::assume_closed() {
  if (depth_ <= kMaxOpeners && !openers_.empty()) openers_.pop_back();
  --depth_;
}

void Parser::recover_form(int depth_before_open) {
  skip_to_depth(depth_before_open);
}

void Parser::report_unclosed_at_end() {
  if (reported_end_ || depth_ <= 0) return;
  reported_end_ = true;
  const std::string count = std::to_string(depth_);
  // Reported right after the last token, where the missing ')' belongs.
  const SourceRange where = last_end_.valid() ? SourceRange{last_end_, last_end_} : cur_.range;
  Diagnostic* d = error("pddl.syntax.unbalanced", where,
                        "unexpected end of file: " + count + " '(' " + (depth_ == 1 ? "is" : "are") + " not closed",
                        "add the missing ')'");
  if (d == nullptr) return;
  // The innermost unclosed form is usually where the ')' is missing; the outermost
  // section gives the context.
  if (const SourceRange inner = opener(std::min(depth_, kMaxOpeners)); inner.valid()) {
    d->notes.push_back({file_, inner, "innermost unclosed '(' opened here"});
  }
  if (depth_ >= 2 && opener(2).valid() && opener(2) != opener(std::min(depth_, kMaxOpeners))) {
    d->notes.push_back({file_, opener(2), "in the section opened here"});
  }
}

Diagnostic* Parser::error(std::string code, SourceRange range, std::string message, std::string hint) {
  return diagnostics_.error(std::move(code), file_, range, std::move(message), std::move(hint));
}

Diagnostic* Parser::expected(std::string_view what, std::string hint) {
  if (at(TokenKind::End)) {
    if (depth_ > 0) {
      report_unclosed_at_end();
      return nullptr;
    }
    return error("pddl.syntax.expected", cur_.range, "expected " + std::string(what) + ", found end of file",
                 std::move(hint));
  }
  return error("pddl.syntax.expected", cur_.range, "expected " + std::string(what) + ", found " + describe_token(cur_),
               std::move(hint));
}

void Parser::unsupported(std::string_view construct, SourceRange range, std::string_view requirement) {
  std::string message = std::string(construct) + " is not supported";
  if (!requirement.empty()) message += " (it needs " + std::string(requirement) + ")";
  error("pddl.unsupported", range, std::move(message),
        "NeSyPlan supports :strips, :typing, :negative-preconditions, :equality and :action-costs");
}

std::string Parser::describe_token(const Token& token) {
  switch (token.kind) {
    case TokenKind::LParen:
    case TokenKind::RParen:
      return std::string(describe(token.kind));
    case TokenKind::End:
      return "end of file";
    default:
      return std::string(describe(token.kind)) + " '" + std::string(token.text) + "'";
  }
}

bool Parser::at_section_start() const {
  if (cur_.kind != TokenKind::LParen || ahead().kind != TokenKind::Keyword) return false;
  return std::any_of(section_keywords_.begin(), section_keywords_.end(),
                     [&](std::string_view k) { return iequals(k, ahead().text); });
}

bool Parser::name(std::string& out, std::string_view what) {
  if (at(TokenKind::Name)) {
    out = lowercase(advance().text);
    return true;
  }
  std::string hint;
  if (at(TokenKind::Number)) hint = "PDDL names must start with a letter";
  if (at(TokenKind::Variable)) hint = "'?' marks a variable; a name has none";
  expected(what, std::move(hint));
  return false;
}

}  // namespace nesy::pddl::detail
