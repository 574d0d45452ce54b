#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace nesy::pddl {

// Names longer than this (after normalisation) are never compared: no typo worth a hint is
// that long, and it keeps one suggestion linear in the candidates' total length however
// long the names in the input are (issue 21: two 400,000-character names took minutes).
inline constexpr std::size_t kMaxSuggestedNameLength = 64;

// The declared name closest to `name`, or "" when none is close enough to be a likely
// typo. Closeness is the optimal-string-alignment edit distance, after treating '-', '_'
// and case as equal (LLMs swap `on-table`/`on_table` and `blueBlock`/`blue_block`).
// Names over kMaxSuggestedNameLength, asked about or candidates, get no suggestion.
[[nodiscard]] std::string closest_name(std::string_view name, const std::vector<std::string_view>& candidates);

// "did you mean 'x'?" or "" — the hint text used by every diagnostic.
[[nodiscard]] std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates);

// The full optimal-string-alignment distance, O(|a|·|b|): for short strings only.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

// The same distance when it is at most `limit`, else limit + 1. Only the band of width
// 2·limit+1 around the diagonal is computed and it gives up as soon as every cell of two
// consecutive rows is over the limit: O(min(|a|,|b|)·limit), O(1) when the lengths differ
// by more than the limit.
[[nodiscard]] std::size_t bounded_edit_distance(std::string_view a, std::string_view b, std::size_t limit);

}  // namespace nesy::pddl
