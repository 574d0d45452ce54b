#include "pddl/parser.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <utility>

namespace nesy::pddl::detail {
namespace {

// The requirement flags a parser may meet, and whether we support each.
struct RequirementInfo {
  std::string_view name;
  bool supported;
};
constexpr RequirementInfo kRequirements[] = {
    {":strips", true},
    {":typing", true},
    {":negative-preconditions", true},
    {":equality", true},
    {":action-costs", true},
    {":adl", false},
    {":disjunctive-preconditions", false},
    {":existential-preconditions", false},
    {":universal-preconditions", false},
    {":quantified-preconditions", false},
    {":conditional-effects", false},
    {":fluents", false},
    {":numeric-fluents", false},
    {":object-fluents", false},
    {":durative-actions", false},
    {":duration-inequalities", false},
    {":continuous-effects", false},
    {":derived-predicates", false},
    {":timed-initial-literals", false},
    {":preferences", false},
    {":constraints", false},
};

}  // namespace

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

std::vector<TypedName> Parser::typed_list(TokenKind element, std::string_view what) {
  std::vector<TypedName> items;
  std::size_t untyped_from = 0;  // items not yet given a type
  const auto assign = [&](const std::vector<std::string>& types, SourceRange where = {}) {
    for (std::size_t i = untyped_from; i < items.size(); ++i) {
      items[i].types = types;
      items[i].type_origin.range = where;
    }
    untyped_from = items.size();
  };
  while (!at(TokenKind::RParen) && !at(TokenKind::End)) {
    if (at(TokenKind::Name) && cur_.text.size() > 1 && cur_.text[0] == '-') {
      // "?x -block": the type separator glued to the type name.
      error("pddl.syntax.expected", cur_.range, "expected a space after '-' in '" + std::string(cur_.text) + "'",
            "write '- " + std::string(cur_.text.substr(1)) + "'");
      const Token glued = advance();
      assign({lowercase(glued.text.substr(1))}, glued.range);
      continue;
    }
    if (at(TokenKind::Name) && cur_.text == "-") {
      const Token dash = advance();
      if (untyped_from == items.size()) {
        error("pddl.syntax.expected", dash.range, "'-' must follow the names it gives a type to");
      }
      std::vector<std::string> types;
      const SourcePos type_begin = cur_.range.begin;
      if (at_form("either")) {
        const int before = depth_;
        advance();
        advance();
        while (at(TokenKind::Name)) types.push_back(lowercase(advance().text));
        if (types.empty()) expected("a type name in (either ...)");
        if (!close("'(either'")) skip_to_depth(before);
      } else {
        std::string type;
        if (!name(type, "a type name after '-'")) {
          if (at(TokenKind::LParen)) {
            const int before = depth_;
            advance();
            skip_to_depth(before);
          }
          continue;
        }
        types.push_back(std::move(type));
      }
      assign(types, SourceRange{type_begin, last_end_});
      continue;
    }
    if (at(element) || (element == TokenKind::Variable && at(TokenKind::Name))) {
      if (element == TokenKind::Variable && at(TokenKind::Name)) {
        error("pddl.syntax.expected", cur_.range,
              "expected a variable in " + std::string(what) + ", found name '" + std::string(cur_.text) + "'",
              "parameters start with '?': write '?" + std::string(cur_.text) + "'");
      }
      const Token t = advance();
      std::string n = lowercase(t.text);
      if (element == TokenKind::Variable && n[0] != '?') n.insert(n.begin(), '?');
      items.push_back(TypedName{std::move(n), {}, Origin{t.range}, {}});
      continue;
    }
    if (at(TokenKind::LParen) && at_section_start()) break;  // a missing ')': the caller reports it
    std::string hint;
    if (at(TokenKind::Variable)) hint = "a problem's objects are names without '?'";
    if (at(TokenKind::Number)) hint = "PDDL names must start with a letter";
    expected(element == TokenKind::Variable ? "a ?variable or ')'" : "a name or ')'", std::move(hint));
    if (at(TokenKind::LParen)) {
      const int before = depth_;
      advance();
      skip_to_depth(before);
    } else {
      advance();
    }
  }
  assign({"object"});
  return items;
}

bool Parser::terms_until_close(std::vector<Term>& out, bool allow_variables, std::string_view form_name) {
  out.reserve(4);  // one allocation covers nearly every atom
  while (!at(TokenKind::RParen)) {
    if (at(TokenKind::Name)) {
      const Token t = advance();
      out.push_back(Term{lowercase(t.text), false, Origin{t.range}});
    } else if (at(TokenKind::Variable)) {
      const Token t = advance();
      if (!allow_variables) {
        error("pddl.syntax.variable-in-problem", t.range,
              "variable '" + std::string(t.text) + "' in a problem; problems name objects",
              "replace it with the object's name");
      }
      out.push_back(Term{lowercase(t.text), true, Origin{t.range}});
    } else if (at(TokenKind::LParen) || at(TokenKind::End)) {
      // `(on a b (clear a)`: the ')' of this form is missing. Treat it as closed and let
      // the caller go on with the next form.
      if (at(TokenKind::End)) {
        report_unclosed_at_end();
        return false;
      }
      // Reported where the ')' belongs: right after the form's last token.
      Diagnostic* d = error("pddl.syntax.unbalanced", SourceRange{last_end_, last_end_},
                            "missing ')' after '(" + std::string(form_name) + "': a new '(' starts before it is closed",
                            "close each atom before starting the next");
      if (d != nullptr && opener(depth_).valid()) d->notes.push_back({file_, opener(depth_), "'(' opened here"});
      assume_closed();
      return true;
    } else {
      const Token t = cur_;
      std::string hint = t.kind == TokenKind::Number ? "object names must start with a letter" : "";
      if (t.kind == TokenKind::Keyword) hint = "a ':' keyword cannot be an argument";
      error("pddl.syntax.expected", t.range,
            "expected an argument of '" + std::string(form_name) + "' or ')', found " + describe_token(t),
            std::move(hint));
      advance();
    }
  }
  advance();  // ')'
  return true;
}

bool Parser::atom(Atom& out, bool allow_variables, std::string_view context) {
  const Token open_paren = cur_;
  const int before = depth_;
  advance();  // '('
  if (!at(TokenKind::Name)) {
    std::string hint;
    if (at(TokenKind::LParen)) hint = "one '(' too many";
    if (at(TokenKind::RParen)) hint = "remove the empty '()'";
    expected("a predicate name in " + std::string(context), std::move(hint));
    recover_form(before);
    return false;
  }
  const Token pred = advance();
  out.predicate = lowercase(pred.text);
  if (!terms_until_close(out.args, allow_variables, pred.text)) return false;
  out.origin.range = SourceRange{open_paren.range.begin, last_end_};
  return true;
}

bool Parser::function_term(FunctionTerm& out, bool allow_variables) {
  const Token open_paren = cur_;
  if (!at(TokenKind::LParen)) {
    expected("a function term such as '(total-cost)'");
    return false;
  }
  const int before = depth_;
  advance();
  if (!name(out.function, "a function name")) {
    recover_form(before);
    return false;
  }
  if (!terms_until_close(out.args, allow_variables, out.function)) return false;
  out.origin.range = SourceRange{open_paren.range.begin, last_end_};
  return true;
}

bool Parser::condition(Condition& out, bool allow_variables, std::size_t nesting) {
  const Token open_paren = cur_;
  if (!at(TokenKind::LParen)) {
    expected("'(' to start a condition");
    if (!at(TokenKind::RParen) && !at(TokenKind::End)) advance();
    return false;
  }
  const int before = depth_;
  if (nesting > options_.max_nesting) {
    error("pddl.syntax.too-deep", cur_.range,
          "conditions nested more than " + std::to_string(options_.max_nesting) + " levels deep",
          "flatten the nested (and ...) forms");
    advance();
    recover_form(before);
    return false;
  }
  out.origin.range.begin = open_paren.range.begin;
  if (ahead().kind == TokenKind::RParen) {  // `()`: the empty condition
    advance();
    advance();
    out.kind = Condition::Kind::And;
    out.origin.range.end = last_end_;
    return true;
  }
  if (ahead().kind == TokenKind::Name) {
    const std::string_view head = ahead().text;
    if (iequals(head, "and")) {
      advance();
      advance();
      out.kind = Condition::Kind::And;
      if (nesting == 0 && conjunction_hint_ > 0) out.children.reserve(std::exchange(conjunction_hint_, 0));
      bool ok = true;
      while (!at(TokenKind::RParen) && !at(TokenKind::End)) {
        if (at_section_start()) return false;  // missing ')': the section loop reports it
        Condition child;
        if (condition(child, allow_variables, nesting + 1)) {
          out.children.push_back(std::move(child));
        } else {
          ok = false;
          if (depth_ <= before) return false;  // the failure closed our form too
        }
      }
      if (!close("'(and'")) return false;
      out.origin.range.end = last_end_;
      return ok;
    }
    if (iequals(head, "not")) {
      advance();
      advance();
      out.kind = Condition::Kind::Not;
      Condition child;
      if (at(TokenKind::LParen) && ahead().kind == TokenKind::Name &&
          (iequals(ahead().text, "and") || iequals(ahead().text, "or") || iequals(ahead().text, "not") ||
           iequals(ahead().text, "imply") || iequals(ahead().text, "exists") || iequals(ahead().text, "forall"))) {
        unsupported("negation of '(" + lowercase(ahead().text) + " ...)'", cur_.range, ":disjunctive-preconditions");
        recover_form(before);
        return false;
      }
      if (!condition(child, allow_variables, nesting + 1)) {
        if (depth_ > before) recover_form(before);
        return false;
      }
      out.children.push_back(std::move(child));
      if (!close("'(not'")) {
        recover_form(before);
        return false;
      }
      out.origin.range.end = last_end_;
      return true;
    }
    if (iequals(head, "or") || iequals(head, "imply") || iequals(head, "exists") || iequals(head, "forall")) {
      const std::string_view req = (iequals(head, "or") || iequals(head, "imply")) ? ":disjunctive-preconditions"
                                   : iequals(head, "exists")                       ? ":existential-preconditions"
                                                                                   : ":universal-preconditions";
      unsupported("'(" + lowercase(head) + " ...)' in a condition",
                  SourceRange{open_paren.range.begin, ahead().range.end}, req);
      advance();
      recover_form(before);
      return false;
    }
    if (head == "=") {
      advance();
      advance();
      out.kind = Condition::Kind::Equal;
      out.atom.predicate = "=";
      out.atom.origin.range = open_paren.range;
      if (!terms_until_close(out.atom.args, allow_variables, "=")) return false;
      if (out.atom.args.size() != 2) {
        error("pddl.check.arity", SourceRange{open_paren.range.begin, last_end_},
              "'=' compares exactly two terms, found " + std::to_string(out.atom.args.size()));
        return false;
      }
      out.origin.range.end = last_end_;
      return true;
    }
  }
  out.kind = Condition::Kind::Atom;
  if (!atom(out.atom, allow_variables, "a condition")) return false;
  out.origin.range.end = last_end_;
  return true;
}

bool Parser::cost_increase(CostIncrease& out) {
  const Token open_paren = cur_;
  const int before = depth_;
  advance();  // '('
  advance();  // increase
  if (!function_term(out.target, true)) {
    recover_form(before);
    return false;
  }
  if (at(TokenKind::Number)) {
    const Token t = advance();
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
    if (ec != std::errc() || ptr != t.text.data() + t.text.size()) {
      unsupported("the non-integer cost '" + std::string(t.text) + "'", t.range);
      recover_form(before);
      return false;
    }
    if (value < 0) {
      error("pddl.syntax.negative-cost", t.range, "action costs must not be negative");
      recover_form(before);
      return false;
    }
    out.constant = value;
  } else if (at(TokenKind::LParen)) {
    FunctionTerm amount;
    if (!function_term(amount, true)) {
      recover_form(before);
      return false;
    }
    out.function = std::move(amount);
  } else {
    expected("a number or a function term as the amount of '(increase'");
    recover_form(before);
    return false;
  }
  if (!close("'(increase'")) {
    recover_form(before);
    return false;
  }
  out.origin.range = SourceRange{open_paren.range.begin, last_end_};
  return true;
}

bool Parser::effect_item(Effect& out, std::size_t nesting) {
  const Token open_paren = cur_;
  const int before = depth_;
  if (!at(TokenKind::LParen)) {
    expected("'(' to start an effect");
    if (!at(TokenKind::RParen) && !at(TokenKind::End)) advance();
    return false;
  }
  if (nesting > options_.max_nesting) {
    error("pddl.syntax.too-deep", cur_.range,
          "effects nested more than " + std::to_string(options_.max_nesting) + " levels deep");
    advance();
    recover_form(before);
    return false;
  }
  if (ahead().kind == TokenKind::RParen) {  // `()`
    advance();
    advance();
    return true;
  }
  if (ahead().kind == TokenKind::Name) {
    const std::string_view head = ahead().text;
    if (iequals(head, "and")) {
      advance();
      advance();
      bool ok = true;
      while (!at(TokenKind::RParen) && !at(TokenKind::End)) {
        if (at_section_start()) return false;  // missing ')': the section loop reports it
        if (!effect_item(out, nesting + 1)) {
          ok = false;
          if (depth_ <= before) return false;
        }
      }
      if (!close("'(and'")) return false;
      return ok;
    }
    if (iequals(head, "not")) {
      advance();
      advance();
      Literal lit;
      lit.negated = true;
      if (!at(TokenKind::LParen)) {
        expected("an atom after 'not'");
        recover_form(before);
        return false;
      }
      if (!atom(lit.atom, true, "a negative effect")) {
        if (depth_ > before) recover_form(before);
        return false;
      }
      if (!close("'(not'")) {
        recover_form(before);
        return false;
      }
      lit.origin.range = SourceRange{open_paren.range.begin, last_end_};
      out.literals.push_back(std::move(lit));
      return true;
    }
    if (iequals(head, "increase")) {
      CostIncrease inc;
      if (!cost_increase(inc)) return false;
      out.increases.push_back(std::move(inc));
      return true;
    }
    const bool conditional = iequals(head, "when");
    if (conditional || iequals(head, "forall") || iequals(head, "decrease") || iequals(head, "assign") ||
        iequals(head, "scale-up") || iequals(head, "scale-down")) {
      unsupported("'(" + lowercase(head) + " ...)' in an effect",
                  SourceRange{open_paren.range.begin, ahead().range.end},
                  conditional               ? ":conditional-effects"
                  : iequals(head, "forall") ? ":conditional-effects"
                                            : ":numeric-fluents");
      advance();
      recover_form(before);
      return false;
    }
  }
  Literal lit;
  if (!atom(lit.atom, true, "an effect")) return false;
  lit.origin.range = lit.atom.origin.range;
  out.literals.push_back(std::move(lit));
  return true;
}

bool Parser::effect(Effect& out) {
  out.origin.range.begin = cur_.range.begin;
  const bool ok = effect_item(out, 0);
  out.origin.range.end = last_end_;
  return ok;
}

std::vector<Requirement> Parser::requirements() {
  std::vector<Requirement> out;
  while (at(TokenKind::Keyword)) {
    const Token t = advance();
    const std::string req = lowercase(t.text);
    const auto it = std::find_if(std::begin(kRequirements), std::end(kRequirements),
                                 [&](const RequirementInfo& r) { return r.name == req; });
    if (it == std::end(kRequirements)) {
      std::string hint;
      std::size_t best = 3;
      for (const RequirementInfo& r : kRequirements) {
        // a cheap closeness test is enough for a handful of names: shared prefix length
        std::size_t common = 0;
        while (common < r.name.size() && common < req.size() && r.name[common] == req[common]) ++common;
        if (common > best) {
          best = common;
          hint = "did you mean '" + std::string(r.name) + "'?";
        }
      }
      error("pddl.syntax.unknown-requirement", t.range, "unknown requirement '" + req + "'", std::move(hint));
      continue;
    }
    if (!it->supported) {
      unsupported("the requirement '" + req + "'", t.range);
      continue;
    }
    out.push_back(Requirement{req, Origin{t.range}});
  }
  if (!at(TokenKind::RParen)) {
    expected("a requirement such as ':strips' or ')'", at(TokenKind::Name) ? "requirements start with ':'" : "");
  }
  return out;
}

bool check_input(std::string_view text, const std::string& file, Diagnostics& diagnostics) {
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    // Locate the NUL for the message; binary files rarely have many lines before one.
    SourcePos pos{1, 1, static_cast<std::uint32_t>(nul)};
    for (std::size_t i = 0; i < nul; ++i) {
      if (text[i] == '\n') {
        ++pos.line;
        pos.column = 1;
      } else {
        ++pos.column;
      }
    }
    diagnostics.error("pddl.input.binary", file, SourceRange{pos, pos},
                      "this is not a text file (it contains a NUL byte)", "pass a PDDL text file");
    return false;
  }
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos) {
    const SourcePos start{1, 1, 0};
    diagnostics.error("pddl.input.empty", file, SourceRange{start, start}, "the file is empty",
                      "a PDDL file starts with '(define'");
    return false;
  }
  return true;
}

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// Offset of the '(' of the first "(define" at or after `from` (any case, spaces allowed
// after the '('), or npos.
std::size_t find_define(std::string_view text, std::size_t from) {
  for (std::size_t i = text.find('(', from); i != std::string_view::npos; i = text.find('(', i + 1)) {
    std::size_t j = i + 1;
    while (j < text.size() && is_space(text[j])) ++j;
    if (iequals(text.substr(j, 6), "define") &&
        (j + 6 == text.size() || !std::isalnum(static_cast<unsigned char>(text[j + 6])))) {
      return i;
    }
  }
  return std::string_view::npos;
}

