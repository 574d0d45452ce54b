#pragma once

// Reading PDDL: domains, problems and plans. Every function reports what it finds wrong
// into `diagnostics` (with file, line and column) and returns the tree it could build.
// The result is empty only when not even the header `(define (domain NAME)` could be
// read; otherwise it holds every section that parsed, so a checker or an editor can
// still work with it. Callers decide by `diagnostics.has_errors()`.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "pddl/ast.h"
#include "pddl/diagnostic.h"

namespace nesy::pddl {

struct ParseOptions {
  // Deeper nesting of conditions is refused with pddl.syntax.too-deep; the parser is
  // recursive only over conditions and effects, so this bounds its stack use.
  std::size_t max_nesting = 128;
};

[[nodiscard]] std::optional<Domain> parse_domain(std::string_view text, const std::string& file,
                                                 Diagnostics& diagnostics, const ParseOptions& options = {});
[[nodiscard]] std::optional<Problem> parse_problem(std::string_view text, const std::string& file,
                                                   Diagnostics& diagnostics, const ParseOptions& options = {});
// A plan in IPC format: one `(action arg...)` per line, ';' comments, "; cost = N".
[[nodiscard]] std::optional<Plan> parse_plan(std::string_view text, const std::string& file, Diagnostics& diagnostics);

enum class FileKind { Domain, Problem, Unknown };

// Looks at the header only: `(define (domain ...` or `(define (problem ...`.
[[nodiscard]] FileKind detect_file_kind(std::string_view text);

}  // namespace nesy::pddl
