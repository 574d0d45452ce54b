#pragma once

// English words one slip away from the goal reader's vocabulary, which the typo reading
// (llm/sim_goal_typos.h) must never take for a slip: an operator who typed "read", "greed"
// or "light" may have meant just that, and reading it as "red", "green" or "right" would
// be a guess that changes the goal. Internal to the reader.

#include <string_view>

namespace nesy::llm::detail {

[[nodiscard]] bool is_english_word(std::string_view word);

}  // namespace nesy::llm::detail
