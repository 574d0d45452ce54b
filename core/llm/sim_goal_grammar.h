#pragma once

// The goal reader's grammar (llm/sim_goal_reader.h): items (llm/sim_goal_words.h) to
// placements. A sentence is read in one of five ways, chosen by the words it has
// (docs/llm-simulator.md, "Readings"):
//   swap      "swap X and Y"                          each goes where the other stands
//   flip      "reverse the tower", "upside down"      the one tower, reversed in place
//   along     "alphabetical", "from left to right"    blocks onto the places in a row
//   tower     "at the bottom", "from bottom to top",  one tower, bottom to top
//             "in the order", "stack A, B and C"
//   placements  "A on B on t6", "X on blue, Y on red", "red in the basket"
// The first four are in sim_goal_grammar.cpp, placements in sim_goal_placements.cpp.
// Internal to the reader.

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "llm/sim_goal_words.h"
#include "world/goal.h"
#include "world/phrasing.h"
#include "world/world.h"

namespace nesy::llm::detail {

using world::GoalPlacement;
using world::Support;

inline std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

inline bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

class Grammar {
 public:
  Grammar(const world::World& world, std::vector<Item> items) : world_(world), items_(std::move(items)) {}
  std::vector<GoalPlacement> run();
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  const world::World& world_;
  std::vector<Item> items_;
  std::string error_;
  std::vector<GoalPlacement> out_;
  bool fail(std::string message);
  [[nodiscard]] bool has(ItemKind kind) const { return count(kind) > 0; }
  [[nodiscard]] std::size_t count(ItemKind kind) const;
  [[nodiscard]] std::vector<std::string> named_blocks() const;
  [[nodiscard]] std::string said(std::initializer_list<ItemKind> kinds) const;
  std::optional<std::vector<std::string>> listed_order();
  [[nodiscard]] std::vector<const Item*> places() const;
  bool free_where_said();
  void drop_appositions();
  [[nodiscard]] const Item* existing_tower() const;
  [[nodiscard]] bool only_letters() const;
  [[nodiscard]] bool block_on_block() const;
  [[nodiscard]] Support support_for(const std::string& id) const;
  [[nodiscard]] std::string spoken(const std::string& id) const { return world::spoken_name(world_, id); }
  void put(const std::string& block, const std::string& on) { out_.push_back({block, support_for(on)}); }
  void build_tower(const std::vector<std::string>& sequence, const std::string& base);
  bool place_middles();
  // Words a reading has no use for are refused, not skipped: "under" in a tower's order
  // would otherwise be silently lost.
  bool refuse(const Item& i, const char* reading) { return fail(quoted(i.phrase) + " does not fit " + reading); }

  // ---- swap ---------------------------------------------------------------------------
  bool swap();

  // ---- flip ---------------------------------------------------------------------------
  bool flip();

  // ---- an order along the table -------------------------------------------------------
  bool along_table();
  std::string spoken_list(const std::vector<std::string>& blocks) const;

  // ---- one tower ----------------------------------------------------------------------
  bool tower();

  // ---- placements ---------------------------------------------------------------------
  std::vector<std::size_t> list(std::size_t& pos, bool subjects) const;
  std::string antecedent(std::size_t n, bool block_only, const std::vector<std::string>& besides) const;
  std::vector<std::string> subject_blocks(std::size_t n, const std::string& destination);
  std::string object_id(std::size_t n, const std::vector<std::string>& subjects);
  bool link(const std::vector<std::size_t>& subjects, ItemKind relation, const std::vector<std::size_t>& objects,
            bool one_on_the_next = false);
  [[nodiscard]] bool placed(const std::string& block) const;
  [[nodiscard]] bool supports(const std::string& block) const;
  bool stack_on_top(const std::vector<std::string>& blocks);
  bool placements();
};

}  // namespace nesy::llm::detail
