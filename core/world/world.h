#pragma once

// The world state: the cell and its blocks, each standing on exactly one thing. Placement
// is symbolic (on a section, the basket, a block, or in a gripper) because the planning
// domain is; poses follow from it (pose_of), so a scene cannot hold a block floating
// between sections.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/cell.h"
#include "world/geometry.h"
#include "world/issue.h"

namespace nesy::world {

inline constexpr double kBlockSize = 0.05;  // the paper's 5 cm cubes

// What a block stands on.
struct Support {
  enum class Kind { Table, Block, Held };
  Kind kind = Kind::Table;
  std::string id;  // Table: a section or the basket; Block: a block; Held: an arm ("" if unknown)

  static Support table(std::string id) { return {Kind::Table, std::move(id)}; }
  static Support block(std::string id) { return {Kind::Block, std::move(id)}; }
  static Support held(std::string arm) { return {Kind::Held, std::move(arm)}; }
  friend bool operator==(const Support&, const Support&) = default;
};

struct Block {
  std::string id;      // the PDDL object name: "red", "x"
  std::string colour;  // "red"; letter blocks have a colour too
  std::string letter;  // "X", or "" for a plain colour block
  double size = kBlockSize;
  Support on;
  friend bool operator==(const Block&, const Block&) = default;
};

struct World {
  Cell cell;
  std::vector<Block> blocks;
  friend bool operator==(const World&, const World&) = default;

  [[nodiscard]] const Block* block(std::string_view id) const;
  [[nodiscard]] Block* block(std::string_view id);
  // The block in the arm's gripper, if any.
  [[nodiscard]] const Block* held_by(std::string_view arm) const;
  // The block standing directly on the section, basket or block `id`, if any.
  [[nodiscard]] const Block* block_on(std::string_view id) const;
  // Bottom to top, starting at the block standing on the table object.
  [[nodiscard]] std::vector<std::string> tower(std::string_view table_object) const;
  // The height of the blocks standing on `table_object` (their sizes summed): how far
  // above its floor the next block goes.
  [[nodiscard]] double stack_height(std::string_view table_object) const;
  // Sections with nothing on them, in cell order (the basket is not a section).
  [[nodiscard]] std::vector<std::string> free_sections() const;
  // What a name stands for as a support: a section or the basket (Table), a block (Block),
  // or nullopt for neither.
  [[nodiscard]] std::optional<Support> resolve(std::string_view name) const;
};

// Every broken invariant: duplicate or clashing names, a support that does not exist, a
// block on itself or in a cycle, two blocks on one block, two stack bases on one section,
// two blocks in one gripper. Empty = consistent.
[[nodiscard]] Issues check_world(const World& world);

// The centre pose of a block (identity orientation: blocks stand axis-aligned), computed
// from what it stands on; nullopt while held or when the world is inconsistent.
[[nodiscard]] std::optional<Pose> pose_of(const World& world, std::string_view block);

}  // namespace nesy::world
