#include <charconv>

#include "pddl/parse.h"
#include "pddl/parser.h"

namespace nesy::pddl {

using detail::Parser;

namespace {

// "; cost = 12 (unit cost)" as Fast Downward writes it.
std::optional<std::int64_t> cost_in_comment(std::string_view comment) {
  std::size_t i = comment.find_first_not_of(" \t");
  if (i == std::string_view::npos || comment.substr(i, 4) != "cost") return std::nullopt;
  i = comment.find_first_not_of(" \t", i + 4);
  if (i == std::string_view::npos || comment[i] != '=') return std::nullopt;
  i = comment.find_first_not_of(" \t", i + 1);
  if (i == std::string_view::npos) return std::nullopt;
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(comment.data() + i, comment.data() + comment.size(), value);
  if (ec != std::errc()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<Plan> parse_plan(std::string_view text, const std::string& file, Diagnostics& diagnostics) {
  if (text.find('\0') != std::string_view::npos) {
    (void)detail::check_input(text, file, diagnostics);
    return std::nullopt;
  }
  Plan plan;
  // An empty plan (nothing but comments) is legal: the goal may already hold.
  Parser p(text, file, diagnostics, ParseOptions{}, [&](std::string_view comment, SourceRange) {
    if (auto cost = cost_in_comment(comment)) plan.declared_cost = cost;
  });
  while (!p.at(TokenKind::End)) {
    if (!p.at(TokenKind::LParen)) {
      std::string hint = "a plan lists one '(action arg ...)' per line";
      p.expected("'(' starting a plan step", std::move(hint));
      p.advance();
      continue;
    }
    const int before = p.depth();
    const Token open = p.advance();
    PlanStep step;
    if (!p.name(step.action, "an action name")) {
      p.skip_to_depth(before);
      continue;
    }
    bool ok = true;
    while (!p.at(TokenKind::RParen) && !p.at(TokenKind::End)) {
      if (p.at(TokenKind::Name)) {
        step.args.push_back(lowercase(p.advance().text));
        continue;
      }
      if (p.at(TokenKind::LParen)) {
        p.error("pddl.syntax.unbalanced", SourceRange{p.last_end(), p.last_end()},
                "missing ')' after step '(" + step.action + "': a new '(' starts before it is closed");
        p.assume_closed();
        break;
      }
      p.expected("an object name or ')' in plan step '(" + step.action + "'");
      p.advance();
      ok = false;
    }
    if (p.at(TokenKind::RParen)) {
      p.advance();
    } else if (p.at(TokenKind::End)) {
      p.report_unclosed_at_end();
      ok = false;
    }
    step.origin.range = SourceRange{open.range.begin, p.last_end()};
    if (ok) plan.steps.push_back(std::move(step));
  }
  return plan;
}

}  // namespace nesy::pddl
