#pragma once

// What an open-vocabulary query asks the built-in detector for. The built-in detector is
// honest about its vocabulary: a query with a word it does not know ("purple elephant",
// "mug") parses to nullopt and detects nothing, rather than matching on the words it does
// know.
//
// Accepted: optional fillers ("the", "an", "letter", "with", and "a" as a leading article), at most one colour word
// (colour_table.h), at most one single-letter word, and at most one kind noun — "block",
// "blocks", "cube", "cubes" or "basket". "blue block", "green block X", "block X", "X",
// "red cube", "basket", "block" (every block). A colour or letter without a noun means a
// block. The basket takes neither a colour nor a letter.

#include <optional>
#include <string>
#include <string_view>

namespace nesy::perception {

struct DetectorQuery {
  enum class Kind { Block, Basket };
  Kind kind = Kind::Block;
  std::string colour;  // "" = any
  std::string letter;  // upper case; "" = any
};

[[nodiscard]] std::optional<DetectorQuery> parse_detector_query(std::string_view query);

}  // namespace nesy::perception
