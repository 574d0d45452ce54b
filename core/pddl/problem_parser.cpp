#include "pddl/parse.h"
#include "pddl/parser.h"
#include "pddl/writer.h"

#include <algorithm>
#include <charconv>

namespace nesy::pddl {

using detail::iequals;
using detail::Parser;

namespace {

const std::vector<std::string_view> kProblemSections = {":objects", ":domain", ":requirements", ":init",
                                                        ":goal",    ":metric", ":constraints"};

bool parse_init(Parser& p, Problem& problem, std::size_t capacity_hint) {
  // Reserving up front spares a 5 MB problem a dozen reallocations of its fact list;
  // pages reserved but never written cost nothing.
  problem.init.reserve(problem.init.size() + capacity_hint);
  const int section_depth = p.depth();
  while (!p.at(TokenKind::End) && !p.at_section_start()) {
    if (p.at(TokenKind::RParen)) {
      if (p.depth() == section_depth) break;
      p.advance();  // closes a stray (and ...) reported below
      continue;
    }
    if (!p.at(TokenKind::LParen)) {
      std::string hint;
      if (p.at(TokenKind::Name))
        hint = "each fact is written in parentheses: '(" + std::string(p.cur().text) + " ...)'";
      p.expected("'(' starting a fact in ':init'", std::move(hint));
      p.advance();
      continue;
    }
    const int before = p.depth();
    if (p.at_form("not")) {
      p.error("pddl.syntax.negative-init", p.cur().range, "negative fact in ':init'",
              "':init' lists what is true; anything not listed is false, so leave the atom out");
      p.advance();
      p.skip_to_depth(before);
      continue;
    }
    if (p.at_form("and")) {
      p.error("pddl.syntax.expected", p.ahead().range, "'(and ...)' in ':init'",
              "list the facts directly inside ':init'");
      p.advance();
      p.advance();
      continue;  // read the facts inside; the extra ')' closes the and
    }
    if (p.at_form("=")) {
      const Token open = p.advance();
      p.advance();
      FunctionValue fv;
      if (!p.function_term(fv.term, false)) {
        p.skip_to_depth(before);
        continue;
      }
      if (!p.at(TokenKind::Number)) {
        p.expected("a number as the function's initial value");
        p.skip_to_depth(before);
        continue;
      }
      const Token num = p.advance();
      const auto [ptr, ec] = std::from_chars(num.text.data(), num.text.data() + num.text.size(), fv.value);
      if (ec != std::errc() || ptr != num.text.data() + num.text.size()) {
        p.unsupported("the non-integer value '" + std::string(num.text) + "'", num.range);
      }
      if (!p.close("'(='")) {
        p.skip_to_depth(before);
        continue;
      }
      fv.origin.range = SourceRange{open.range.begin, p.last_end()};
      problem.init_values.push_back(std::move(fv));
      continue;
    }
    Atom atom;
    if (p.atom(atom, false, "':init'")) problem.init.push_back(std::move(atom));
  }
  return true;
}

bool parse_metric(Parser& p, Problem& problem) {
  const Token dir = p.cur();
  std::string direction;
  if (!p.name(direction, "'minimize'")) return false;
  if (direction != "minimize") {
    p.unsupported("the metric direction '" + direction + "'", dir.range);
    return false;
  }
  FunctionTerm term;
  const Token at = p.cur();
  if (!p.function_term(term, false)) return false;
  if (term.function != "total-cost" || !term.args.empty()) {
    p.unsupported("a metric other than '(total-cost)'", at.range, ":numeric-fluents");
    return false;
  }
  problem.minimize_total_cost = true;
  return true;
}

}  // namespace

std::optional<Problem> parse_problem(std::string_view text, const std::string& file, Diagnostics& diagnostics,
                                     const ParseOptions& options) {
  if (!detail::check_input(text, file, diagnostics)) return std::nullopt;
  const auto start = detail::skip_leading_prose(text, file, diagnostics);
  if (!start) return std::nullopt;
  Parser p(text, file, diagnostics, options, {}, *start);
  Problem problem;
  // Every fact and goal atom opens a '(': an upper bound for the sizes of :init and the goal.
  const auto forms = static_cast<std::size_t>(std::count(text.begin(), text.end(), '('));
  problem.origin.range.begin = p.cur().range.begin;
  if (!detail::parse_header(p, "problem", problem.name, problem.name_origin)) return std::nullopt;
  bool have_goal = false;
  const auto section = [&](const Token& keyword, const std::string& key) {
    if (key == ":domain") {
      problem.domain_name_origin.range = p.cur().range;
      return p.name(problem.domain_name, "the domain's name");
    }
    if (key == ":requirements") {
      auto reqs = p.requirements();
      problem.requirements.insert(problem.requirements.end(), reqs.begin(), reqs.end());
      return true;
    }
    if (key == ":objects") {
      auto objects = p.typed_list(TokenKind::Name, "the objects");
      problem.objects.insert(problem.objects.end(), objects.begin(), objects.end());
      return true;
    }
    if (key == ":init") return parse_init(p, problem, forms);
    if (key == ":goal") {
      have_goal = true;
      p.set_conjunction_capacity_hint(forms - std::min(forms, problem.init.size()));
      if (!p.condition(problem.goal, false, 0)) return false;
      if (p.at(TokenKind::LParen) && !p.at_section_start()) {
        // `(:goal (on a b) (on b c))`: several conditions without (and ...).
        p.error("pddl.syntax.expected", p.cur().range, "':goal' takes one condition, found a second one here",
                "combine the conditions with '(and ...)': (:goal (and " + to_pddl(problem.goal) + " ...))");
        return false;
      }
      return true;
    }
    if (key == ":metric") return parse_metric(p, problem);
    p.unsupported("the section '" + key + "'", keyword.range, ":constraints");
    return false;
  };
  detail::for_each_section(p, "problem", kProblemSections, section);
  detail::finish_define(p, "problem", kProblemSections,
                        [&] { detail::for_each_section(p, "problem", kProblemSections, section); });
  problem.origin.range.end = p.last_end();
  if (problem.domain_name.empty() && !diagnostics.has_errors()) {
    p.error("pddl.syntax.expected", problem.name_origin.range,
            "problem '" + problem.name + "' has no '(:domain NAME)'");
  }
  if (!have_goal && !diagnostics.has_errors()) {
    p.error("pddl.syntax.expected", problem.name_origin.range, "problem '" + problem.name + "' has no '(:goal ...)'");
  }
  return problem;
}

FileKind detect_file_kind(std::string_view text) {
  Diagnostics ignored(1);
  Lexer lexer(text.substr(0, 1 << 16), "", ignored);
  // `( define ( domain|problem`, allowing prose before it
  Token window[4];
  for (int i = 0; i < 4; ++i) window[i] = lexer.next();
  for (int guard = 0; guard < 4096 && window[0].kind != TokenKind::End; ++guard) {
    if (window[0].kind == TokenKind::LParen && iequals(window[1].text, "define") &&
        window[2].kind == TokenKind::LParen) {
      if (iequals(window[3].text, "domain")) return FileKind::Domain;
      if (iequals(window[3].text, "problem")) return FileKind::Problem;
      return FileKind::Unknown;
    }
    for (int i = 0; i < 3; ++i) window[i] = window[i + 1];
    window[3] = lexer.next();
  }
  return FileKind::Unknown;
}

}  // namespace nesy::pddl
