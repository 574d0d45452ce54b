#pragma once

// Which block a detection label means. Programs name blocks the way people and LLMs do:
// "blue", "blue block", "blue_block", "the blue cube", "X", "block x", "letter X". A label
// is matched, in this order, against block ids, then letters, then colours (a colour
// names a plain colour block before a lettered block of that colour).

#include <optional>
#include <string>
#include <string_view>

#include "world/world.h"

namespace nesy::world {

struct LabelMatch {
  std::optional<std::string> block;  // the block's id
  std::string error;                 // why not: "no object matches 'purple block'. Did you mean: 'blue block'?"
};

[[nodiscard]] LabelMatch resolve_label(const World& world, std::string_view label);

// The label the translator writes for a block: "blue block", "block X", or the id when
// that would be ambiguous.
[[nodiscard]] std::string detection_label(const World& world, const Block& block);

}  // namespace nesy::world
