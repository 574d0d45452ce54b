#include <algorithm>

#include "pddl/parse.h"
#include "pddl/parser.h"

namespace nesy::pddl {

using detail::iequals;
using detail::Parser;

namespace {

const std::vector<std::string_view> kDomainSections = {":requirements", ":types",           ":constants",
                                                       ":predicates",   ":functions",       ":action",
                                                       ":derived",      ":durative-action", ":constraints"};

bool parse_predicates(Parser& p, std::vector<PredicateDecl>& out) {
  while (p.at(TokenKind::LParen) && !p.at_section_start()) {
    const int before = p.depth();
    const Token open = p.advance();
    PredicateDecl decl;
    if (!p.name(decl.name, "a predicate name")) {
      p.skip_to_depth(before);
      continue;
    }
    decl.params = p.typed_list(TokenKind::Variable, "a predicate's parameters");
    if (!p.close("'(" + decl.name + "'")) {
      p.skip_to_depth(before);
      continue;
    }
    decl.origin.range = SourceRange{open.range.begin, p.last_end()};
    out.push_back(std::move(decl));
  }
  if (!p.at(TokenKind::RParen) && !p.at_section_start()) {
    p.expected("'(' starting a predicate declaration, or ')'");
    return false;
  }
  return true;
}

bool parse_functions(Parser& p, std::vector<FunctionDecl>& out) {
  while (p.at(TokenKind::LParen) && !p.at_section_start()) {
    const int before = p.depth();
    const Token open = p.advance();
    FunctionDecl decl;
    if (!p.name(decl.name, "a function name")) {
      p.skip_to_depth(before);
      continue;
    }
    decl.params = p.typed_list(TokenKind::Variable, "a function's parameters");
    if (!p.close("'(" + decl.name + "'")) {
      p.skip_to_depth(before);
      continue;
    }
    decl.origin.range = SourceRange{open.range.begin, p.last_end()};
    // An optional "- number" result type; numbers are the only one we support.
    if (p.at(TokenKind::Name) && p.cur().text == "-") {
      p.advance();
      std::string type;
      if (p.name(type, "a function type") && type != "number") {
        p.unsupported("the function type '" + type + "'", p.cur().range, ":object-fluents");
      }
    }
    out.push_back(std::move(decl));
  }
  if (!p.at(TokenKind::RParen) && !p.at_section_start()) {
    p.expected("'(' starting a function declaration, or ')'");
    return false;
  }
  return true;
}

bool parse_action(Parser& p, const Token& keyword, Action& action) {
  if (!p.name(action.name, "the action's name")) return false;
  action.origin.range.begin = keyword.range.begin;
  bool have_params = false, have_pre = false, have_eff = false;
  while (!p.at(TokenKind::RParen) && !p.at(TokenKind::End) && !p.at_section_start()) {
    if (!p.at(TokenKind::Keyword)) {
      p.expected("':parameters', ':precondition' or ':effect' in action '" + action.name + "'");
      return false;
    }
    const Token key = p.advance();
    const std::string k = lowercase(key.text);
    const auto duplicate = [&](bool& seen) {
      if (seen)
        p.error("pddl.syntax.duplicate-section", key.range, "second '" + k + "' in action '" + action.name + "'");
      seen = true;
    };
    if (k == ":parameters") {
      duplicate(have_params);
      const int before = p.depth();
      if (!p.open("the parameter list")) return false;
      action.params = p.typed_list(TokenKind::Variable, "the parameters of '" + action.name + "'");
      if (!p.close("the parameter list")) p.skip_to_depth(before);
    } else if (k == ":precondition") {
      duplicate(have_pre);
      if (!p.condition(action.precondition, true, 0)) {
        if (p.at_section_start()) return false;
      }
    } else if (k == ":effect") {
      duplicate(have_eff);
      if (!p.effect(action.effect)) {
        if (p.at_section_start()) return false;
      }
    } else {
      std::string hint;
      if (iequals(k, ":parameter") || iequals(k, ":params")) hint = "did you mean ':parameters'?";
      if (iequals(k, ":preconditions") || iequals(k, ":pre")) hint = "did you mean ':precondition'?";
      if (iequals(k, ":effects")) hint = "did you mean ':effect'?";
      p.error("pddl.syntax.expected", key.range,
              "expected ':parameters', ':precondition' or ':effect', found '" + k + "'", std::move(hint));
      return false;
    }
  }
  if (!have_eff) {
    p.error("pddl.syntax.expected", keyword.range, "action '" + action.name + "' has no ':effect'",
            "every action needs an effect");
  }
  action.origin.range.end = p.cur().range.end;
  return true;
}

}  // namespace

std::optional<Domain> parse_domain(std::string_view text, const std::string& file, Diagnostics& diagnostics,
                                   const ParseOptions& options) {
  if (!detail::check_input(text, file, diagnostics)) return std::nullopt;
  const auto start = detail::skip_leading_prose(text, file, diagnostics);
  if (!start) return std::nullopt;
  Parser p(text, file, diagnostics, options, {}, *start);
  Domain domain;
  domain.origin.range.begin = p.cur().range.begin;
  if (!detail::parse_header(p, "domain", domain.name, domain.name_origin)) return std::nullopt;
  const auto section = [&](const Token& keyword, const std::string& key) {
    if (key == ":requirements") {
      auto reqs = p.requirements();
      domain.requirements.insert(domain.requirements.end(), reqs.begin(), reqs.end());
      return true;
    }
    if (key == ":types") {
      auto types = p.typed_list(TokenKind::Name, "the type declarations");
      domain.types.insert(domain.types.end(), types.begin(), types.end());
      return true;
    }
    if (key == ":constants") {
      auto constants = p.typed_list(TokenKind::Name, "the constants");
      domain.constants.insert(domain.constants.end(), constants.begin(), constants.end());
      return true;
    }
    if (key == ":predicates") return parse_predicates(p, domain.predicates);
    if (key == ":functions") return parse_functions(p, domain.functions);
    if (key == ":action") {
      Action action;
      const bool ok = parse_action(p, keyword, action);
      if (!action.name.empty()) domain.actions.push_back(std::move(action));
      return ok;
    }
    const std::string_view requirement = key == ":derived"           ? ":derived-predicates"
                                         : key == ":durative-action" ? ":durative-actions"
                                                                     : ":constraints";
    p.unsupported("the section '" + key + "'", keyword.range, requirement);
    return false;
  };
  detail::for_each_section(p, "domain", kDomainSections, section);
  detail::finish_define(p, "domain", kDomainSections,
                        [&] { detail::for_each_section(p, "domain", kDomainSections, section); });
  domain.origin.range.end = p.last_end();
  return domain;
}

}  // namespace nesy::pddl
