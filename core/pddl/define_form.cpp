// The (define ...) form around domains and problems: what is not PDDL before and after it,
// its header, and the walk over its (:keyword ...) sections.

#include "pddl/parser.h"

#include <algorithm>
#include <cctype>

namespace nesy::pddl::detail {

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
    p.skip_form_or_token();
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
      p.skip_form_or_token();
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