std::string first_line_from(std::string_view text, std::size_t offset, std::size_t max = 60) {
  std::size_t end = text.find('\n', offset);
  if (end == std::string_view::npos) end = text.size();
  std::string line(text.substr(offset, std::min(end - offset, max)));
  while (!line.empty() && is_space(line.back())) line.pop_back();
  return line;
}

}  // namespace

std::size_t skip_space_and_comments(std::string_view text, std::size_t offset) {
  while (offset < text.size()) {
    if (is_space(text[offset])) {
      ++offset;
    } else if (text[offset] == ';') {
      offset = text.find('\n', offset);
      if (offset == std::string_view::npos) return text.size();
    } else {
      break;
    }
  }
  return offset;
}

std::optional<std::size_t> skip_leading_prose(std::string_view text, const std::string& file,
                                              Diagnostics& diagnostics) {
  // Text before `(define` that is not PDDL at all: an LLM's prose or a Markdown fence.
  // One diagnostic for all of it; the lexer never sees it.
  const std::size_t start = skip_space_and_comments(text, 0);
  if (start >= text.size() || text[start] == '(') return 0;
  const std::uint32_t line =
      1 + static_cast<std::uint32_t>(std::count(text.begin(), text.begin() + static_cast<long>(start), '\n'));
  const std::size_t line_start = text.rfind('\n', start) == std::string_view::npos ? 0 : text.rfind('\n', start) + 1;
  const SourcePos begin{line, static_cast<std::uint32_t>(start - line_start + 1), static_cast<std::uint32_t>(start)};
  const std::string first = first_line_from(text, start);
  const SourceRange where{begin, SourcePos{line, begin.column + static_cast<std::uint32_t>(first.size()),
                                           static_cast<std::uint32_t>(start + first.size())}};
  if (text.substr(start, 3) == "```") {
    diagnostics.error("pddl.syntax.markdown-fence", file, where, "Markdown code fence before '(define'",
                      "send only the PDDL, without ``` lines");
  } else {
    diagnostics.error("pddl.syntax.prose", file, where, "expected '(define', found text: '" + first + "'",
                      "the reply must contain only PDDL: remove the text before '(define'");
  }
  const std::size_t define = find_define(text, start);
  if (define == std::string_view::npos) return std::nullopt;
  return define;
}

