// Atoms, conditions (preconditions, goals) and effects, with cost increases.

#include "pddl/parser.h"

#include <charconv>
#include <utility>

namespace nesy::pddl::detail {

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

}  // namespace nesy::pddl::detail
