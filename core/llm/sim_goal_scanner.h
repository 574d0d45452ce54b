#pragma once

// The goal reader's scanner (llm/sim_goal_words.h read_items): one pass over the words,
// turning each into an item or refusing it. Its steps — phrases, words alone, checks of
// what the operator says of a block — are in sim_goal_words.cpp; its reading of things —
// blocks by name, position, distance or order, sections, groups, the tower — in
// sim_goal_things.cpp. Internal to the reader.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "llm/sim_goal_lexicon.h"
#include "llm/sim_goal_places.h"
#include "llm/sim_goal_words.h"
#include "world/phrasing.h"
#include "world/world.h"

namespace nesy::llm::detail {

class Scanner {
 public:
  Scanner(const world::World& world, const std::vector<Word>& words) : world_(world), w_(words) {}
  Items run();

 private:
  const world::World& world_;
  const std::vector<Word>& w_;
  std::vector<Item> out_;
  std::string error_;
  std::optional<std::size_t> unknown_;

  // ---- access -------------------------------------------------------------------------
  const std::string& text(std::size_t k) const;
  bool mark(std::size_t k) const { return k >= w_.size() || w_[k].mark; }  // the end is a mark too
  bool is(std::size_t k, std::string_view s) const { return !mark(k) && w_[k].text == s; }
  bool is(std::size_t k, const Words& set) const { return !mark(k) && in(w_[k].text, set); }
  bool is(std::size_t k, std::initializer_list<std::string_view> set) const;
  std::string typed(std::size_t from, std::size_t to) const;
  std::size_t articles(std::size_t k) const;
  std::optional<std::size_t> seq(std::size_t k, std::initializer_list<std::string_view> pattern) const;
  bool fail(std::string message);
  std::nullopt_t failed(std::string message);
  void push(ItemKind kind, std::size_t from, std::size_t to);
  std::string section_range() const;

  // ---- one step of the main loop --------------------------------------------------------
  std::optional<std::size_t> step(std::size_t k);
  std::optional<std::size_t> verified(std::size_t k, const Item& named);
  std::optional<std::size_t> fixed(std::size_t k);
  std::optional<std::size_t> word(std::size_t k);
  std::optional<std::size_t> alphabet_range(std::size_t k);
  const world::Block* letter_of(std::size_t k) const;
  std::vector<std::string> letter_run_at(std::size_t k) const;
  std::optional<std::size_t> letter_run(std::size_t k);

  // ---- things ---------------------------------------------------------------------------
  bool letter_like(std::size_t k) const;
  std::optional<std::string> letter_at(std::size_t k, bool after_noun);
  bool colour_word(const std::string& t) const;
  std::string all_blocks() const;
  bool block(Item& item, const std::string& id, std::size_t from, std::size_t to);
  std::optional<std::size_t> colour_block(std::size_t k, std::size_t from, Item& item);
  std::optional<std::size_t> group(std::size_t k, std::size_t from, Item& item);
  std::optional<std::size_t> section(std::size_t k, std::size_t from, Item& item);
  std::optional<std::size_t> basket_side(std::size_t k, std::size_t from);
  struct Position {
    PositionWords words;
    bool outermost = false;  // leftmost, rightmost, far left
    std::size_t end = 0;
  };
  std::optional<Position> position(std::size_t k);
  bool place_word(std::size_t k) const { return is(k, kDirections) || is(k, kPositionNouns) || is(k, "table"); }
  std::string spoken(const std::string& id) const { return world::spoken_name(world_, id); }
  bool tower_word_after(std::size_t k) const;
  std::size_t ordinal(std::size_t k) const;
  std::optional<std::pair<Side, std::size_t>> from_side(std::size_t k) const;
  std::optional<std::size_t> counted(std::size_t nth, Side side, std::size_t end, std::size_t from, Item& item,
                                     BlockFilter filter);
  std::pair<BlockFilter, std::size_t> filter_at(std::size_t k) const;
  std::optional<std::size_t> tower_end_block(std::size_t j, std::size_t from, Item& item);
  std::optional<std::size_t> existing_tower(std::size_t j, std::size_t from, Item& item);
  std::optional<std::pair<bool, std::size_t>> superlative(std::size_t k) const;
  std::optional<std::size_t> nearest(bool far, std::size_t j, std::size_t from, Item& item,
                                     BlockFilter filter = BlockFilter::Any);
  std::optional<std::size_t> support_of_named(std::size_t j, std::size_t from, Item& item, BlockFilter filter);
  std::optional<std::size_t> qualified(std::size_t j, std::size_t from, Item& item,
                                       BlockFilter filter = BlockFilter::Any);
  std::optional<std::size_t> thing(std::size_t k, Item& item);
};

}  // namespace nesy::llm::detail