bool parse_header(Parser& p, std::string_view kind, std::string& name, Origin& name_origin) {
  // Skip anything else before `(define`, reporting it once.
  bool reported = false;
  while (!p.at_form("define")) {
    if (p.at(TokenKind::End)) {
      if (!reported) {
        p.error("pddl.syntax.expected", p.cur().range,
                "expected '(define (" + std::string(kind) + " NAME) ...)', found end of file");
      }
      return false;
    }
    if (!reported) {
      reported = true;
      p.error("pddl.syntax.expected", p.cur().range, "expected '(define', found " + Parser::describe_token(p.cur()),
              "the text must contain only PDDL: remove any prose before '(define'");
    }
    if (p.at(TokenKind::LParen)) {
      const int before = p.depth();
      p.advance();
      p.skip_to_depth(before);
    } else {
      p.advance();
    }
  }
  p.advance();  // '('
  p.advance();  // define
  if (!p.at(TokenKind::LParen)) {
    p.expected("'(" + std::string(kind) + " NAME)' after 'define'");
    return false;
  }
  const int before = p.depth();
  p.advance();
  if (!p.at(TokenKind::Name) || !iequals(p.cur().text, kind)) {
    const bool other = p.at(TokenKind::Name) && (iequals(p.cur().text, "domain") || iequals(p.cur().text, "problem"));
    if (other) {
      p.error("pddl.syntax.wrong-file-kind", p.cur().range,
              "this is a " + lowercase(p.cur().text) + " file; a " + std::string(kind) + " was expected",
              "check the order of the files: the domain comes first");
    } else {
      p.expected("'" + std::string(kind) + "'");
    }
    p.skip_to_depth(before);
    return false;
  }
  p.advance();
  const Token n = p.cur();
  if (!p.name(name, "the " + std::string(kind) + "'s name")) {
    p.skip_to_depth(before);
    return false;
  }
  name_origin.range = n.range;
  if (!p.close("'(" + std::string(kind) + "'")) p.skip_to_depth(before);
  return true;
}

