#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace nesy::pddl {

// The declared name closest to `name`, or "" when none is close enough to be a likely
// typo. Closeness is the optimal-string-alignment edit distance, after treating '-', '_'
// and case as equal (LLMs swap `on-table`/`on_table` and `blueBlock`/`blue_block`).
[[nodiscard]] std::string closest_name(std::string_view name, const std::vector<std::string_view>& candidates);

// "did you mean 'x'?" or "" — the hint text used by every diagnostic.
[[nodiscard]] std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates);

[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace nesy::pddl
