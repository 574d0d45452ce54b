// The goal reader's placements reading (llm/sim_goal_grammar.h): "A on B" clauses, chains,
// lists paired one to one, "it", and a tower's place or top said after the blocks.
#include <algorithm>

#include "llm/sim_goal_grammar.h"
#include "llm/sim_goal_places.h"

namespace nesy::llm::detail {

// Things from `pos` joined by separators: "X, Y and Z", "blue, red and green". An object
// list stops before a thing a relation follows: "X on blue, Y on red" is two clauses.
std::vector<std::size_t> Grammar::list(std::size_t& pos, bool subjects) const {
  std::vector<std::size_t> out;
  while (pos < items_.size() && items_[pos].thing()) {
    out.push_back(pos++);
    if (items_[out.back()].kind == ItemKind::It) break;
    std::size_t next = pos;
    // A colon ends a list: "in the basket: red" names the place, then what goes there.
    while (next < items_.size() && items_[next].kind == ItemKind::Separator && items_[next].phrase != ":") ++next;
    if (next < items_.size() && items_[next].kind == ItemKind::Separator) break;
    if (next == pos || next >= items_.size() || !items_[next].thing() || items_[next].kind == ItemKind::It) break;
    const bool starts_clause =
        next + 1 < items_.size() && (items_[next + 1].kind == ItemKind::On || items_[next + 1].kind == ItemKind::Under);
    if (!subjects && starts_clause) break;
    if (subjects && items_[next].kind == ItemKind::Place) break;  // blocks move; a place is where to
    pos = next;
  }
  return out;
}

// What "it" stands for: the last thing named before item n (a block only, for a block
// to move), leaving out the clause's own blocks.
std::string Grammar::antecedent(std::size_t n, bool block_only, const std::vector<std::string>& besides) const {
  for (std::size_t i = n; i-- > 0;) {
    const Item& it = items_[i];
    std::vector<std::string> ids;
    if (it.kind == ItemKind::Block) {
      if (!block_only && !it.named_last.empty()) ids.push_back(it.named_last);  // named after the block
      ids.push_back(it.id);
    } else if ((it.kind == ItemKind::Place && !block_only) || (it.kind == ItemKind::It && !it.id.empty())) {
      ids.push_back(it.id);
    }
    for (const std::string& id : ids) {
      if ((block_only && world_.block(id) == nullptr) || contains(besides, id)) continue;
      // "put red on t6, then green on it": t6 has its block already, so it is red.
      if (!block_only && std::any_of(out_.begin(), out_.end(), [&](const GoalPlacement& p) { return p.on.id == id; }))
        continue;
      return id;
    }
  }
  return {};
}

// The blocks a subject names; a "closest" one is nearest to `destination`.
std::vector<std::string> Grammar::subject_blocks(std::size_t n, const std::string& destination) {
  Item& i = items_[n];
  switch (i.kind) {
    case ItemKind::Block:
      return {i.id};
    case ItemKind::Group:
      return i.members;
    case ItemKind::It:
      if (i.id.empty()) i.id = antecedent(n, true, {});
      if (i.id.empty()) fail(quoted(i.phrase) + ": no block is named before it");
      return {i.id};
    case ItemKind::Nearest: {
      const detail::BlockPick pick = destination.empty()
                                         ? detail::BlockPick{{}, quoted(i.phrase) + ": closest to what?"}
                                         : detail::nearest_block(world_, destination, i.farthest, i.phrase);
      if (!pick.error.empty()) {
        fail(pick.error);
        return {};
      }
      i.kind = ItemKind::Block;
      i.id = pick.block;
      return {i.id};
    }
    default:
      fail(quoted(i.phrase) + " is a place, not a block to move");
      return {};
  }
}

std::string Grammar::object_id(std::size_t n, const std::vector<std::string>& subjects) {
  Item& i = items_[n];
  switch (i.kind) {
    case ItemKind::Block:
    case ItemKind::Place:
      return i.id;
    case ItemKind::It:
      if (i.id.empty()) i.id = antecedent(n, false, subjects);
      if (i.id.empty()) fail(quoted(i.phrase) + ": nothing is named before it");
      return i.id;
    case ItemKind::Nearest:
      fail(quoted(i.phrase) + ": closest to what?");
      return {};
    default:
      fail(quoted(i.phrase) + " is not one place");
      return {};
  }
}

// Subjects on objects (under: objects on subjects), one to one or all onto one.
bool Grammar::link(const std::vector<std::size_t>& subjects, ItemKind relation, const std::vector<std::size_t>& objects,
                   bool one_on_the_next) {
  // "move the tower to t6": its bottom block there, the others on it as they stand.
  if (subjects.size() == 1 && !items_[subjects.front()].tower.empty()) {
    const std::vector<std::string>& tower = items_[subjects.front()].members;
    if (relation != ItemKind::On || objects.size() != 1)
      return fail(quoted(items_[subjects.front()].phrase) + " goes onto one place");
    const std::string target = object_id(objects.front(), tower);
    if (!error_.empty()) return false;
    if (contains(tower, target))
      return fail(quoted(items_[subjects.front()].phrase) + " cannot go on " + quoted(spoken(target)));
    for (std::size_t i = 0; i < tower.size(); ++i) put(tower[i], i == 0 ? target : tower[i - 1]);
    return true;
  }
  std::vector<std::string> known;  // subjects that need no destination to be read
  for (std::size_t s : subjects)
    if (items_[s].kind != ItemKind::Nearest)
      for (const std::string& b : subject_blocks(s, {})) known.push_back(b);
  std::vector<std::string> targets;
  for (std::size_t o : objects) targets.push_back(object_id(o, known));
  if (!error_.empty()) return false;
  std::vector<std::string> blocks;
  for (std::size_t s : subjects)
    for (const std::string& b : subject_blocks(s, targets.front())) blocks.push_back(b);
  if (!error_.empty()) return false;
  const std::string phrase = items_[subjects.front()].phrase + " … " + items_[objects.back()].phrase;
  if (relation == ItemKind::Under) {  // "red under green": green on red
    if (blocks.size() != targets.size())
      return fail(quoted(phrase) + ": the blocks and what goes on them do not pair up");
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      if (world_.block(targets[i]) == nullptr)
        return fail(quoted(items_[objects[i]].phrase) + " is a place, not a block to put on " +
                    quoted(spoken(blocks[i])));
      put(targets[i], blocks[i]);
    }
    return true;
  }
  if (one_on_the_next && targets.size() == 1) {  // "red and blue on top of it in that order"
    for (std::size_t i = 0; i < blocks.size(); ++i) put(blocks[i], i == 0 ? targets.front() : blocks[i - 1]);
  } else if (blocks.size() == targets.size()) {
    for (std::size_t i = 0; i < blocks.size(); ++i) put(blocks[i], targets[i]);
  } else if (targets.size() == 1) {
    for (const std::string& b : blocks) put(b, targets.front());
  } else {
    return fail(quoted(phrase) + ": the blocks and the places do not pair up");
  }
  return true;
}

