#include "world/phrasing.h"

#include <algorithm>

namespace nesy::world {

namespace {

// "a, b and c"
std::string join_and(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += i + 1 == parts.size() ? " and " : ", ";
    out += parts[i];
  }
  return out;
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i > 0 ? separator : "") + parts[i];
  return out;
}

// "the front right section" / "the basket" / "the red block".
std::string the_support(const World& world, const Support& s) {
  if (s.kind == Support::Kind::Block) {
    const Block* b = world.block(s.id);
    return b != nullptr && !b->letter.empty() ? "block " + b->letter : "the " + s.id + " block";
  }
  if (const TableSection* section = world.cell.section(s.id)) return "the " + section->label + " section";
  return "the " + s.id;
}

// "blue" / "t6" / "basket": the terse form operators also type.
std::string terse_support(const World& world, const Support& s) {
  return s.kind == Support::Kind::Block ? spoken_name(world, s.id) : s.id;
}

std::vector<std::string> pick_place(const World& world, const StructuredGoal& goal) {
  const GoalPlacement& p = goal.placements.front();
  const std::string name = spoken_name(world, p.block);
  const Block* b = world.block(p.block);
  const std::string the_block = b != nullptr && !b->letter.empty() ? "block " + name : "the " + name + " block";
  const std::string into = p.on.id == world.cell.basket.id ? "the basket" : the_support(world, p.on);
  return {"put " + the_block + " in " + into, "move " + the_block + " into " + into, "place " + name + " in " + into,
          "pick up " + the_block + " and drop it into " + into};
}

std::vector<std::string> stack(const World& world, const StructuredGoal& goal) {
  std::vector<std::string> names;
  for (const GoalPlacement& p : goal.placements) names.push_back(spoken_name(world, p.block));
  const Support& base = goal.placements.front().on;
  const std::string where = the_support(world, base);
  std::vector<std::string> out;
  // The paper's form: "stack red at the bottom, green in the middle, blue on top, on the right side".
  std::string ordered = "stack " + names.front() + " at the bottom";
  for (std::size_t i = 1; i + 1 < names.size(); ++i)
    ordered += names.size() == 3 ? ", " + names[i] + " in the middle" : ", then " + names[i];
  if (names.size() > 1) ordered += ", " + names.back() + " on top";
  out.push_back(ordered + ", on " + where);
  out.push_back("build a tower on " + where + ": " + names.front() + " at the bottom, then " +
                join(std::vector<std::string>(names.begin() + 1, names.end()), ", then "));
  std::vector<std::string> top_down(names.rbegin(), names.rend());
  out.push_back("put " + join(top_down, " on ") + " on " + terse_support(world, base));
  out.push_back("make a stack on " + where + " with " + join_and(names) + " from bottom to top");
  return out;
}

std::vector<std::string> rearrange(const World& world, const StructuredGoal& goal) {
  std::vector<std::string> terse, long_form;
  for (const GoalPlacement& p : goal.placements) {
    terse.push_back(spoken_name(world, p.block) + " on " + terse_support(world, p.on));
    long_form.push_back(spoken_name(world, p.block) + " on " + the_support(world, p.on));
  }
  std::vector<std::string> out = {"put " + join_and(terse), "put " + join_and(long_form),
                                  "move the letter blocks so that " + join_and(terse)};
  // "in alphabetical order from left to right" when the letters' targets are blocks on
  // the sections of one row and the letters read alphabetically (or backwards) from left
  // to right there. Left is +y (docs/decisions.md: the operator faces +x).
  struct Spot {
    double y;
    std::string letter;
  };
  std::vector<Spot> spots;
  double row_x = 0;
  for (const GoalPlacement& p : goal.placements) {
    const Block* letter = world.block(p.block);
    const Block* base = p.on.kind == Support::Kind::Block ? world.block(p.on.id) : nullptr;
    if (letter == nullptr || letter->letter.empty() || base == nullptr || base->on.kind != Support::Kind::Table)
      return out;
    const TableSection* s = world.cell.section(base->on.id);
    if (s == nullptr || (!spots.empty() && s->pose.position.x != row_x)) return out;
    row_x = s->pose.position.x;
    spots.push_back({s->pose.position.y, letter->letter});
  }
  if (spots.size() < 2) return out;
  std::sort(spots.begin(), spots.end(), [](const Spot& a, const Spot& b) { return a.y > b.y; });
  std::vector<std::string> letters;
  for (const Spot& s : spots) letters.push_back(s.letter);
  std::vector<std::string> sorted = letters;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::string> reversed(sorted.rbegin(), sorted.rend());
  if (letters == sorted) {
    out.insert(out.begin(), "put " + join(sorted, ", ") + " in alphabetical order from left to right");
    out.push_back("arrange the letter blocks alphabetically from left to right");
  } else if (letters == reversed) {
    out.insert(out.begin(), "put " + join(sorted, ", ") + " in reverse alphabetical order from left to right");
    out.push_back("arrange the letter blocks in reverse alphabetical order from left to right");
  }
  return out;
}

}  // namespace

std::string spoken_name(const World& world, const std::string& block) {
  const Block* b = world.block(block);
  if (b == nullptr) return block;
  return b->letter.empty() ? b->colour : b->letter;
}

std::vector<std::string> phrase_goal(const World& world, TaskKind kind, const StructuredGoal& goal) {
  if (goal.placements.empty()) return {};
  switch (kind) {
    case TaskKind::PickPlace:
      return pick_place(world, goal);
    case TaskKind::Stack:
      return stack(world, goal);
    case TaskKind::Rearrange:
      return rearrange(world, goal);
  }
  return {};
}

}  // namespace nesy::world
