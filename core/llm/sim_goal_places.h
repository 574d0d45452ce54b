#pragma once

// Where things are in the operator's words, for the simulated LLM's goal reader
// (llm/sim_goal_reader.h; docs/llm-simulator.md, "Position words"). Sections are grouped
// into columns and rows from their real positions, not from their names or labels, so a
// section the operator moved still reads right: the operator stands on the -x side facing
// +x, so left -> right is +y -> -y and the front row is the one with the smallest x.
// Internal to the reader.

#include <optional>
#include <string>
#include <vector>

#include "world/world.h"

namespace nesy::llm::detail {

enum class Side { Left, Centre, Right };
enum class Depth { Front, Middle, Back };

struct PositionWords {
  std::optional<Side> side;
  std::optional<Depth> depth;
  std::size_t nth = 1;  // "the second section from the left": the side's nth column
};

struct Area {
  // Every section the words fit (a column, a row or their crossing), left to right and
  // front to back.
  std::vector<std::string> sections;
  // The one section a place phrase means: the crossing; a column alone -> its front
  // section (the one nearest the operator); a row alone -> its centre section.
  std::string one;
  std::string error;  // the words fit no section, or the cell has no such column or row
};

[[nodiscard]] Area area_of(const world::Cell& cell, const PositionWords& words, const std::string& phrase);

struct BlockPick {
  std::string block;  // the block's id, "" on error
  std::string error;
};

// "the coloured block", "the letter block": which blocks a description may pick.
enum class BlockFilter { Any, Plain, Lettered };
[[nodiscard]] bool fits(const world::Block& block, BlockFilter filter);

// The one block standing (at any height) on the sections; several or none is an error
// that names them, since a guess between them would be a wrong reading.
[[nodiscard]] BlockPick block_on_sections(const world::World& world, const std::vector<std::string>& sections,
                                          const std::string& phrase, BlockFilter filter = BlockFilter::Any);

// "The leftmost block" (nth 1), "the second block from the right": the blocks standing on
// sections, grouped into columns like the sections, counted from that side; the one block
// of that column, or an error naming them.
[[nodiscard]] BlockPick nth_block(const world::World& world, Side side, std::size_t nth, const std::string& phrase,
                                  BlockFilter filter = BlockFilter::Any);

// "the top block", "the bottom one": of the one tower of two blocks or more, else an error.
[[nodiscard]] BlockPick tower_end(const world::World& world, bool top, const std::string& phrase,
                                  BlockFilter filter = BlockFilter::Any);

// The table objects with a tower of two blocks or more on them.
[[nodiscard]] std::vector<std::string> towers(const world::World& world);

// The block nearest to (or farthest from) `reference` (a section, the basket or a block),
// by distance on the table plane; blocks already on the reference's own tower do not
// count. Blocks of one tower tie: the top one is taken (the one an arm reaches first).
// A tie between towers is an error naming them.
[[nodiscard]] BlockPick nearest_block(const world::World& world, const std::string& reference, bool farthest,
                                      const std::string& phrase, BlockFilter filter = BlockFilter::Any);

// Where a section, the basket or a block is; nullopt for an unknown or held one.
[[nodiscard]] std::optional<world::Vec3> position_of(const world::World& world, const std::string& id);

// The table object (section or basket) at the bottom of the block's tower; "" if held.
[[nodiscard]] std::string base_of(const world::World& world, const std::string& block);

// "red, green or blue": blocks as the operator names them.
[[nodiscard]] std::string spoken_list(const world::World& world, const std::vector<std::string>& blocks,
                                      const char* last = "or");

}  // namespace nesy::llm::detail
