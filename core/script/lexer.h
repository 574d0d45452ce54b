#pragma once

// Indentation-aware tokenizer for the robot-program subset. Throws ScriptError
// (SyntaxError, IndentationError, TabError, or a budget RuntimeError for an over-long literal).

#include <cstddef>
#include <string_view>
#include <vector>

#include "script/token.h"

namespace nesy::script {

[[nodiscard]] std::vector<Token> tokenize(std::string_view source, std::size_t max_string_length);

}  // namespace nesy::script
