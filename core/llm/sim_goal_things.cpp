// The goal reader's things (llm/sim_goal_scanner.h): a block by colour, letter, position,
// distance or count from a side, a section by name, number or position words, the basket,
// a group of blocks, the tower standing. What does not exist, or fits several, is an
// error naming it.
#include <algorithm>
#include <cctype>
#include <optional>

#include "llm/sim_goal_scanner.h"
#include "world/phrasing.h"

namespace nesy::llm::detail {

// A single letter word where the scene has that letter and a letter makes sense: after
// "block" or "letter", or before a separator, a relation, "and" or "block".
bool Scanner::letter_like(std::size_t k) const {
  return mark(k + 1) || is(k + 1, kOnWords) || is(k + 1, kUnderWords) || is(k + 1, kBlockNouns) || is(k + 1, "and");
}

std::optional<std::string> Scanner::letter_at(std::size_t k, bool after_noun) {
  if (mark(k) || w_[k].text.size() != 1 || std::isalpha(static_cast<unsigned char>(w_[k].text[0])) == 0)
    return std::nullopt;
  const std::string upper(1, static_cast<char>(std::toupper(static_cast<unsigned char>(w_[k].text[0]))));
  const world::Block* found = nullptr;
  std::vector<std::string> letters;
  for (const world::Block& b : world_.blocks) {
    if (b.letter == upper) found = &b;
    if (!b.letter.empty()) letters.push_back(b.letter);
  }
  // "a" and "I" are words too: a letter only where a letter fits, or typed "A" where one would.
  if ((upper == "A" || upper == "I") && !after_noun && !letter_like(k)) return std::nullopt;
  if ((upper == "A" || upper == "I") && !after_noun && found == nullptr && w_[k].typed != "A") return std::nullopt;
  if (found == nullptr && !after_noun && in(w_[k].text, kFillers)) return std::nullopt;  // "u" for "you"
  if (found == nullptr) {
    std::sort(letters.begin(), letters.end());
    std::string have;
    for (const std::string& l : letters) have += (have.empty() ? "" : ", ") + l;
    fail("'" + w_[k].typed + "' is not a block in this scene (" +
         (letters.empty() ? std::string("it has no letter blocks") : "its letters: " + have) + ")");
    return std::nullopt;
  }
  return found->id;
}

bool Scanner::colour_word(const std::string& t) const {
  if (in(t, kColours)) return true;
  return std::any_of(world_.blocks.begin(), world_.blocks.end(),
                     [&](const world::Block& b) { return same_colour(b.colour, t); });
}

std::string Scanner::all_blocks() const {
  std::vector<std::string> ids;
  for (const world::Block& b : world_.blocks) ids.push_back(b.id);
  return spoken_list(world_, ids, "and");
}

bool Scanner::block(Item& item, const std::string& id, std::size_t from, std::size_t to) {
  item.kind = ItemKind::Block;
  item.id = id;
  item.phrase = typed(from, to);
  return true;
}

// "red", "the red block", "the red one", "green block X".
std::optional<std::size_t> Scanner::colour_block(std::size_t k, std::size_t from, Item& item) {
  const std::string& colour = text(k);
  if (!colour_word(colour)) return std::nullopt;
  std::size_t j = k + 1;
  if (is(j, kBlockNouns) || is(j, kPluralNouns)) ++j;
  std::optional<std::string> letter = letter_at(j, j > k + 1);
  if (!error_.empty()) return std::nullopt;
  if (letter) {
    ++j;
    if (is(j, kBlockNouns)) ++j;
    const world::Block* b = world_.block(*letter);
    if (!same_colour(b->colour, colour))
      return failed("'" + typed(k, j) + "': block " + b->letter + " is " + b->colour + ", not " + colour);
    block(item, *letter, from, j);
    return j;
  }
  std::vector<std::string> plain, lettered;
  for (const world::Block& b : world_.blocks) {
    if (same_colour(b.colour, colour)) (b.letter.empty() ? plain : lettered).push_back(b.id);
  }
  const std::vector<std::string>& found = plain.empty() ? lettered : plain;
  if (found.size() == 1) {
    block(item, found.front(), from, j);
    return j;
  }
  if (found.empty())
    return failed("'" + w_[k].typed + "' is not a block in this scene (its blocks: " + all_blocks() + ")");
  return failed("'" + typed(from, j) + "' could be " + spoken_list(world_, found));
}

// "the blocks", "all three blocks", "the letter blocks", "the letters".
std::optional<std::size_t> Scanner::group(std::size_t k, std::size_t from, Item& item) {
  std::size_t j = k;
  const bool every = is(j, {"every", "each"});  // "every letter block": all of them, said one by one
  const bool quantified = every || is(j, {"all", "both"});
  if (quantified) ++j;
  if (is(j, "of")) ++j;
  j = articles(j);
  std::size_t count = 0;
  if (is(j, kNumbers) || all_digits(text(j))) count = number_of(text(j++));
  bool letters = is(j, {"letter", "lettered"});
  if (letters) ++j;
  const bool plain = is(j, {"colour", "color", "coloured", "colored", "plain"});
  if (plain) ++j;
  const bool noun = is(j, kPluralNouns) || (every && is(j, kBlockNouns));
  if (!noun && !(every && letters && !plain)) return std::nullopt;
  letters = letters || is(j, "letters");
  if (noun) ++j;
  item.kind = ItemKind::Group;
  item.phrase = typed(from, j);
  for (const world::Block& b : world_.blocks) {
    if ((!letters || !b.letter.empty()) && (!plain || b.letter.empty())) item.members.push_back(b.id);
  }
  if (item.members.empty()) return failed("'" + item.phrase + "': this scene has none");
  if (count > 0 && count != item.members.size())
    return failed("'" + item.phrase + "': this scene has " + std::to_string(item.members.size()));
  return j;
}

// "the basket on the right", "the bin at the front": where the basket is, said to name it;
// checked against the cell (beside which side of the sections it stands) and read past.
std::optional<std::size_t> Scanner::basket_side(std::size_t k, std::size_t from) {
  if (!is(k, {"on", "to", "at"})) return k;
  std::size_t j = articles(k + 1);
  if (!is(j, {"right", "left", "front", "back", "rear"})) return k;
  const std::string side = text(j++);
  if (is(j, "hand")) ++j;
  if (is(j, {"side", "end", "edge"})) ++j;
  if (!mark(j) && !is(j, {"and", "then", "please"})) return k;  // "to the right of": another relation
  const std::vector<world::TableSection>& sections = world_.cell.sections;
  const world::Vec3& at = world_.cell.basket.pose.position;
  if (sections.empty()) return j;
  const auto beyond = [&](auto key) {  // the basket past every section along that key
    return std::all_of(sections.begin(), sections.end(),
                       [&](const world::TableSection& s) { return key(s.pose.position) > key(at); });
  };
  // The operator faces +x: left is +y, the front the smallest x.
  const bool holds = side == "right"   ? beyond([](const world::Vec3& p) { return p.y; })
                     : side == "left"  ? beyond([](const world::Vec3& p) { return -p.y; })
                     : side == "front" ? beyond([](const world::Vec3& p) { return p.x; })
                                       : beyond([](const world::Vec3& p) { return -p.x; });
  if (!holds) return failed("'" + typed(from, j) + "' is not so: the basket is not on the " + side + " of the table");
  return j;
}

// "t3", "section 3", "the third section".
std::optional<std::size_t> Scanner::section(std::size_t k, std::size_t from, Item& item) {
  const std::string& t = text(k);
  std::string id;
  std::size_t end = k + 1;
  if (world_.cell.section(t) != nullptr) {
    id = t;
  } else if (t.size() >= 2 && t[0] == 't' && all_digits(t.substr(1))) {
    id = t;
  } else if (t == "t" && all_digits(text(k + 1)) && letter_of(k) == nullptr) {  // "t 6", "t-6"
    id = "t" + text(k + 1);
    end = k + 2;
  } else if (is(k, kSectionNouns) && (number_of(text(k + 1)) > 0 || world_.cell.section(text(k + 1)) != nullptr)) {
    id = number_of(text(k + 1)) > 0 ? "t" + std::to_string(number_of(text(k + 1))) : text(k + 1);
    end = k + 2;
  } else if (const auto side = ordinal(k) > 0 && is(k + 1, kSectionNouns) ? from_side(k + 2) : std::nullopt) {
    // "the second section from the left": that column (its front section, as a side alone).
    const std::string phrase = typed(from, side->second);
    const Area a = area_of(world_.cell, PositionWords{side->first, std::nullopt, ordinal(k)}, phrase);
    if (!a.error.empty()) return failed(a.error);
    item.kind = ItemKind::Place;
    item.phrase = phrase;
    item.area = a.sections;
    item.id = a.one;
    return side->second;
  } else if (ordinal(k) > 0 && is(k + 1, kSectionNouns)) {
    id = "t" + std::to_string(ordinal(k));
    end = k + 2;
  } else {
    return std::nullopt;
  }
  if (world_.cell.section(id) == nullptr)
    return failed("'" + typed(k, end) + "' is not a section of this cell (" + section_range() + ")");
  item.kind = ItemKind::Place;
  item.id = id;
  item.phrase = typed(from, end);
  return end;
}

// "the right side", "front left", "the back-right corner", "the middle of the front row".
std::optional<Scanner::Position> Scanner::position(std::size_t k) {
  if (!is(k, kDirections)) return std::nullopt;
  Position p;
  std::size_t j = k;
  const auto set_side = [&](Side s) {
    if (p.words.side && *p.words.side != s) return fail("'" + typed(k, j + 1) + "' names two sides");
    p.words.side = s;
    return true;
  };
  const auto set_depth = [&](Depth d) {
    if (p.words.depth && *p.words.depth != d) return fail("'" + typed(k, j + 1) + "' names two rows");
    p.words.depth = d;
    return true;
  };
  for (;; ++j) {
    const std::string& t = text(j);
    bool ok = true;
    // "left-most" is "leftmost".
    const bool most = is(j + 1, "most") && w_[j + 1].joined;
    if (t == "left" || t == "leftmost") {
      ok = set_side(Side::Left);
      p.outermost = p.outermost || t == "leftmost" || most;
      if (most) ++j;
    } else if (t == "right" || t == "rightmost") {
      ok = set_side(Side::Right);
      p.outermost = p.outermost || t == "rightmost" || most;
      if (most) ++j;
    } else if (t == "far") {
      p.outermost = true;
    } else if (in(t, {"centre", "center", "middle", "central"})) {
      ok = is(j + 1, "row") ? set_depth(Depth::Middle) : set_side(Side::Centre);
    } else if (t == "front") {
      ok = set_depth(Depth::Front);
    } else if (t == "back" || t == "rear") {
      ok = set_depth(Depth::Back);
    } else if (in(t, kPositionNouns)) {
    } else if ((t == "of" || t == "the") &&
               (place_word(j + 1) || (t == "of" && is(j + 1, "the") && place_word(j + 2)))) {
    } else if (t == "table" && j > k && is(j - 1, "the")) {
    } else {
      break;
    }
    if (!ok) return std::nullopt;
  }
  if (!p.words.side && !p.words.depth) return std::nullopt;  // "far" alone
  p.end = j;
  return p;
}

// "of the tower", "of the stack" at k.
bool Scanner::tower_word_after(std::size_t k) const {
  return is(k, "of") && is(k + 1, "the") && is(k + 2, {"tower", "stack", "pile"});
}

// "second", "2nd": 2; 0 for a word that is no ordinal.
std::size_t Scanner::ordinal(std::size_t k) const {
  const std::string& t = text(k);
  if (const auto it = std::find(kOrdinals.begin(), kOrdinals.end(), t); it != kOrdinals.end())
    return static_cast<std::size_t>(it - kOrdinals.begin()) + 1;
  if (t.size() == 3 && std::isdigit(static_cast<unsigned char>(t[0])) != 0 && t[0] != '0') {
    const std::string_view suffix = std::string_view(t).substr(1);
    const char* const expected = t[0] == '1' ? "st" : t[0] == '2' ? "nd" : t[0] == '3' ? "rd" : "th";
    if (suffix == expected) return static_cast<std::size_t>(t[0] - '0');
  }
  return 0;
}

// "from the left", "from the right side", "counting from the right": the side and the end.
std::optional<std::pair<Side, std::size_t>> Scanner::from_side(std::size_t k) const {
  if (is(k, "counting")) ++k;
  if (!is(k, "from")) return std::nullopt;
  k = articles(k + 1);
  if (!is(k, {"left", "right"})) return std::nullopt;
  const Side side = is(k, "left") ? Side::Left : Side::Right;
  ++k;
  if (is(k, "hand")) ++k;
  if (is(k, {"side", "end", "edge"})) ++k;
  return std::pair{side, k};
}

// The nth block from a side, as a Block item ending at `end`.
std::optional<std::size_t> Scanner::counted(std::size_t nth, Side side, std::size_t end, std::size_t from, Item& item,
                                            BlockFilter filter) {
  const BlockPick pick = nth_block(world_, side, nth, typed(from, end), filter);
  if (!pick.error.empty()) return failed(pick.error);
  block(item, pick.block, from, end);
  return end;
}

// "coloured", "plain" / "letter", "lettered" before a block noun: which blocks may fit.
std::pair<BlockFilter, std::size_t> Scanner::filter_at(std::size_t k) const {
  if (is(k, {"colored", "coloured", "colour", "color", "plain"}) && is(k + 1, kBlockNouns))
    return {BlockFilter::Plain, k + 1};
  if (is(k, {"letter", "lettered"}) && is(k + 1, kBlockNouns)) return {BlockFilter::Lettered, k + 1};
  return {BlockFilter::Any, k};
}

// "the top block", "the bottom one", "the topmost block of the stack".
std::optional<std::size_t> Scanner::tower_end_block(std::size_t j, std::size_t from, Item& item) {
  const bool top = is(j, {"top", "topmost", "uppermost", "highest"});
  if (!top && !is(j, {"bottom", "bottommost", "lowest", "lowermost"})) return std::nullopt;
  const auto [filter, noun] = filter_at(j + 1);
  if (!is(noun, kBlockNouns)) return std::nullopt;
  std::size_t end = noun + 1;
  if (tower_word_after(end)) end += 3;
  if (is(end, {"in", "on"}) && is(end + 1, "the") && is(end + 2, {"tower", "stack", "pile"})) end += 3;
  const BlockPick pick = tower_end(world_, top, typed(from, end), filter);
  if (!pick.error.empty()) return failed(pick.error);
  block(item, pick.block, from, end);
  return end;
}

// "the tower", "the whole stack", "this pile": the one tower standing, as its blocks
// bottom to top. Not "a tower" (one to build), and not where no tower stands (then the
// word is the verb or noun of building one).
std::optional<std::size_t> Scanner::existing_tower(std::size_t j, std::size_t from, Item& item) {
  bool definite = j > from && is(j - 1, "the");
  if (is(j, {"this", "that"})) {
    definite = true;
    ++j;
  }
  if (is(j, {"whole", "entire", "current", "existing", "complete"})) {
    definite = true;
    ++j;
  }
  if (!definite || !is(j, {"tower", "stack", "pile"})) return std::nullopt;
  const std::vector<std::string> standing = towers(world_);
  if (standing.empty()) return std::nullopt;
  if (standing.size() > 1) {
    std::string list;
    for (const std::string& t : standing) list += (list.empty() ? "" : " and ") + t;
    return failed("'" + typed(from, j + 1) + "' could be the towers on " + list);
  }
  item.kind = ItemKind::Group;
  item.phrase = typed(from, j + 1);
  item.members = world_.tower(standing.front());
  item.tower = standing.front();
  return j + 1;
}

// "closest", "nearest", "next to", "farthest", "most distant": near (false) or far.
std::optional<std::pair<bool, std::size_t>> Scanner::superlative(std::size_t k) const {
  if (is(k, {"closest", "nearest", "closer", "nearer"})) return std::pair{false, k + 1};
  if (is(k, "next") && is(k + 1, "to")) return std::pair{false, k + 1};
  if (is(k, {"farthest", "furthest", "farther", "further"})) return std::pair{true, k + 1};
  if (is(k, "most") && is(k + 1, {"distant", "remote"})) return std::pair{true, k + 2};
  return std::nullopt;
}

// After "closest": "to the basket", "from t1", "the basket", or nothing (then nearest to
// the destination). The block picked, or a Nearest item.
std::optional<std::size_t> Scanner::nearest(bool far, std::size_t j, std::size_t from, Item& item, BlockFilter filter) {
  if (is(j, "away")) ++j;
  // "furthest to the left", "closest to the right side", "farthest left": the outermost block
  // that way, not the one farthest from the left section; "farthest from the left" is the
  // outermost the other way.
  {
    const bool from_word = is(j, "from");
    std::size_t s = is(j, {"to", "towards", "toward", "from", "on"}) ? articles(j + 1) : j;
    if (is(s, {"left", "right"}) && !is(s + 1, kSectionNouns) && !is(s + 1, {"row", "column", "corner"})) {
      Side side = is(s, "left") ? Side::Left : Side::Right;
      std::size_t end = s + 1;
      if (is(end, "hand")) ++end;
      if (is(end, {"side", "end", "edge"})) ++end;
      if (from_word && !far) return failed("'" + typed(from, end) + "' does not say which block: closest to what?");
      if (from_word) side = side == Side::Left ? Side::Right : Side::Left;
      return counted(1, side, end, from, item, filter);
    }
  }
  const bool linked = is(j, {"to", "from", "of"});
  Item reference;
  std::optional<std::size_t> end = thing(linked ? j + 1 : j, reference);
  if (!error_.empty()) return std::nullopt;
  if (end && reference.kind != ItemKind::Block && reference.kind != ItemKind::Place) end.reset();
  if (!end) {
    if (linked) return failed("'" + typed(from, j + 2) + "': closest to what?");
    item.kind = ItemKind::Nearest;
    item.farthest = far;
    item.phrase = typed(from, j);
    return j;
  }
  const std::string phrase = typed(from, *end);
  const BlockPick pick = nearest_block(world_, reference.id, far, phrase, filter);
  if (!pick.error.empty()) return failed(pick.error);
  block(item, pick.block, from, *end);
  item.named_last = reference.id;
  return end;
}

// After "the block": "that X is on", "X stands on": the block under X.
std::optional<std::size_t> Scanner::support_of_named(std::size_t j, std::size_t from, Item& item, BlockFilter filter) {
  if (is(j, {"that", "which"})) ++j;
  Item named;
  const std::optional<std::size_t> e = is(j, {"is", "sits", "stands"}) ? std::nullopt : thing(j, named);
  if (!error_.empty() || !e || named.kind != ItemKind::Block) return std::nullopt;
  std::size_t k = *e;
  if (is(k, "is") && is(k + 1, {"sitting", "standing", "resting", "lying"})) ++k;  // "that Y is sitting on"
  if (!is(k, {"is", "sits", "stands", "stood", "was", "sitting", "standing", "resting", "lying"}) ||
      !is(k + 1, {"on", "upon", "atop"}))
    return std::nullopt;
  k += 2;
  if (!mark(k) && !is(k, kOnWords) && !is(k, {"and", "then"})) return std::nullopt;  // "… is on t4": a place
  const world::Block& b = *world_.block(named.id);
  if (b.on.kind != world::Support::Kind::Block)
    return failed("'" + typed(from, k) + "': " + spoken(b.id) + " stands on " + spoken(b.on.id) + ", not on a block");
  if (!fits(*world_.block(b.on.id), filter)) return failed("no block fits '" + typed(from, k) + "'");
  block(item, b.on.id, from, k);
  return k;
}

// After "the block": "on t4", "in the middle", "on the red block", "under X", "closest to
// the basket".
std::optional<std::size_t> Scanner::qualified(std::size_t j, std::size_t from, Item& item, BlockFilter filter) {
  if (const auto e = support_of_named(j, from, item, filter)) return e;
  if (!error_.empty()) return std::nullopt;
  while (is(j, {"that", "which", "thats", "is", "sits", "stands", "standing", "sitting", "lying"})) ++j;
  if (const auto s = superlative(j)) return nearest(s->first, s->second, from, item, filter);
  if (j > from && colour_word(text(j))) return colour_block(j, from, item);  // "the block red", "block blue"
  if (ordinal(j) > 0) {                                                      // "the block second from the left"
    if (const auto side = from_side(j + 1)) return counted(ordinal(j), side->first, side->second, from, item, filter);
  }
  // "the block on top", "the block at the bottom (of the tower)".
  for (const bool top : {true, false}) {
    const char* end_word = top ? "top" : "bottom";
    std::optional<std::size_t> e = seq(j, {"on", end_word});
    if (!e) e = seq(j, {"at", "the", "?very", end_word});
    if (!e || (is(*e, "of") && !tower_word_after(*e))) continue;
    if (is(*e, "of")) *e += 3;
    const BlockPick pick = tower_end(world_, top, typed(from, *e), filter);
    if (!pick.error.empty()) return failed(pick.error);
    block(item, pick.block, from, *e);
    return e;
  }
  std::optional<std::size_t> after = seq(j, {"on", "top", "of"});
  if (!after && is(j, {"on", "in", "at", "inside", "upon", "atop"})) after = j + 1;
  const bool under = !after && is(j, kUnderWords);
  if (under) after = j + 1;
  if (after) {
    Item support;
    const std::optional<std::size_t> end = thing(*after, support);
    if (!error_.empty()) return std::nullopt;
    if (end && (support.kind == ItemKind::Place || support.kind == ItemKind::Block)) {
      const std::string phrase = typed(from, *end);
      if (under) {
        const world::Block* b = support.kind == ItemKind::Block ? world_.block(support.id) : nullptr;
        if (b == nullptr || b->on.kind != world::Support::Kind::Block)
          return failed("no block is under " + support.phrase);
        if (!fits(*world_.block(b->on.id), filter))
          return failed("'" + phrase + "': the block under " + support.phrase + " is " + spoken(b->on.id));
        block(item, b->on.id, from, *end);
        return end;
      }
      if (support.area.size() > 1) {  // a side or a row: any block there, if only one
        const BlockPick pick = block_on_sections(world_, support.area, phrase, filter);
        if (!pick.error.empty()) return failed(pick.error);
        block(item, pick.block, from, *end);
        return end;
      }
      const world::Block* on = world_.block_on(support.id);
      if (on == nullptr) return failed("no block is on " + support.phrase);
      if (!fits(*on, filter))
        return failed("'" + phrase + "': the block on " + support.phrase + " is " + spoken(on->id));
      block(item, on->id, from, *end);
      return end;
    }
  }
  if (world_.blocks.size() == 1) {
    block(item, world_.blocks.front().id, from, j);
    return j;
  }
  return failed("'" + typed(from, j) +
                "' does not say which block (name a colour or a letter, a position, or "
                "'closest to the basket')");
}

// A thing starting at k, or nullopt (and error_ when it is one that does not exist).
std::optional<std::size_t> Scanner::thing(std::size_t k, Item& item) {
  const std::size_t from = k;
  const std::size_t j = articles(k);
  if (mark(j)) return std::nullopt;
  const std::string& t = text(j);
  // "it"; "that" right after a relation: "blue on top of it, red on top of that".
  const bool after_relation =
      !out_.empty() && (out_.back().kind == ItemKind::On || out_.back().kind == ItemKind::Under);
  if (t == "it" ||
      (in(t, {"that", "this"}) && j == from && after_relation && (mark(j + 1) || is(j + 1, {"and", "then"})))) {
    item.kind = ItemKind::It;
    item.phrase = typed(from, j + 1);
    return j + 1;
  }
  if (in(t, {"they", "these", "those", "everything"}) || ((t == "them" || t == "em") && j == from)) {
    item.kind = ItemKind::Group;
    item.phrase = typed(from, j + 1);
    for (const world::Block& b : world_.blocks) item.members.push_back(b.id);
    return j + 1;
  }
  if (const auto e = existing_tower(j, from, item)) return e;
  if (!error_.empty()) return std::nullopt;
  if (const auto e = tower_end_block(j, from, item)) return e;
  if (!error_.empty()) return std::nullopt;
  if (const auto e = group(j, from, item)) return e;
  if (!error_.empty()) return std::nullopt;
  if (in(t, kBasketWords)) {
    item.kind = ItemKind::Place;
    item.id = world_.cell.basket.id;
    item.phrase = typed(from, j + 1);
    return basket_side(j + 1, from);
  }
  if (t == "table" && is(j + 1, {"at", "in", "on"})) {  // "the table at t6": the section named
    Item place;
    const std::optional<std::size_t> e = thing(j + 2, place);
    if (!error_.empty()) return std::nullopt;
    if (e && place.kind == ItemKind::Place && place.id != world_.cell.basket.id) {
      item = place;
      item.phrase = typed(from, *e);
      return e;
    }
  }
  if (t == "table" && !is(j + 1, kPositionNouns) && !all_digits(text(j + 1)))
    return failed("'" + typed(from, j + 1) + "' does not say which section (" + section_range() +
                  ", or a position such as 'the front right')");
  if (ordinal(j) > 0) {  // "the second block from the left", "the third one from the right"
    const auto [filter, d] = filter_at(j + 1);
    const std::size_t end = is(d, kBlockNouns) ? d + 1 : d;
    if (const auto side = from_side(end)) return counted(ordinal(j), side->first, side->second, from, item, filter);
    if (end > d)
      return failed("'" + typed(from, end) +
                    "' does not say counted from where: say 'from the left' or 'from the right'");
  }
  if (const auto e = section(j, from, item)) return e;
  if (!error_.empty()) return std::nullopt;
  if (const auto e = colour_block(j, from, item)) return e;
  if (!error_.empty()) return std::nullopt;
  // "block X", "letter X", "the X block", "X".
  if (is(j, kBlockNouns) || is(j, "letter")) {
    if (const auto letter = letter_at(j + 1, true)) {
      const std::size_t end = is(j + 2, kBlockNouns) ? j + 3 : j + 2;
      block(item, *letter, from, end);
      return end;
    }
    if (!error_.empty()) return std::nullopt;
  }
  if (const auto letter = letter_at(j, false)) {  // "the X and Z blocks": the noun is the list's
    const std::size_t end = is(j + 1, kBlockNouns) || is(j + 1, kPluralNouns) ? j + 2 : j + 1;
    block(item, *letter, from, end);
    return end;
  }
  if (!error_.empty()) return std::nullopt;
  // "the closest block to the basket", "the farthest one".
  if (const auto s = superlative(j);
      s && !is(j, "next") && (j > from || is(filter_at(s->second).second, kBlockNouns))) {
    const auto [filter, e] = filter_at(s->second);
    return nearest(s->first, is(e, kBlockNouns) || is(e, "letter") ? e + 1 : e, from, item, filter);
  }
  if (t == "one" && is(j + 1, {"stack", "tower", "pile"})) return std::nullopt;  // "in one stack"
  if (const auto [filter, noun] = filter_at(j); filter != BlockFilter::Any) {    // "the coloured block on the left"
    if (const auto letter = letter_at(noun + 1, true)) {
      if (!fits(*world_.block(*letter), filter))
        return failed("'" + typed(from, noun + 2) + "': block " + world_.block(*letter)->letter + " is not " +
                      (filter == BlockFilter::Plain ? "a coloured block" : "a letter block"));
      block(item, *letter, from, noun + 2);
      return noun + 2;
    }
    if (!error_.empty()) return std::nullopt;
    return qualified(noun + 1, from, item, filter);
  }
  if (is(j, kBlockNouns) || is(j, "letter")) return qualified(j + 1, from, item);
  if (const std::optional<Position> p = position(j)) {
    const std::string words = typed(j, p->end);
    // "the leftmost block", "the middle one", "the rightmost coloured block"
    if (const auto [filter, noun] = filter_at(p->end); is(noun, kBlockNouns) || is(noun, "letter")) {
      const std::string phrase = typed(from, noun + 1);
      const BlockPick pick = p->outermost && p->words.side && !p->words.depth
                                 ? nth_block(world_, *p->words.side, 1, phrase, filter)
                                 : [&] {
                                     const Area a = area_of(world_.cell, p->words, words);
                                     return a.error.empty() ? block_on_sections(world_, a.sections, phrase, filter)
                                                            : BlockPick{{}, a.error};
                                   }();
      if (!pick.error.empty()) return failed(pick.error);
      block(item, pick.block, from, noun + 1);
      return noun + 1;
    }
    const Area a = area_of(world_.cell, p->words, words);
    if (!a.error.empty()) return failed(a.error);
    item.kind = ItemKind::Place;
    item.phrase = typed(from, p->end);
    item.area = a.sections;
    item.id = a.one;
    if (item.id.empty()) return failed("'" + item.phrase + "' does not say which section");
    return p->end;
  }
  if (!error_.empty()) return std::nullopt;
  return std::nullopt;
}

}  // namespace nesy::llm::detail
