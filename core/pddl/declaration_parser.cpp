// Declarations: typed lists of names or variables, and :requirements.

#include "pddl/parser.h"

#include <algorithm>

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
    skip_form_or_token();
  }
  assign({"object"});
  return items;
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

}  // namespace nesy::pddl::detail
