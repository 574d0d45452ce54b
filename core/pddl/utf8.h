#pragma once

#include <cstddef>
#include <string_view>

namespace nesy::pddl {

// Length of the well-formed UTF-8 sequence at the start of `text` (1 for ASCII), or 0 if
// the bytes there are not well-formed UTF-8 (overlong forms and surrogates included).
[[nodiscard]] std::size_t utf8_sequence_length(std::string_view text);

// Offset of the first byte that is not part of well-formed UTF-8, or npos.
[[nodiscard]] std::size_t first_invalid_utf8(std::string_view text);

}  // namespace nesy::pddl
