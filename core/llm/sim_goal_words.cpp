// The goal reader's scanner, its steps (llm/sim_goal_scanner.h), and the splitting of the
// typed goal into words.
#include "llm/sim_goal_words.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>

#include "llm/sim_goal_scanner.h"
#include "world/phrasing.h"

namespace nesy::llm::detail {

Items Scanner::run() {
  std::size_t k = 0;
  while (k < w_.size() && error_.empty()) {
    const std::optional<std::size_t> next = step(k);
    if (!error_.empty()) break;
    k = *next;
  }
  return {std::move(out_), std::move(error_), unknown_};
}

const std::string& Scanner::text(std::size_t k) const {
  static const std::string none;
  return k < w_.size() && !w_[k].mark ? w_[k].text : none;
}

bool Scanner::is(std::size_t k, std::initializer_list<std::string_view> set) const {
  return !mark(k) && std::find(set.begin(), set.end(), w_[k].text) != set.end();
}

std::string Scanner::typed(std::size_t from, std::size_t to) const {
  std::string out;
  for (std::size_t k = from; k < to && k < w_.size(); ++k) {
    if (w_[k].typed.empty()) continue;  // the second half of a word typed as one ("redblock")
    if (!out.empty() && !w_[k].mark) out += ' ';
    out += w_[k].typed;
  }
  return out;
}

// Past "the", "a", "an" (the letter A, where the scene has one, is read as a letter).
std::size_t Scanner::articles(std::size_t k) const {
  while (is(k, kArticles) && !(is(k, "a") && letter_like(k))) ++k;
  return k;
}

// Words matched in order; a leading '?' makes one optional. The end, or nullopt.
std::optional<std::size_t> Scanner::seq(std::size_t k, std::initializer_list<std::string_view> pattern) const {
  for (std::string_view p : pattern) {
    const bool optional = p.front() == '?';
    if (optional) p.remove_prefix(1);
    if (is(k, p)) {
      ++k;
    } else if (!optional) {
      return std::nullopt;
    }
  }
  return k;
}

bool Scanner::fail(std::string message) {
  if (error_.empty()) error_ = std::move(message);
  return false;
}

std::nullopt_t Scanner::failed(std::string message) {
  fail(std::move(message));
  return std::nullopt;
}

void Scanner::push(ItemKind kind, std::size_t from, std::size_t to) {
  Item item;
  item.kind = kind;
  item.phrase = typed(from, to);
  // "onto the top of": one relation.
  if (kind == ItemKind::On && !out_.empty() && out_.back().kind == ItemKind::On) return;
  out_.push_back(std::move(item));
}

std::string Scanner::section_range() const {
  const auto& s = world_.cell.sections;
  if (s.empty()) return "it has none";
  return s.size() == 1 ? s.front().id : s.front().id + " … " + s.back().id;
}

std::optional<std::size_t> Scanner::step(std::size_t k) {
  if (w_[k].mark) {
    push(ItemKind::Separator, k, k + 1);
    return k + 1;
  }
  const std::string& t = text(k);
  // "without changing the order": the one negation it reads, keeping the order a tower has.
  for (const char* change : {"changing", "altering", "reversing", "disturbing"})
    if (const auto e = seq(k, {"without", change, "?the", "?its", "?their", "order"})) return e;
  if (in(t, kNegations)) return failed("it does not read negations ('" + w_[k].typed + "'): say what should be where");
  if (const auto end = fixed(k)) return end;
  if (!error_.empty()) return std::nullopt;
  Item item;
  if (auto end = thing(k, item)) {
    if (item.kind == ItemKind::Block || !item.tower.empty()) end = verified(*end, item);
    if (!end) return std::nullopt;
    out_.push_back(std::move(item));
    return end;
  }
  if (!error_.empty()) return std::nullopt;
  return word(k);
}

// "the red block, which is on t4," / "blue that is currently on t6" / "Z from the red block"
// / "the stack off t2": where a named block (or the tower) stands, checked against the
// scene and then read past; one that is not so is refused (the operator may mean another
// block, or the scene is not what they think).
std::optional<std::size_t> Scanner::verified(std::size_t k, const Item& named) {
  std::size_t j = k;
  const auto comma = [&](std::size_t at) { return at < w_.size() && w_[at].text == ","; };
  if (comma(j) && is(j + 1, {"which", "that"})) ++j;
  bool relative = false, source = false;
  if (is(j, {"which", "that"}) && is(j + 1, {"is", "sits", "stands", "currently", "now"})) {
    relative = true;
    j += 1;
  } else if (is(j, {"thats", "sitting", "standing", "currently", "lying"})) {
    relative = true;
  } else if (is(j, "off") || (is(j, "from") && !is(articles(j + 1), {"left", "right", "bottom", "top", "a", "z"}))) {
    source = true;  // "from the left" and "from bottom to top" are orders, "from A to Z" the alphabet
  }
  if (!relative && !source) return k;
  if (named.kind != ItemKind::Block && !(source && !named.tower.empty())) return k;  // the tower: only "from"
  while (is(j, {"thats", "is", "sits", "stands", "sitting", "standing", "lying", "currently", "now", "right"})) ++j;
  const bool under = !source && is(j, kUnderWords);
  std::optional<std::size_t> after;
  if (source) {
    after = is(j + 1, "of") ? j + 2 : j + 1;
  } else {
    after = seq(j, {"on", "top", "of"});
    if (!after && (under || is(j, {"on", "in", "at", "atop", "upon", "inside"}))) after = j + 1;
  }
  if (!after) return failed("it does not read '" + typed(k, std::min(j + 2, w_.size())) + "'");
  Item where;
  const std::optional<std::size_t> end = thing(*after, where);
  if (!error_.empty()) return std::nullopt;
  if (!end || (where.kind != ItemKind::Block && where.kind != ItemKind::Place))
    return failed("it does not read '" + typed(k, std::min(*after + 2, w_.size())) + "'");
  const std::string base = named.kind == ItemKind::Group ? named.tower : base_of(world_, named.id);
  const auto in_area = [&] { return std::find(where.area.begin(), where.area.end(), base) != where.area.end(); };
  bool holds = false;
  if (under) {
    const world::Block* above = world_.block_on(named.id);
    holds = where.kind == ItemKind::Block && above != nullptr && above->id == where.id;
  } else if (where.area.size() > 1) {
    holds = in_area();
  } else if (named.kind == ItemKind::Group) {
    holds = base == where.id;
  } else {
    // On it directly; "from t4" also when it stands higher in the tower on t4.
    holds = world_.block(named.id)->on.id == where.id || (source && where.kind == ItemKind::Place && base == where.id);
  }
  if (!holds) {
    const std::string now = named.kind == ItemKind::Group
                                ? "it stands on " + base
                                : spoken(named.id) + " stands on " + spoken(world_.block(named.id)->on.id);
    return failed("'" + typed(k, *end) + "' is not so: " + now + ", so it may mean something else");
  }
  if (comma(*end) && comma(k)) return *end + 1;  // "red, which is on t4, in the basket"
  return end;
}

// Phrases of several words, read before the words alone.
std::optional<std::size_t> Scanner::fixed(std::size_t k) {
  const auto emit = [&](ItemKind kind, std::optional<std::size_t> end) -> std::optional<std::size_t> {
    if (end) push(kind, k, *end);
    return end;
  };
  // "put it back on t4", "move it over to t3": neither a position nor a relation.
  if (is(k, {"back", "over"}) && is(k + 1, {"on", "in", "to", "into", "onto", "where", "at", "inside"})) return k + 1;
  if (const auto e = seq(k, {"right", "now"})) return e;  // courtesy, not a side
  for (const char* when : {"if", "when"}) {
    if (const auto e = seq(k, {when, "possible"})) return e;
    if (const auto e = seq(k, {when, "you", "can"})) return e;
  }
  if (const auto e = seq(k, {"if", "you", "could"})) return e;
  if (const auto e = seq(k, {"if", "you", "would"})) return e;
  if (const auto e = seq(k, {"appreciate", "?it", "if"})) return e;  // "I'd appreciate it if you put …"
  for (const char* kind : {"great", "nice", "good", "lovely", "helpful"})
    if (const auto e = seq(k, {"it", "would", "be", kind, "if"})) return e;
  if (const auto e = seq(k, {"right", "away"})) return e;
  if (const auto e = seq(k, {"inside", "of"})) return emit(ItemKind::On, e);
  if (const auto e = seq(k, {"ontop", "?of"})) return emit(ItemKind::On, e);
  // "move the tower to t6 in the same order": the order it has, so nothing to read.
  if (const auto e = seq(k, {"in", "?the", "same", "order"})) return e;
  if (const auto e = seq(k, {"keeping", "?the", "?same", "order"})) return e;
  // "by letter", "by the alphabet": alphabetical.
  if (const auto e = seq(k, {"by", "?the", "?their", "?its", "letter"})) return emit(ItemKind::Alphabetical, e);
  if (const auto e = seq(k, {"by", "?the", "?their", "letters"})) return emit(ItemKind::Alphabetical, e);
  if (const auto e = seq(k, {"by", "?the", "alphabet"})) return emit(ItemKind::Alphabetical, e);
  if (const auto e = alphabet_range(k)) return e;
  // "so they read X Y Z", "so that it spells XYZ": letters are read left to right.
  if (is(k, {"read", "reads", "spell", "spells", "spelling", "reading"}) && k > 0 &&
      is(k - 1, {"they", "it", "letters", "blocks", "cubes", "to", "that", "them"}))
    return emit(ItemKind::LeftToRight, k + 1);
  if (const auto e = seq(k, {"upside", "down"})) return emit(ItemKind::Flip, e);
  // Orders in a tower.
  if (const auto e = seq(k, {"?from", "?the", "bottom", "to", "?the", "top"})) return emit(ItemKind::BottomUp, e);
  if (const auto e = seq(k, {"?from", "?the", "bottom", "up"})) return emit(ItemKind::BottomUp, e);
  if (const auto e = seq(k, {"?from", "?the", "bottom", "upwards"})) return emit(ItemKind::BottomUp, e);
  if (const auto e = seq(k, {"?from", "?the", "bottom", "upward"})) return emit(ItemKind::BottomUp, e);
  if (const auto e = seq(k, {"from", "?the", "bottom"})) return emit(ItemKind::BottomUp, e);
  if (const auto e = seq(k, {"?from", "?the", "top", "to", "?the", "bottom"})) return emit(ItemKind::TopDown, e);
  if (const auto e = seq(k, {"?from", "?the", "top", "down"})) return emit(ItemKind::TopDown, e);
  if (const auto e = seq(k, {"?from", "?the", "top", "downwards"})) return emit(ItemKind::TopDown, e);
  if (const auto e = seq(k, {"from", "?the", "top"})) return emit(ItemKind::TopDown, e);
  // Orders along the table.
  if (const auto e = seq(k, {"?from", "?the", "left", "to", "?the", "right"})) return emit(ItemKind::LeftToRight, e);
  if (const auto e = seq(k, {"?from", "?the", "right", "to", "?the", "left"})) return emit(ItemKind::RightToLeft, e);
  if (const auto e = seq(k, {"from", "?the", "left"}); e && mark(*e)) return emit(ItemKind::LeftToRight, e);
  if (const auto e = seq(k, {"from", "?the", "right"}); e && mark(*e)) return emit(ItemKind::RightToLeft, e);
  // Where it is now: "where it stands", "in place", "in its place", "on the same section".
  if (is(k, "where")) {
    std::size_t j = k + 1;
    if (is(j, {"it", "they"})) {
      ++j;
    } else if (is(j, "the") && is(j + 1, {"tower", "stack", "blocks"})) {
      j += 2;
    }
    if (j > k + 1 && is(j, {"stands", "stand", "is", "are", "was", "were", "stood"}))
      return emit(ItemKind::InPlace, j + 1);
  }
  if (is(k, {"in", "on"})) {
    std::size_t j = k + 1;
    const bool owner = is(j, {"its", "their"});
    if (owner || is(j, "the")) ++j;
    const bool same = is(j, "same");
    if (same) ++j;
    if (is(j, {"place", "spot", "section", "position"}) && (same || owner || (is(k, "in") && is(j, "place"))))
      return emit(ItemKind::InPlace, j + 1);
  }
  // "on top of each other", "one on top of the other": a stack of the blocks named.
  if (const auto e = seq(k, {"?one", "on", "?top", "?of", "each", "other"})) return emit(ItemKind::Stack, e);
  if (const auto e = seq(k, {"one", "on", "?top", "?of", "the", "other"})) return emit(ItemKind::Stack, e);
  if (const auto e = seq(k, {"one", "upon", "another"})) return emit(ItemKind::Stack, e);
  // A relation of three words.
  if (const auto e = seq(k, {"?on", "?onto", "?to", "?the", "top", "of"})) return emit(ItemKind::On, e);
  // Positions in a tower.
  const bool at_word = is(k, {"at", "on", "to"});
  if (const auto e = seq(k, {"?at", "?on", "?to", "?the", "?very", "bottom"});
      e && (at_word || is(k, "bottom") || is(k, "the")) && !is(*e, {"to", "up", "of", "upwards"}) &&
      !is(*e, kBlockNouns))
    return emit(ItemKind::Bottom, e);
  if (const auto e = seq(k, {"?at", "?on", "?to", "?the", "?very", "top"});
      e && (at_word || is(k, "top") || is(k, "the")) && !is(*e, {"of", "to", "down", "downwards"}) &&
      !is(*e, kBlockNouns))
    return emit(ItemKind::Top, e);
  // "blue at the bottom of the tower": a position in it, not a relation to it.
  for (const char* tower : {"tower", "stack", "pile"}) {
    if (const auto e = seq(k, {"at", "the", "?very", "bottom", "of", "the", tower})) return emit(ItemKind::Bottom, e);
    if (const auto e = seq(k, {"at", "the", "?very", "top", "of", "the", tower})) return emit(ItemKind::Top, e);
  }
  if (const auto e = seq(k, {"?at", "?as", "?the", "base"}); e && (at_word || is(k, "as") || is(k, "base")))
    return emit(ItemKind::Bottom, e);
  if (const auto e = seq(k, {"?in", "between"})) return emit(ItemKind::Middle, e);
  // "green bottom, red middle, blue top" and "middle: red" are a tower's middle too.
  // "bottom red, middle green": and before the block it speaks of.
  const bool bare_middle = is(k, "middle") && ((!out_.empty() && out_.back().kind == ItemKind::Block) ||
                                               (k + 1 < w_.size() && w_[k + 1].typed == ":") ||
                                               (k + 1 < w_.size() && (colour_word(text(k + 1)) || letter_of(k + 1))));
  for (const char* centre : {"middle", "centre", "center"}) {
    if (const auto e = seq(k, {"?in", "?at", "?the", centre});
        e && (is(k, "in") || is(k, "at") || bare_middle) &&
        (mark(*e) || is(*e, {"and", "then", "on", "with"}) ||
         (bare_middle && (colour_word(text(*e)) || letter_of(*e) != nullptr)))) {
      Item item;
      item.kind = ItemKind::MiddleOrCentre;
      item.phrase = typed(k, *e);
      const Area area = area_of(world_.cell, PositionWords{Side::Centre, std::nullopt}, "the " + std::string(centre));
      item.id = area.one;
      item.area = area.sections;
      out_.push_back(std::move(item));
      return e;
    }
  }
  // Separators of two words.
  if (const auto e = seq(k, {"after", "that"})) return emit(ItemKind::Separator, e);
  if (const auto e = seq(k, {"followed", "by"})) return emit(ItemKind::Separator, e);
  if (const auto e = seq(k, {"as", "well"})) return e;  // courtesy
  if (const auto e = seq(k, {"so", "that"})) return e;
  // Orders named as such.
  for (const char* that : {"that", "this"}) {
    if (const auto e = seq(k, {"in", that, "order"}); e && (mark(*e) || is(*e, {"and", "then", "please"})))
      return emit(ItemKind::InThatOrder, e);
  }
  if (const auto e = seq(k, {"in", "?the", "?a", "?this", "?that", "?following", "?new", "order"}))
    return emit(ItemKind::InOrder, e);
  if (is(k, {"in", "into"}) && (is(articles(k + 1), kAlphabeticalWords) ||
                                is(articles(k + 1), {"reverse", "reversed", "opposite", "descending"})))
    return k + 1;
  // "in XYZ order", "in Z-Y-X order": the letters are the order, "in" no relation.
  if (is(k, "in")) {
    std::size_t j = articles(k + 1);
    while (!mark(j) && (!letter_run_at(j).empty() || letter_of(j) != nullptr)) ++j;
    if (j > k + 1 && is(j, {"order", "sequence"})) return k + 1;
  }
  return std::nullopt;
}

// A word alone.
std::optional<std::size_t> Scanner::word(std::size_t k) {
  const std::string& t = text(k);
  const auto emit = [&](ItemKind kind) -> std::optional<std::size_t> {
    push(kind, k, k + 1);
    return k + 1;
  };
  if (t == "next" && is(k + 1, "to"))
    return failed("'next to' does not say where; it reads on, onto, in, into, under and the sections");
  if (t == "to" && is(k + 1, kVerbs)) return k + 1;  // "I want you to put"
  // "… the block next to the basket and put it in": in what was named, the basket.
  if (in(t, {"in", "inside"}) && mark(k + 1) && !out_.empty() && out_.back().kind == ItemKind::It) {
    push(ItemKind::On, k, k + 1);
    Item it;
    it.kind = ItemKind::It;
    it.phrase = w_[k].typed;
    out_.push_back(std::move(it));
    return k + 1;
  }
  // "turn the tower over (so blue is at the bottom)": over with no place after it is turning.
  if (t == "over" && (mark(k + 1) || is(k + 1, {"so", "and", "then", "with"})) &&
      std::any_of(w_.begin(), w_.begin() + static_cast<std::ptrdiff_t>(k),
                  [](const Word& w) { return w.text == "turn" || w.text == "flip"; }))
    return emit(ItemKind::Flip);
  // "red lowest, blue highest": a tower position said after the block.
  if (!out_.empty() && out_.back().kind == ItemKind::Block) {
    if (in(t, {"lowest", "lowermost", "bottommost"})) return emit(ItemKind::Bottom);
    if (in(t, {"highest", "uppermost", "topmost"})) return emit(ItemKind::Top);
    // In a tower, "blue first" is put down first, at the bottom, and "red last" on top;
    // elsewhere "first" only orders the telling ("first put red in the basket").
    const bool building = std::any_of(out_.begin(), out_.end(), [](const Item& i) {
      return i.kind == ItemKind::Stack || (i.kind == ItemKind::Group && !i.tower.empty());
    });
    if (building && t == "first") return emit(ItemKind::Bottom);
    if (building && t == "last") return emit(ItemKind::Top);
    // "Z stays where it is", "Y stays put": on what it stands on now.
    if (in(t, {"stays", "remains", "stay", "remain"})) {
      const world::Block& b = *world_.block(out_.back().id);
      std::size_t end = k + 1;
      if (const auto e = seq(end, {"where", "it", "is"}))
        end = *e;
      else if (const auto e2 = seq(end, {"in", "place"}))
        end = *e2;
      else if (is(end, {"put", "there"}))
        ++end;
      if (b.on.kind == world::Support::Kind::Held) return failed("'" + typed(k - 1, end) + "': it is held");
      push(ItemKind::On, k, end);
      Item support;
      support.kind = b.on.kind == world::Support::Kind::Block ? ItemKind::Block : ItemKind::Place;
      support.id = b.on.id;
      support.phrase = typed(k, end);
      out_.push_back(std::move(support));
      return end;
    }
  }
  if (in(t, kOnWords)) return emit(ItemKind::On);
  if (in(t, kUnderWords)) return emit(ItemKind::Under);
  if (in(t, kSeparatorWords) || t == "then") return emit(ItemKind::Separator);
  if (in(t, kStackWords)) return emit(ItemKind::Stack);
  if (in(t, {"swap", "exchange", "switch", "trade", "interchange"})) return emit(ItemKind::Swap);
  if (in(t, {"reverse", "reversed", "backwards", "opposite", "invert", "inverted", "flip", "flipped"}))
    return emit(ItemKind::Reverse);
  if (in(t, kAlphabeticalWords)) return emit(ItemKind::Alphabetical);
  if (t == "descending") {  // letters sorted down: Z first
    push(ItemKind::Alphabetical, k, k + 1);
    return emit(ItemKind::Reverse);
  }
  if (t == "respectively") return emit(ItemKind::Respectively);
  if (in(t, {"order", "sequence"}) && !out_.empty() &&
      (out_.back().kind == ItemKind::Alphabetical || out_.back().kind == ItemKind::Reverse))
    return k + 1;  // "alphabetical order"
  if (in(t, {"order", "sequence"})) return emit(ItemKind::InOrder);
  if (t == "bottom") return emit(ItemKind::Bottom);
  if (t == "top") return emit(ItemKind::Top);
  // "a tower of red, green and blue", "swap the places of X and Y"
  if (t == "of" && is(k - 1, {"tower", "stack", "pile", "places", "positions", "order", "all", "both", "each"}))
    return k + 1;
  // "a tower of three": how many, which the blocks named say again.
  if ((is(k, kNumbers) || all_digits(t)) && is(k - 1, "of") && is(k - 2, kStackWords)) return k + 1;
  // "a tower on t6 out of red, green and blue": what it is built of.
  if (t == "out" && is(k + 1, "of") &&
      std::any_of(out_.begin(), out_.end(), [](const Item& i) { return i.kind == ItemKind::Stack; }))
    return k + 2;
  if (in(t, kFillers) || in(t, kArticles) || (t == "one" && is(k + 1, {"stack", "tower", "pile"}))) return k + 1;
  if (all_digits(t))
    return failed("'" + w_[k].typed + "' alone is not a section: say 't" + t + "' or 'section " + t + "'");
  if (t == "of")
    return failed("it does not read '" + typed(k > 0 ? k - 1 : k, std::min(k + 3, w_.size())) +
                  "': it reads on, onto, in, into, under and the sections");
  if (const auto run = letter_run(k)) return run;
  unknown_ = k;
  return failed("it does not know the word '" + w_[k].typed + "'");
}

// "from A to Z", "A-Z": alphabetical; "Z to A", "Z-A": reversed. Only where no block is
// lettered A, so that "a" cannot be a block.
std::optional<std::size_t> Scanner::alphabet_range(std::size_t k) {
  if (world_.block("a") != nullptr && !world_.block("a")->letter.empty()) return std::nullopt;
  for (const bool down : {false, true}) {
    const char* first = down ? "z" : "a";
    const char* last = down ? "a" : "z";
    std::optional<std::size_t> e = seq(k, {"?from", first, "to", last});
    if (!e && is(k, first) && is(k + 1, last) && w_[k + 1].joined) e = k + 2;
    if (!e) continue;
    push(ItemKind::Alphabetical, k, *e);
    if (down) push(ItemKind::Reverse, k, *e);
    return e;
  }
  return std::nullopt;
}

// The letter block a one-letter word names, if the scene has it.
const world::Block* Scanner::letter_of(std::size_t k) const {
  if (mark(k) || w_[k].text.size() != 1) return nullptr;
  for (const world::Block& b : world_.blocks)
    if (b.letter.size() == 1 && std::tolower(static_cast<unsigned char>(b.letter[0])) == w_[k].text[0]) return &b;
  return nullptr;
}

// "XYZ", "zyx": the scene's letters run together, each once: those blocks, else none.
std::vector<std::string> Scanner::letter_run_at(std::size_t k) const {
  if (mark(k)) return {};
  const Word& w = w_[k];
  const bool upper = std::all_of(w.typed.begin(), w.typed.end(), [](unsigned char c) { return std::isupper(c); });
  if (w.text.size() < 2 || (!upper && w.text.size() < 3)) return {};
  std::vector<std::string> ids;
  for (const char c : w.text) {
    const world::Block* b = nullptr;
    for (const world::Block& candidate : world_.blocks)
      if (candidate.letter.size() == 1 && std::tolower(static_cast<unsigned char>(candidate.letter[0])) == c)
        b = &candidate;
    if (b == nullptr || std::find(ids.begin(), ids.end(), b->id) != ids.end()) return {};
    ids.push_back(b->id);
  }
  return ids;
}

// A letter run as a list of blocks.
std::optional<std::size_t> Scanner::letter_run(std::size_t k) {
  const std::vector<std::string> ids = letter_run_at(k);
  if (ids.empty()) return std::nullopt;
  for (const std::string& id : ids) {
    Item item;
    block(item, id, k, k + 1);
    item.phrase =
        std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(world_.block(id)->letter[0]))));
    out_.push_back(std::move(item));
  }
  return k + 1;
}

