#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "pddl/diagnostic.h"

namespace nesy::pddl {

// Compiler style, with the offending line and a caret under the range:
//   problem.pddl:7:5: error: unknown object 'blue' ... [pddl.check.unknown-object]
//       7 |     (on blue block red_block)
//         |         ^~~~~~~~~~
//   hint: did you mean 'blue_block'?
// `source` is the text of the diagnostic's file, or empty to print no snippet.
[[nodiscard]] std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view source);

// The line `line` (1-based) of `text`, without its newline; empty when out of range.
[[nodiscard]] std::string_view line_of(std::string_view text, std::uint32_t line);

// {"diagnostics":[{"severity","code","file","line","column","end_line","end_column",
//   "message","hint","notes":[...]}]} as README "Command line" specifies.
[[nodiscard]] std::string diagnostics_to_json(const std::vector<Diagnostic>& diagnostics);

}  // namespace nesy::pddl
