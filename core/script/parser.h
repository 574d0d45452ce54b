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
  int max_expression_depth = 200;
};

[[nodiscard]] ast::Module parse_program(std::string_view source, const ParseLimits& limits = {});

}  // namespace nesy::script