std::vector<Word> split_words(std::string_view text) {
  std::vector<Word> out;
  Word current;
  const auto flush = [&] {
    if (!current.text.empty()) {
      // Quotes around a word are not part of it.
      while (!current.typed.empty() && current.typed.back() == '\'') current.typed.pop_back();
      while (!current.typed.empty() && current.typed.front() == '\'') current.typed.erase(0, 1);
      // "Y's place": a letter's possessive is the letter.
      if (current.text.size() == 2 && current.text[1] == 's' && current.typed.size() == 3 && current.typed[1] == '\'') {
        current.text.resize(1);
        current.typed.resize(1);
      }
      out.push_back(current);
    }
    current = Word{};
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\'') {  // "don't" is one word, read as "dont"
      current.typed += '\'';
      continue;
    }
    // U+2018/U+2019, the quotes a phone or word processor types for an apostrophe.
    if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        (static_cast<unsigned char>(text[i + 2]) == 0x98 || static_cast<unsigned char>(text[i + 2]) == 0x99)) {
      current.typed += '\'';
      i += 2;
      continue;
    }
    // Dashes (U+2013, U+2014) and the ellipsis (U+2026) part clauses; the arrow (U+2192) is "to";
    // curly double quotes (U+201C, U+201D) are nothing.
    if (c == 0xE2 && i + 2 < text.size() &&
        (static_cast<unsigned char>(text[i + 1]) == 0x80 || static_cast<unsigned char>(text[i + 1]) == 0x86)) {
      const auto second = static_cast<unsigned char>(text[i + 1]), third = static_cast<unsigned char>(text[i + 2]);
      const bool dash = second == 0x80 && (third == 0x93 || third == 0x94 || third == 0xA6);
      const bool arrow = second == 0x86 && third == 0x92;
      const bool quote = second == 0x80 && (third == 0x9C || third == 0x9D);
      if (dash || arrow || quote) {
        flush();
        if (dash) out.push_back(Word{",", std::string(text.substr(i, 3)), true});
        if (arrow) out.push_back(Word{"to", std::string(text.substr(i, 3)), false});
        i += 2;
        continue;
      }
    }
    if (std::isalnum(c) != 0 || c >= 0x80) {
      current.typed += static_cast<char>(c);
      current.text += static_cast<char>(c < 0x80 ? std::tolower(c) : c);
      continue;
    }
    flush();
    // "a-z", "upside-down": the next word is joined to this one.
    if (c == '-' && i > 0 && i + 1 < text.size() && std::isalnum(static_cast<unsigned char>(text[i - 1])) != 0 &&
        std::isalnum(static_cast<unsigned char>(text[i + 1])) != 0)
      current.joined = true;
    if (c == '-' && i + 1 < text.size() && text[i + 1] == '>') {  // "blue -> basket"
      out.push_back(Word{"to", "->", false});
      ++i;
      continue;
    }
    if (c == '@') {  // "@ t6"
      out.push_back(Word{"at", "@", false});
      continue;
    }
    if (c != 0 && std::strchr(",;:.!?()[]&/", c) != nullptr) {  // a slash parts clauses: "X on blue / Y on red"
      const std::string s(1, static_cast<char>(c));
      out.push_back(Word{c == '&' ? "and" : c == '/' ? "," : s, s, c != '&'});
    }
  }
  flush();
  return out;
}

Items read_items(const world::World& world, const std::vector<Word>& words) {
  return Scanner(world, words).run();
}

}  // namespace nesy::llm::detail
