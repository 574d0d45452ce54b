// The goal reader's grammar (llm/sim_goal_grammar.h): the choice of reading, and the
// swap, flip, along-the-table and tower readings.
#include "llm/sim_goal_grammar.h"

#include <algorithm>

#include "llm/sim_goal_places.h"

namespace nesy::llm::detail {

// The placements in the order the reading gives them; empty with error() set when the
// sentence does not read.
std::vector<GoalPlacement> Grammar::run() {
  drop_appositions();
  if (!place_middles()) return {};
  // "between" with no bottom or top to be between is not an order.
  if (has(ItemKind::Middle) && !has(ItemKind::Bottom) && !has(ItemKind::Top)) {
    const auto middle =
        std::find_if(items_.begin(), items_.end(), [](const Item& i) { return i.kind == ItemKind::Middle; });
    fail(quoted(middle->phrase) + " does not say where: between which blocks, with which at the bottom or on top?");
    return {};
  }
  const std::size_t named = named_blocks().size() + count(ItemKind::Nearest);
  const bool tags = has(ItemKind::Bottom) || has(ItemKind::Middle) || has(ItemKind::Top);
  const bool stack = has(ItemKind::Stack) || existing_tower() != nullptr;
  // "red on t6, green on it, then blue on top": placements, the last one on what they built.
  const bool built_on_top = block_on_block() && !has(ItemKind::Middle) && !has(ItemKind::BottomUp) &&
                            !has(ItemKind::TopDown) && !has(ItemKind::InOrder);
  if (has(ItemKind::Swap)) {
    swap();
  } else if (has(ItemKind::Flip) || (has(ItemKind::Reverse) && !has(ItemKind::Alphabetical) && named < 2)) {
    flip();
  } else if (has(ItemKind::Alphabetical) || has(ItemKind::LeftToRight) || has(ItemKind::RightToLeft)) {
    along_table();
  } else if (has(ItemKind::InOrder) && !stack && named >= 2 && only_letters()) {
    // Letters are ordered along the table, blocks in towers: without a word for which,
    // "in the order X, Y, Z" would be a guess.
    fail("'in the order' does not say which way: from left to right, or from bottom to top in a stack");
  } else if (!built_on_top && (tags || has(ItemKind::BottomUp) || has(ItemKind::TopDown) ||
                               (named >= 2 && (has(ItemKind::InOrder) || (stack && !block_on_block()))))) {
    tower();
  } else {
    placements();
  }
  if (!error_.empty() || !free_where_said()) return {};
  return out_;
}

bool Grammar::fail(std::string message) {
  if (error_.empty()) error_ = std::move(message);
  return false;
}

std::size_t Grammar::count(ItemKind kind) const {
  return static_cast<std::size_t>(
      std::count_if(items_.begin(), items_.end(), [kind](const Item& i) { return i.kind == kind; }));
}

// The blocks named, each once, in the order first named.
std::vector<std::string> Grammar::named_blocks() const {
  std::vector<std::string> out;
  for (const Item& i : items_)
    if (i.kind == ItemKind::Block && !contains(out, i.id)) out.push_back(i.id);
  return out;
}

// Distinct places named (sections, the basket), first named first.
std::vector<const Item*> Grammar::places() const {
  std::vector<const Item*> out;
  for (const Item& i : items_)
    if (i.kind == ItemKind::Place && std::none_of(out.begin(), out.end(), [&](const Item* o) { return o->id == i.id; }))
      out.push_back(&i);
  return out;
}

// A section named by position words ("on the left") where a block of another tower stands
// that the goal leaves there: on that block, or on the section with the block moved away?
// Either would be a guess, so it is refused; its id ("on t4") or the block ("on blue") is
// no doubt.
bool Grammar::free_where_said() {
  for (const GoalPlacement& p : out_) {
    const auto said = std::find_if(items_.begin(), items_.end(), [&](const Item& i) {
      return i.kind == ItemKind::Place && !i.area.empty() && i.id == p.on.id;
    });
    const world::Block* there = p.on.kind == Support::Kind::Table ? world_.block_on(p.on.id) : nullptr;
    // A block already in that section's tower can only mean the section itself.
    if (said == items_.end() || there == nullptr || placed(there->id) || detail::base_of(world_, p.block) == p.on.id)
      continue;
    return fail(quoted(said->phrase) + " is " + p.on.id + ", where " + spoken(there->id) + " stands: say on " +
                spoken(there->id) + ", or on " + p.on.id + " to have " + spoken(there->id) + " moved away");
  }
  return true;
}

// "the letters X and Z", "the blocks red and blue": the group is the blocks named after it.
void Grammar::drop_appositions() {
  for (std::size_t i = 0; i + 1 < items_.size(); ++i) {
    const Item& next = items_[i + 1];
    if (items_[i].kind == ItemKind::Group && items_[i].tower.empty() && next.kind == ItemKind::Block &&
        contains(items_[i].members, next.id))
      items_.erase(items_.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

// "the tower": the existing tower's item, if the sentence names it.
const Item* Grammar::existing_tower() const {
  for (const Item& i : items_)
    if (i.kind == ItemKind::Group && !i.tower.empty()) return &i;
  return nullptr;
}

bool Grammar::only_letters() const {
  const std::vector<std::string> blocks = named_blocks();
  return std::all_of(blocks.begin(), blocks.end(),
                     [&](const std::string& b) { return !world_.block(b)->letter.empty(); });
}

// A relation with a block after it: "on green", "under X".
bool Grammar::block_on_block() const {
  for (std::size_t i = 0; i + 1 < items_.size(); ++i) {
    const ItemKind k = items_[i].kind, next = items_[i + 1].kind;
    if ((k == ItemKind::On || k == ItemKind::Under) &&
        (next == ItemKind::Block || next == ItemKind::It || next == ItemKind::Nearest || next == ItemKind::Group))
      return true;
  }
  return false;
}

Support Grammar::support_for(const std::string& id) const {
  return world_.block(id) != nullptr ? Support::block(id) : Support::table(id);
}

// Bottom to top, on `base` when there is one (else the goal does not say where the bottom
// block stands).
void Grammar::build_tower(const std::vector<std::string>& sequence, const std::string& base) {
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (i == 0 && base.empty()) continue;
    put(sequence[i], i == 0 ? base : sequence[i - 1]);
  }
}

// "in the middle": a tower's middle where the sentence places blocks at the bottom or on
// top, else the centre section (the front one: a column's section nearest the operator).
bool Grammar::place_middles() {
  const bool tags = has(ItemKind::Bottom) || has(ItemKind::Top);
  std::vector<Item> items;
  for (Item& i : items_) {
    if (i.kind != ItemKind::MiddleOrCentre) {
      items.push_back(std::move(i));
      continue;
    }
    if (tags) {
      i.kind = ItemKind::Middle;
      items.push_back(std::move(i));
      continue;
    }
    if (i.id.empty()) return fail(quoted(i.phrase) + ": this cell has no centre column");
    // "red middle" with no bottom or top: a tower's middle or the centre section? A guess.
    if (i.phrase == "middle" || i.phrase == "Middle")
      return fail(quoted(i.phrase) + " does not say: in the middle of a tower, or on the middle section?");
    Item on;
    on.kind = ItemKind::On;
    on.phrase = i.phrase;
    items.push_back(std::move(on));
    i.kind = ItemKind::Place;
    items.push_back(std::move(i));
  }
  items_ = std::move(items);
  return true;
}

bool Grammar::swap() {
  const std::vector<std::string> blocks = named_blocks();
  for (const Item& i : items_) {
    if (i.kind == ItemKind::Place || i.kind == ItemKind::On || i.kind == ItemKind::Under ||
        i.kind == ItemKind::Nearest || i.kind == ItemKind::It || i.kind == ItemKind::Group)
      return refuse(i, "a swap of two blocks");
  }
  if (blocks.size() != 2)
    return fail(said({ItemKind::Swap}) + "a swap needs two blocks; it found " + std::to_string(blocks.size()));
  const world::Block* a = world_.block(blocks[0]);
  const world::Block* b = world_.block(blocks[1]);
  if (a->on.kind == Support::Kind::Held || b->on.kind == Support::Kind::Held)
    return fail("a held block has no place to swap");
  if (a->on == Support::block(b->id)) {  // a on b: b goes on a, a where b stood
    out_ = {{a->id, b->on}, {b->id, Support::block(a->id)}};
  } else if (b->on == Support::block(a->id)) {
    out_ = {{a->id, Support::block(b->id)}, {b->id, a->on}};
  } else {
    out_ = {{a->id, b->on}, {b->id, a->on}};
  }
  return true;
}

// "'swap': ", the words of the first item of those kinds, to name in a message; "" if none.
std::string Grammar::said(std::initializer_list<ItemKind> kinds) const {
  for (const Item& i : items_)
    if (std::find(kinds.begin(), kinds.end(), i.kind) != kinds.end()) return quoted(i.phrase) + ": ";
  return {};
}

// The blocks named, in the order of the listing that gives the order: where the sentence
// lists blocks twice in orders that differ ("arrange X, Y and Z so they read Z Y X"), the one
// after "read", "in the order", a direction or a colon. None of them, or two: refused, since
// taking either would be a guess.
std::optional<std::vector<std::string>> Grammar::listed_order() {
  struct Listing {
    std::vector<std::string> blocks;
    bool marked = false;
    std::string phrase;
  };
  std::vector<Listing> listings;
  for (std::size_t n = 0; n < items_.size();) {
    if (items_[n].kind != ItemKind::Block) {
      ++n;
      continue;
    }
    Listing l;
    std::size_t before = n;
    while (before > 0 && items_[before - 1].kind == ItemKind::Separator && items_[before - 1].phrase != ":") --before;
    if (before > 0) {
      const Item& marker = items_[before - 1];
      l.marked = marker.kind == ItemKind::InOrder || marker.kind == ItemKind::LeftToRight ||
                 marker.kind == ItemKind::RightToLeft || marker.kind == ItemKind::BottomUp ||
                 marker.kind == ItemKind::TopDown || marker.phrase == ":";
    }
    while (n < items_.size() && (items_[n].kind == ItemKind::Block || items_[n].kind == ItemKind::Separator)) {
      if (items_[n].kind == ItemKind::Block) {
        l.blocks.push_back(items_[n].id);
        l.phrase += (l.phrase.empty() ? "" : ", ") + items_[n].phrase;
      }
      ++n;
    }
    if (l.blocks.size() >= 2) listings.push_back(std::move(l));
  }
  const auto conflict = [](const Listing& a, const Listing& b) {
    for (std::size_t i = 0; i < a.blocks.size(); ++i)
      for (std::size_t j = i + 1; j < a.blocks.size(); ++j) {
        const auto x = std::find(b.blocks.begin(), b.blocks.end(), a.blocks[i]);
        const auto y = std::find(b.blocks.begin(), b.blocks.end(), a.blocks[j]);
        if (x != b.blocks.end() && y != b.blocks.end() && y < x) return true;
      }
    return false;
  };
  std::vector<std::string> order = named_blocks();
  bool conflicting = false;
  for (std::size_t i = 0; i < listings.size(); ++i)
    for (std::size_t j = i + 1; j < listings.size(); ++j)
      conflicting = conflicting || conflict(listings[i], listings[j]);
  if (!conflicting) return order;
  std::vector<const Listing*> marked;
  for (const Listing& l : listings)
    if (l.marked) marked.push_back(&l);
  if (marked.size() != 1) {
    fail("it gives two orders, " + quoted(listings[0].phrase) + " and " + quoted(listings[1].phrase) + ": say one");
    return std::nullopt;
  }
  std::vector<std::string> out = marked.front()->blocks;
  for (const std::string& b : order)
    if (!contains(out, b)) out.push_back(b);
  return out;
}

bool Grammar::flip() {
  // "… so blue is at the bottom": a block with a tower position says what the flip gives.
  std::vector<std::pair<std::string, ItemKind>> checks;
  for (std::size_t n = 0; n < items_.size(); ++n) {
    const ItemKind k = items_[n].kind;
    if (k != ItemKind::Bottom && k != ItemKind::Middle && k != ItemKind::Top) continue;
    const Item* named = n > 0 && items_[n - 1].kind == ItemKind::Block                   ? &items_[n - 1]
                        : n + 1 < items_.size() && items_[n + 1].kind == ItemKind::Block ? &items_[n + 1]
                                                                                         : nullptr;
    if (named == nullptr) return refuse(items_[n], "turning a tower upside down");
    checks.emplace_back(named->id, k);
  }
  std::vector<std::string> blocks = named_blocks();
  std::erase_if(blocks, [&](const std::string& b) {
    return std::any_of(checks.begin(), checks.end(), [&](const auto& c) { return c.first == b; });
  });
  const std::vector<const Item*> where = places();
  for (const Item& i : items_) {
    // "flip it": it is the tower (below: the only one, or refused).
    if (i.kind == ItemKind::Under || i.kind == ItemKind::Nearest) return refuse(i, "turning a tower upside down");
  }
  const std::string turn = said({ItemKind::Flip, ItemKind::Reverse});
  if (blocks.size() > 1) return fail(turn + "turning a tower upside down names one tower, not several blocks");
  if (where.size() > 1)
    return fail("two places for one tower: " + quoted(where[0]->phrase) + " and " + quoted(where[1]->phrase));
  std::vector<std::string> towers;
  for (const std::string& t : world_.cell.table_objects())
    if (world_.tower(t).size() >= 2) towers.push_back(t);
  std::string chosen;
  if (const Item* tower = existing_tower()) {
    chosen = tower->tower;
  } else if (blocks.size() == 1) {
    chosen = detail::base_of(world_, blocks.front());
    if (chosen.empty() || world_.tower(chosen).size() < 2)
      return fail(quoted(spoken(blocks.front())) + " is not in a tower");
  } else if (towers.size() == 1) {
    chosen = towers.front();
  } else if (towers.empty()) {
    return fail(turn + "there is no tower to turn upside down: no block stands on another");
  } else {
    std::string list;
    for (const std::string& t : towers) list += (list.empty() ? "" : " and ") + t;
    return fail(turn + "which tower: there are towers on " + list);
  }
  std::vector<std::string> sequence = world_.tower(chosen);
  std::reverse(sequence.begin(), sequence.end());
  for (const auto& [block, position] : checks) {
    const auto at = std::find(sequence.begin(), sequence.end(), block);
    const bool bottom = at == sequence.begin(), top = at != sequence.end() && at + 1 == sequence.end();
    const bool holds = at != sequence.end() && (position == ItemKind::Bottom ? bottom
                                                : position == ItemKind::Top  ? top
                                                                             : !bottom && !top);
    if (!holds)
      return fail(quoted(spoken(block)) + " is not " +
                  (position == ItemKind::Bottom ? "at the bottom"
                   : position == ItemKind::Top  ? "on top"
                                                : "in the middle") +
                  " of the tower turned upside down");
  }
  build_tower(sequence, where.empty() ? chosen : where.front()->id);
  return true;
}

bool Grammar::along_table() {
  std::vector<const Item*> onto;  // "on the colour blocks": where the blocks stand, said again
  const bool named_two = named_blocks().size() >= 2;
  for (std::size_t n = 0; n < items_.size(); ++n) {
    const Item& i = items_[n];
    const Item* next = n + 1 < items_.size() ? &items_[n + 1] : nullptr;
    if (i.kind == ItemKind::On && next != nullptr && next->kind == ItemKind::Group && next->tower.empty()) {
      onto.push_back(next);
      ++n;
      continue;
    }
    const bool on_block = (i.kind == ItemKind::On && next != nullptr && next->kind != ItemKind::Place);
    // "make it read XYZ": "it" is the row the blocks named make.
    if (i.kind == ItemKind::It && named_two) continue;
    if (on_block || i.kind == ItemKind::Under || i.kind == ItemKind::Nearest || i.kind == ItemKind::It ||
        i.kind == ItemKind::Bottom || i.kind == ItemKind::Middle || i.kind == ItemKind::Top ||
        i.kind == ItemKind::BottomUp || i.kind == ItemKind::TopDown)
      return refuse(i, "an order from left to right");
  }
  const std::optional<std::vector<std::string>> order = listed_order();
  if (!order) return false;
  std::vector<std::string> blocks = *order;
  const bool listed = !blocks.empty();
  if (!listed) {
    for (const Item& i : items_)
      if (i.kind == ItemKind::Group && std::find(onto.begin(), onto.end(), &i) == onto.end())
        for (const std::string& m : i.members)
          if (!contains(blocks, m)) blocks.push_back(m);
  }
  if (blocks.empty()) {  // "in alphabetical order": the letter blocks
    for (const world::Block& b : world_.blocks)
      if (!b.letter.empty()) blocks.push_back(b.id);
  }
  if (has(ItemKind::Alphabetical)) {
    if (!listed) std::erase_if(blocks, [&](const std::string& b) { return world_.block(b)->letter.empty(); });
    for (const std::string& b : blocks)
      if (world_.block(b)->letter.empty())
        return fail(quoted(spoken(b)) + " has no letter to put in alphabetical order");
    std::sort(blocks.begin(), blocks.end(), [&](const std::string& x, const std::string& y) {
      return world_.block(x)->letter < world_.block(y)->letter;
    });
  }
  if (blocks.size() < 2)
    return fail(said({ItemKind::Alphabetical, ItemKind::LeftToRight, ItemKind::RightToLeft}) +
                "an order from left to right needs two blocks or more");
  for (const Item* group : onto) {
    std::vector<std::string> under;
    for (const std::string& b : blocks) under.push_back(world_.block(b)->on.id);
    std::vector<std::string> members = group->members;
    std::sort(under.begin(), under.end());
    std::sort(members.begin(), members.end());
    if (under != members)
      return fail(quoted(group->phrase) + " are not where " + spoken_list(blocks) +
                  " stand now: say which goes on which");
  }
  if (has(ItemKind::Reverse)) std::reverse(blocks.begin(), blocks.end());
  if (has(ItemKind::RightToLeft)) std::reverse(blocks.begin(), blocks.end());
  // The places: a row named ("on the back row"), or where these blocks stand now.
  std::vector<std::string> slots;
  const std::vector<const Item*> where = places();
  if (where.size() > 1 || (where.size() == 1 && where.front()->area.size() != blocks.size()))
    return fail(quoted(where.front()->phrase) + " is not " + std::to_string(blocks.size()) + " places side by side");
  if (where.size() == 1) {
    slots = where.front()->area;
  } else {
    for (const std::string& b : blocks) {
      const world::Block* block = world_.block(b);
      if (block->on.kind == Support::Kind::Held) return fail(quoted(spoken(b)) + " is held");
      slots.push_back(block->on.id);
    }
  }
  const auto y = [&](const std::string& id) { return detail::position_of(world_, id).value_or(world::Vec3{}).y; };
  std::stable_sort(slots.begin(), slots.end(), [&](const std::string& a, const std::string& b) { return y(a) > y(b); });
  for (std::size_t i = 0; i + 1 < slots.size(); ++i) {
    if (y(slots[i]) - y(slots[i + 1]) < world::kBlockSize / 2)
      return fail(quoted(spoken_list(blocks)) +
                  " do not stand side by side, so they have no order from left "
                  "to right");
  }
  for (std::size_t i = 0; i < blocks.size(); ++i) put(blocks[i], slots[i]);
  return true;
}

std::string Grammar::spoken_list(const std::vector<std::string>& blocks) const {
  return detail::spoken_list(world_, blocks, "and");
}

bool Grammar::tower() {
  struct Entry {
    std::string block;
    std::optional<ItemKind> tag;
  };
  std::vector<Entry> entries;
  std::vector<std::string> group;
  bool in_place = false;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t clause_block = kNone;  // the block of the current clause
  std::optional<ItemKind> pending;
  const auto tag = [&](std::size_t e, ItemKind kind, const Item& where) {
    if (entries[e].tag && *entries[e].tag != kind)
      return fail(quoted(spoken(entries[e].block)) + " cannot also be " + quoted(where.phrase));
    entries[e].tag = kind;
    return true;
  };
  for (std::size_t n = 0; n < items_.size(); ++n) {
    const Item& i = items_[n];
    switch (i.kind) {
      case ItemKind::Separator:
        // "red (bottom), green, blue (top)": the bracket speaks of the block before it.
        if (i.phrase != "(") clause_block = kNone;
        break;
      case ItemKind::Block: {
        auto it = std::find_if(entries.begin(), entries.end(), [&](const Entry& e) { return e.block == i.id; });
        if (it == entries.end()) it = entries.insert(entries.end(), Entry{i.id, std::nullopt});
        clause_block = static_cast<std::size_t>(it - entries.begin());
        if (pending && !tag(clause_block, *pending, i)) return false;
        pending.reset();
        break;
      }
      case ItemKind::Bottom:
      case ItemKind::Middle:
      case ItemKind::Top:
        if (clause_block != kNone) {
          if (!tag(clause_block, i.kind, i)) return false;
        } else {
          pending = i.kind;  // "at the bottom, red"
        }
        break;
      case ItemKind::Group:
        for (const std::string& m : i.members)
          if (!contains(group, m)) group.push_back(m);
        break;
      case ItemKind::InPlace:
        in_place = true;
        break;
      case ItemKind::On:
        if (n + 1 < items_.size() && items_[n + 1].thing() && items_[n + 1].kind != ItemKind::Place)
          return fail(quoted(i.phrase + " " + items_[n + 1].phrase) +
                      " puts a block on a block inside an order of the tower: give the order or the "
                      "placements, not both");
        break;
      case ItemKind::Under:
      case ItemKind::It:
      case ItemKind::Nearest:
      case ItemKind::Respectively:
        return refuse(i, "an order of a tower");
      default:
        break;
    }
  }
  if (entries.empty())
    return fail(said({ItemKind::Stack, ItemKind::Bottom, ItemKind::Middle, ItemKind::Top, ItemKind::BottomUp,
                      ItemKind::TopDown, ItemKind::InOrder}) +
                "it does not say which blocks go in the tower");
  const bool tagged = std::any_of(entries.begin(), entries.end(), [](const Entry& e) { return e.tag.has_value(); });
  std::vector<std::string> unsaid;
  for (const std::string& m : group)
    if (std::none_of(entries.begin(), entries.end(), [&](const Entry& e) { return e.block == m; })) unsaid.push_back(m);
  if (!unsaid.empty() && (!tagged || unsaid.size() > 1))
    return fail("it does not say where " + spoken_list(unsaid) + " go" + (unsaid.size() == 1 ? "es" : "") +
                " in the tower");
  std::vector<std::string> sequence;
  if (tagged) {
    std::optional<std::string> bottom, top;
    std::vector<std::string> middle;
    for (const Entry& e : entries) {
      std::optional<std::string>* end = e.tag == ItemKind::Bottom ? &bottom : e.tag == ItemKind::Top ? &top : nullptr;
      if (end == nullptr) {
        middle.push_back(e.block);
      } else if (*end) {
        return fail("two blocks " + std::string(end == &bottom ? "at the bottom" : "on top") + ": " +
                    spoken_list({**end, e.block}));
      } else {
        *end = e.block;
      }
    }
    if (bottom) sequence.push_back(*bottom);
    sequence.insert(sequence.end(), middle.begin(), middle.end());
    sequence.insert(sequence.end(), unsaid.begin(), unsaid.end());
    if (top) sequence.push_back(*top);
  } else {
    const std::optional<std::vector<std::string>> order = listed_order();
    if (!order) return false;
    for (const std::string& b : *order)  // the blocks named, in the order the listing gives
      if (std::any_of(entries.begin(), entries.end(), [&](const Entry& e) { return e.block == b; }))
        sequence.push_back(b);
    if (has(ItemKind::TopDown) != has(ItemKind::Reverse)) std::reverse(sequence.begin(), sequence.end());
  }
  const std::vector<const Item*> where = places();
  if (where.size() > 1)
    return fail("two places for one tower: " + quoted(where[0]->phrase) + " and " + quoted(where[1]->phrase));
  std::string base = where.empty() ? std::string() : where.front()->id;
  if (in_place) {
    if (!base.empty()) return fail("the tower is both where it stands and on " + quoted(where[0]->phrase));
    base = detail::base_of(world_, sequence.front());
    if (base.empty()) return fail(quoted(spoken(sequence.front())) + " does not stand anywhere");
  }
  build_tower(sequence, base);
  return true;
}

}  // namespace nesy::llm::detail