namespace {

// Parses one section's body (its '(' and keyword consumed) and its closing ')'.
void run_section(Parser& p, int before, const Token& keyword, const std::string& key,
                 const std::function<bool(const Token&, const std::string&)>& body) {
  const bool ok = body(keyword, key);
  if (p.depth() > before && p.at_section_start()) {
    // `(:init ... (:goal`: the section (or a form inside it) lacks its ')'.
    const int missing = p.depth() - before;
    Diagnostic* d = p.error("pddl.syntax.unbalanced", SourceRange{p.last_end(), p.last_end()},
                            "missing " + (missing == 1 ? std::string("')'") : std::to_string(missing) + " ')'") +
                                " to close '(" + key + "' before '(" + lowercase(p.ahead().text) + "'",
                            "add ')' at the end of the '" + key + "' section");
    if (d != nullptr) d->notes.push_back({p.file(), keyword.range, "'(" + key + "' opened here"});
    while (p.depth() > before) p.assume_closed();
    return;
  }
  if (!ok) {
    if (p.depth() > before) p.skip_to_depth(before);
    return;
  }
  if (p.depth() <= before) return;  // a missing ')' was found and compensated inside the body
  if (!p.close("'(" + key + "'")) p.skip_to_depth(before);
}

}  // namespace

void for_each_section(Parser& p, std::string_view what, const std::vector<std::string_view>& known,
                      const std::function<bool(const Token& keyword, const std::string& key)>& body) {
  p.set_section_keywords(known);
  std::vector<std::string> seen;
  while (!p.at(TokenKind::RParen)) {
    if (p.at(TokenKind::End)) {
      p.report_unclosed_at_end();
      return;
    }
    if (p.at(TokenKind::LParen) && p.ahead().kind == TokenKind::Name &&
        std::find(known.begin(), known.end(), ":" + lowercase(p.ahead().text)) != known.end()) {
      // `(init ...)`: the section keyword without its ':'. Say so, then read it as meant.
      const std::string key = ":" + lowercase(p.ahead().text);
      p.error("pddl.syntax.expected", p.cur().range,
              "expected a section keyword, found name '" + std::string(p.ahead().text) + "'",
              "section names start with ':': write '(" + key + "'");
      const int before = p.depth();
      p.advance();
      const Token keyword = p.advance();
      run_section(p, before, keyword, key, body);
      continue;
    }
    if (!p.at(TokenKind::LParen) || p.ahead().kind != TokenKind::Keyword) {
      std::string hint;
      if (p.at(TokenKind::LParen) && p.ahead().kind == TokenKind::Name) {
        hint = "an extra ')' may have closed the previous section early";
      }
      if (p.at(TokenKind::Keyword)) hint = "sections are written '(" + std::string(p.cur().text) + " ...)'";
      p.expected("a section such as '(" + std::string(known.front()) + " ...)' in the " + std::string(what),
                 std::move(hint));
      if (p.at(TokenKind::LParen)) {
        const int before = p.depth();
        p.advance();
        p.skip_to_depth(before);
      } else {
        p.advance();
      }
      continue;
    }
    const int before = p.depth();
    p.advance();  // '('
    const Token keyword = p.advance();
    const std::string key = lowercase(keyword.text);
    const bool is_known = std::any_of(known.begin(), known.end(), [&](std::string_view k) { return k == key; });
    if (!is_known) {
      std::string hint;
      for (std::string_view k : known) {
        if (k.size() > 2 && key.size() > 2 && k.substr(0, 3) == key.substr(0, 3))
          hint = "did you mean '" + std::string(k) + "'?";
      }
      p.error("pddl.syntax.unknown-section", keyword.range, "unknown section '" + key + "' in the " + std::string(what),
              std::move(hint));
      p.skip_to_depth(before);
      continue;
    }
    if (key != ":action" && std::find(seen.begin(), seen.end(), key) != seen.end()) {
      p.error("pddl.syntax.duplicate-section", keyword.range,
              "second '" + key + "' section in the " + std::string(what), "merge the two sections into one");
    }
    seen.push_back(key);
    run_section(p, before, keyword, key, body);
  }
}

