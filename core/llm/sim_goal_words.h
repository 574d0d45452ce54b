#pragma once

// The simulated LLM's goal reader, first step (llm/sim_goal_reader.h): the operator's
// words read against the scene into items. Things are resolved here — blocks by colour,
// letter, position or distance, sections by name, number or position words, the basket —
// and the rest becomes relation words, separators, tower positions and orders for the
// grammar (sim_goal_grammar.h). Every word must be read: an unknown word is an error that
// names it (and its index, for the typo reading: sim_goal_typos.h), because skipping it
// could turn the goal into another one ("next to blue" read as "to blue"). The scanner
// itself is in sim_goal_scanner.h. Internal to the reader.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/world.h"

namespace nesy::llm::detail {

struct Word {
  std::string text;     // lower case, apostrophes dropped: "don't" -> "dont"
  std::string typed;    // as typed, for messages and for telling the letter A from the article
  bool mark = false;    // punctuation: , ; : . ! ? ( ) &
  bool joined = false;  // typed hyphenated to the word before: "a-z", "upside-down"
};

[[nodiscard]] std::vector<Word> split_words(std::string_view text);

enum class ItemKind {
  // Things.
  Block,    // id: the block
  Place,    // id: a section or the basket; area: every section position words fit
  Nearest,  // "the closest block" with no reference: nearest to the clause's destination
  Group,    // members: "the blocks", "them", "the letters"
  It,       // "it": the thing named last
  // Words between things.
  On,         // on, onto, in, into, to, at, on top of, ...
  Under,      // under, below, beneath
  Separator,  // , ; : . and then
  // "in the middle" / "in the centre": a tower's middle, or the centre section (the grammar
  // decides from the sentence; id and area are the section's).
  MiddleOrCentre,
  Bottom,
  Middle,
  Top,
  BottomUp,
  TopDown,
  LeftToRight,
  RightToLeft,
  Alphabetical,
  Reverse,      // reverse, backwards, flip: of an order, or the tower itself
  Flip,         // upside down
  InOrder,      // "in the order", "order"
  InThatOrder,  // "… red and blue on top of it in that order": the list stacked one on the next
  Respectively,
  Stack,    // stack, tower, pile
  Swap,     // swap, exchange, switch
  InPlace,  // where it stands, in place
};

struct Item {
  ItemKind kind = ItemKind::Separator;
  std::string phrase;                // the words it was read from, as typed
  std::string id;                    // Block, Place, MiddleOrCentre
  std::vector<std::string> area;     // Place, MiddleOrCentre: every section the words fit
  std::vector<std::string> members;  // Group (a tower's: bottom to top)
  std::string tower;                 // Group: "the tower" — the existing tower's base, else ""
  bool farthest = false;             // Nearest
  std::string named_last;            // Block, Place: the last thing its words name ("... closest to the basket")
  [[nodiscard]] bool thing() const {
    return kind == ItemKind::Block || kind == ItemKind::Place || kind == ItemKind::Nearest || kind == ItemKind::Group ||
           kind == ItemKind::It;
  }
};

struct Items {
  std::vector<Item> items;
  std::string error;  // the first words it could not read; items are then incomplete
  // When the error is a word it does not know at all: that word's index (a typo, perhaps).
  std::optional<std::size_t> unknown;
};

[[nodiscard]] Items read_items(const world::World& world, const std::vector<Word>& words);

}  // namespace nesy::llm::detail
