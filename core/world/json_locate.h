#pragma once

// Where a value of a JSON document stands in its text. nlohmann (3.11) keeps no positions,
// and a scene's errors are found on the parsed document by JSON Pointer (json_reader.h);
// these find the pointer's line and column in the text again, so that an error reads
// "stack.scene.json:12:18: /objects/2/on: …" and an editor can jump there. Both expect text
// that nlohmann has parsed: they skip what they need not read and never reject anything.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace nesy::world::detail {

// 1-based; columns count bytes, as core/pddl's positions and nlohmann's parse errors do.
struct TextPosition {
  std::size_t line = 0;  // 0: not found
  std::size_t column = 0;
  friend bool operator==(const TextPosition&, const TextPosition&) = default;
};

// Where the value at JSON Pointer `pointer` ("" for the document, RFC 6901 escapes) starts.
// With a key given twice, the last one's value: the one nlohmann keeps.
[[nodiscard]] TextPosition position_of(std::string_view text, std::string_view pointer);

// A member key given twice in one object. nlohmann keeps only the last one, so the first
// would be ignored without a word: a reader refuses the document instead.
struct DuplicateKey {
  std::string pointer;  // of the second one's value
  std::string key;
  TextPosition position;  // of the second one's key
};
[[nodiscard]] std::optional<DuplicateKey> first_duplicate_key(std::string_view text);

}  // namespace nesy::world::detail
