#pragma once

// Internal to core/pddl: the token cursor and the grammar pieces shared by the domain,
// problem and plan parsers. Recovery works on parenthesis depth: a failed form is skipped
// up to its matching ')', so one run reports every independent error.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pddl/ast.h"
#include "pddl/diagnostic.h"
#include "pddl/lexer.h"
#include "pddl/parse.h"

namespace nesy::pddl::detail {

[[nodiscard]] bool iequals(std::string_view a, std::string_view b);

class Parser {
 public:
  using CommentHandler = std::function<void(std::string_view, SourceRange)>;
  // Reading starts at byte `start` (after prose that skip_leading_prose reported).
  Parser(std::string_view text, const std::string& file, Diagnostics& diagnostics, const ParseOptions& options,
         CommentHandler on_comment = {}, std::size_t start = 0);

  // --- tokens ---
  [[nodiscard]] const Token& cur() const { return cur_; }
  [[nodiscard]] const Token& ahead() const;
  [[nodiscard]] bool at(TokenKind kind) const { return cur_.kind == kind; }
  // cur is '(' and the next token is the keyword or name `word` (case-insensitive)
  [[nodiscard]] bool at_form(std::string_view word) const;
  Token advance();
  [[nodiscard]] int depth() const { return depth_; }
  [[nodiscard]] SourcePos last_end() const { return last_end_; }
  [[nodiscard]] Lexer& lexer() { return lexer_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] Diagnostics& diagnostics() { return diagnostics_; }

  // Consumes the define form's final ')' without reading past it: what follows is raw
  // text for check_trailing, not tokens.
  void close_final();
  // Re-reads tokens from byte `offset` (after close_final, or past prose).
  void restart_at(std::size_t offset);

  // --- structure ---
  bool open(std::string_view what);
  bool close(std::string_view what);
  // Consumes tokens until the depth is back to `target` (the form that was open at
  // `target + 1` has been closed), or the end of the text.
  void skip_to_depth(int target);
  // Skips what cannot be parsed here: a whole (...) form when one starts, else one token.
  void skip_form_or_token();
  // Treats the innermost open form as closed without consuming a ')': used when a
  // missing ')' is evident (a new section or form starts where ')' was expected).
  void assume_closed();
  [[nodiscard]] SourceRange opener(int depth) const;
  void report_unclosed_at_end();

  // --- diagnostics ---
  Diagnostic* error(std::string code, SourceRange range, std::string message, std::string hint = {});
  Diagnostic* expected(std::string_view what, std::string hint = {});
  void unsupported(std::string_view construct, SourceRange range, std::string_view requirement = {});
  [[nodiscard]] static std::string describe_token(const Token& token);

  // --- grammar ---
  // A `name` token, lower-cased.
  bool name(std::string& out, std::string_view what);
  // A typed list of names or ?variables up to the closing ')' (not consumed).
  std::vector<TypedName> typed_list(TokenKind element, std::string_view what);
  // `(pred term...)`; cur is '(' on entry. Variables only where allowed.
  bool atom(Atom& out, bool allow_variables, std::string_view context);
  bool function_term(FunctionTerm& out, bool allow_variables);
  bool condition(Condition& out, bool allow_variables, std::size_t nesting);
  // The next top-level (and ...) reserves room for this many conjuncts (a large goal).
  void set_conjunction_capacity_hint(std::size_t n) { conjunction_hint_ = n; }
  bool effect(Effect& out);
  std::vector<Requirement> requirements();
  // A form's body failed to parse: skip to its end and consume the ')'.
  void recover_form(int depth_before_open);

  // Section keywords of the file being parsed, for the "missing ')' before '(:goal'" check.
  void set_section_keywords(std::vector<std::string_view> keywords) { section_keywords_ = std::move(keywords); }
  [[nodiscard]] bool at_section_start() const;

 private:
  bool effect_item(Effect& out, std::size_t nesting);
  bool cost_increase(CostIncrease& out);
  bool terms_until_close(std::vector<Term>& out, bool allow_variables, std::string_view form_name);

  std::string file_;
  Diagnostics& diagnostics_;
  ParseOptions options_;
  mutable Lexer lexer_;
  Token cur_;
  mutable Token ahead_;
  mutable bool have_ahead_ = false;
  int depth_ = 0;
  SourcePos last_end_;  // end of the last consumed token: where a form just closed ends
  // Where each open '(' was, for notes; only the outermost kMaxOpeners are remembered so
  // that 10^6 nested parentheses cost no memory.
  static constexpr int kMaxOpeners = 256;
  std::vector<SourceRange> openers_;
  bool reported_end_ = false;
  std::vector<std::string_view> section_keywords_;
  std::size_t conjunction_hint_ = 0;
};

// Refuses text that is not PDDL at all (empty, binary) with one diagnostic.
bool check_input(std::string_view text, const std::string& file, Diagnostics& diagnostics);
// Reports prose or a Markdown fence before the first '(define' (one diagnostic) and
// returns where parsing should start; nullopt when there is no '(define' at all.
[[nodiscard]] std::optional<std::size_t> skip_leading_prose(std::string_view text, const std::string& file,
                                                            Diagnostics& diagnostics);
// Skips prose before `(define` and reads `(define (KIND NAME)`. Returns false if no header.
bool parse_header(Parser& p, std::string_view kind, std::string& name, Origin& name_origin);
// Walks the `(:keyword ...)` sections of a define form up to its closing ')'. For each,
// `body` is called with the keyword consumed (and its lower-case text); it parses up to (not including) the
// section's ')' and returns false on failure, after which the section is skipped.
// Unknown keywords are reported with the list of `known` ones.
void for_each_section(Parser& p, std::string_view what, const std::vector<std::string_view>& known,
                      const std::function<bool(const Token& keyword, const std::string& key)>& body);
// After the define form's last section: consumes its ')' and reports anything after it.
// An extra ')' that closed the form before a later section is reported, and parsing goes
// on with that section (`more_sections` is called to read the rest).
void finish_define(Parser& p, std::string_view what, const std::vector<std::string_view>& sections,
                   const std::function<void()>& more_sections);

// Offset of the first byte at or after `offset` that is neither whitespace nor in a comment.
[[nodiscard]] std::size_t skip_space_and_comments(std::string_view text, std::size_t offset);

}  // namespace nesy::pddl::detail
