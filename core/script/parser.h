#pragma once

// Parser for the robot-program subset of Python (docs/script.md). Everything outside the
// subset is refused by name: "SyntaxError: 'import' is not supported in robot programs".
// Throws ScriptError on the first error, as CPython does.

#include <cstddef>
#include <string_view>

#include "script/ast.h"

namespace nesy::script {

struct ParseLimits {
  std::size_t max_string_length = 1'000'000;
  // The depth of one expression's tree: each operator, call, subscript and display is a level
  // (`- - - 1` is 4 deep, `print(-x)` 3). Deeper is "RecursionError: maximum recursion depth
  // exceeded during compilation", CPython's error, which CPython itself raises only near 3000
  // levels: a deliberate difference (docs/script.md) that keeps the tree walk far from the C++
  // stack's end. The parser's own recursion is bounded at twice this (brackets recurse without
  // adding a level, and the lexer allows 200 of them: CPython's "too many nested parentheses").
  int max_expression_depth = 1000;
};

[[nodiscard]] ast::Module parse_program(std::string_view source, const ParseLimits& limits = {});

}  // namespace nesy::script