bool Grammar::placed(const std::string& block) const {
  return std::any_of(out_.begin(), out_.end(), [&](const GoalPlacement& p) { return p.block == block; });
}

bool Grammar::supports(const std::string& block) const {
  return std::any_of(out_.begin(), out_.end(), [&](const GoalPlacement& p) { return p.on == Support::block(block); });
}

// "… then blue on top": on the top of the one tower the sentence built.
bool Grammar::stack_on_top(const std::vector<std::string>& blocks) {
  std::vector<std::string> tops;
  for (const GoalPlacement& p : out_)
    if (!supports(p.block) && !contains(blocks, p.block) && !contains(tops, p.block)) tops.push_back(p.block);
  if (tops.size() != 1)
    return fail(quoted("on top") + (tops.empty() ? " of nothing built" : " could be on " + spoken_list(tops)));
  std::string top = tops.front();
  for (const std::string& b : blocks) {
    put(b, top);
    top = b;
  }
  return true;
}

bool Grammar::placements() {
  // Named without a relation ("pick up red and ..."): each block and the words naming it.
  std::vector<std::pair<std::string, std::string>> unplaced;
  std::vector<const Item*> tower_places;       // ", on section 4": under the tower named so far
  std::vector<std::string> on_top, at_bottom;  // "then blue on top", "red at the bottom"
  std::vector<std::size_t> waiting;            // "pick up red and put in the basket": red, waiting for a place
  std::size_t pos = 0;
  while (pos < items_.size() && error_.empty()) {
    const Item& i = items_[pos];
    if (i.kind == ItemKind::Separator || i.kind == ItemKind::Stack || i.kind == ItemKind::InThatOrder) {
      ++pos;
      continue;
    }
    // "red block, basket": a place alone after blocks with none is where they go.
    if (i.kind == ItemKind::Place && !waiting.empty() && pos > 0 && items_[pos - 1].kind == ItemKind::Separator) {
      const std::vector<std::size_t> objects = list(pos, false);
      if (!link(waiting, ItemKind::On, objects)) return false;
      waiting.clear();
      continue;
    }
    if (i.kind == ItemKind::On && !waiting.empty()) {
      ++pos;
      const std::vector<std::size_t> objects = list(pos, false);
      if (objects.empty()) return fail("nothing follows " + quoted(i.phrase));
      if (!link(waiting, ItemKind::On, objects)) return false;
      waiting.clear();
      continue;
    }
    if (i.kind == ItemKind::On) {
      ++pos;
      const std::vector<std::size_t> where = list(pos, false);
      if (where.size() != 1 || items_[where.front()].kind != ItemKind::Place)
        return fail(quoted(i.phrase) + " does not say which place");
      tower_places.push_back(&items_[where.front()]);
      continue;
    }
    if (!i.thing()) return refuse(i, "a list of placements");
    std::vector<std::size_t> subjects = list(pos, true);
    waiting.clear();
    if (pos < items_.size() && (items_[pos].kind == ItemKind::Top || items_[pos].kind == ItemKind::Bottom)) {
      std::vector<std::string>& tagged = items_[pos++].kind == ItemKind::Top ? on_top : at_bottom;
      for (std::size_t s : subjects)
        for (const std::string& b : subject_blocks(s, {})) tagged.push_back(b);
      continue;
    }
    bool related = false;
    while (pos < items_.size() && error_.empty() &&
           (items_[pos].kind == ItemKind::On || items_[pos].kind == ItemKind::Under)) {
      const Item& relation = items_[pos++];
      const std::vector<std::size_t> objects = list(pos, false);
      if (objects.empty()) return fail("nothing follows " + quoted(relation.phrase));
      if (pos < items_.size() && items_[pos].kind == ItemKind::Respectively) ++pos;
      const bool one_on_the_next = pos < items_.size() && items_[pos].kind == ItemKind::InThatOrder;
      link(subjects, relation.kind, objects, one_on_the_next);
      subjects = objects;  // "blue on green on red": green is the next subject
      related = true;
    }
    if (!related) {
      waiting = subjects;
      for (std::size_t s : subjects)
        for (const std::string& b : subject_blocks(s, {})) unplaced.emplace_back(b, items_[s].phrase);
    }
  }
  if (!error_.empty()) return false;
  if (!on_top.empty() && !stack_on_top(on_top)) return false;
  for (const std::string& b : at_bottom)
    if (placed(b) || !supports(b))
      return fail(quoted(spoken(b)) + " at the bottom: the sentence does not put it under the others");
  if (tower_places.size() > 1)
    return fail("two places for one tower: " + quoted(tower_places[0]->phrase) + " and " +
                quoted(tower_places[1]->phrase));
  if (tower_places.size() == 1) {
    std::vector<std::string> roots;  // the bottom of what the text stacked
    for (const GoalPlacement& p : out_)
      if (p.on.kind == Support::Kind::Block && !placed(p.on.id) && !contains(roots, p.on.id)) roots.push_back(p.on.id);
    std::vector<std::string> loose;  // "put into the basket the red block": named, with no place of its own
    for (const auto& [block, phrase] : unplaced)
      if (!placed(block) && !supports(block) && !contains(loose, block)) loose.push_back(block);
    if (roots.empty() && loose.size() == 1) roots = loose;
    if (roots.size() != 1)
      return fail(quoted(tower_places[0]->phrase) +
                  (roots.empty() ? " has no tower to go under it" : " could be under " + spoken_list(roots)));
    put(roots.front(), tower_places[0]->id);
  }
  for (const auto& [block, phrase] : unplaced)
    if (!placed(block) && !supports(block)) return fail("it does not say where " + quoted(phrase) + " should go");
  if (out_.empty())
    return fail(said({ItemKind::Block, ItemKind::Group, ItemKind::Place}) + "it does not say what goes where");
  return true;
}

}  // namespace nesy::llm::detail