void finish_define(Parser& p, std::string_view what, const std::vector<std::string_view>& sections,
                   const std::function<void()>& more_sections) {
  const std::string_view text = p.lexer().text();
  while (p.at(TokenKind::RParen)) {
    const Token close = p.cur();
    p.close_final();
    const std::size_t rest = skip_space_and_comments(text, close.range.end.offset);
    if (rest >= text.size()) return;
    // `... (clear-table basket)))\n (:goal ...)`: one ')' too many closed the form early.
    std::size_t k = rest + 1;
    while (k < text.size() && is_space(text[k])) ++k;
    std::size_t e = k;
    while (e < text.size() && (std::isalnum(static_cast<unsigned char>(text[e])) || text[e] == ':' || text[e] == '-'))
      ++e;
    const std::string keyword = lowercase(text.substr(k, e - k));
    const bool section = text[rest] == '(' && std::find(sections.begin(), sections.end(), keyword) != sections.end();
    if (section) {
      p.error("pddl.syntax.unbalanced", close.range,
              "extra ')': it closes the " + std::string(what) + " before its '(" + keyword + "' section",
              "remove this ')'");
      p.restart_at(rest);
      more_sections();
      continue;
    }
    p.lexer().skip_to(rest);  // only to learn the position: the text after is not lexed
    const SourcePos begin = p.lexer().position();
    const std::string line = first_line_from(text, rest);
    const SourceRange where{
        begin, SourcePos{begin.line, begin.column + static_cast<std::uint32_t>(std::max<std::size_t>(1, line.size())),
                         static_cast<std::uint32_t>(rest + line.size())}};
    if (text[rest] == ')') {
      p.error("pddl.syntax.unbalanced", SourceRange{begin, SourcePos{begin.line, begin.column + 1, begin.offset + 1}},
              "extra ')' after the end of the " + std::string(what), "remove it");
    } else if (text.substr(rest, 3) == "```") {
      p.error("pddl.syntax.markdown-fence", where, "Markdown code fence after the " + std::string(what),
              "send only the PDDL, without ``` lines");
    } else if (text[rest] == '(') {
      p.error("pddl.syntax.trailing", where, "a second form after the end of the " + std::string(what),
              "a file holds one '(define ...)'; remove the text after its final ')'");
    } else {
      p.error("pddl.syntax.trailing", where, "unexpected text '" + line + "' after the end of the " + std::string(what),
              "the reply must contain only PDDL: remove the text after the final ')'");
    }
    return;
  }
}

}  // namespace nesy::pddl::detail
