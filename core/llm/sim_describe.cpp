#include "llm/sim_describe.h"

#include <vector>

namespace nesy::llm {

namespace {

std::string block_name(const world::Block& b) {
  if (!b.letter.empty()) return "block " + b.letter + " (a " + b.colour + " letter block)";
  return "the " + b.colour + " block";
}

std::string support_name(const world::World& w, const world::Support& s) {
  if (s.kind == world::Support::Kind::Block) {
    const world::Block* b = w.block(s.id);
    return b == nullptr ? s.id : (b->letter.empty() ? "the " + b->colour + " block" : "block " + b->letter);
  }
  if (const world::TableSection* section = w.cell.section(s.id))
    return "section " + section->id + " (" + section->label + ")";
  return "the " + s.id;
}

std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

}  // namespace

std::string describe_scene(const world::World& w) {
  std::string out;
  std::vector<std::string> empty_sections;
  bool basket_empty = false;
  for (const std::string& t : w.cell.table_objects()) {
    const std::vector<std::string> tower = w.tower(t);
    if (tower.empty()) {
      if (t == w.cell.basket.id)
        basket_empty = true;
      else
        empty_sections.push_back(t);
    }
    for (const std::string& id : tower) {
      const world::Block* b = w.block(id);
      const std::string where = b->on.kind == world::Support::Kind::Table && b->on.id == w.cell.basket.id
                                    ? "in the basket"
                                    : "on " + support_name(w, b->on);
      out += "- " + capitalised(block_name(*b)) + " is " + where + ".\n";
    }
  }
  for (const world::Block& b : w.blocks) {
    if (b.on.kind == world::Support::Kind::Held) out += "- " + capitalised(block_name(b)) + " is held by a gripper.\n";
  }
  if (w.blocks.empty()) out += "- There are no blocks on the table.\n";
  if (!empty_sections.empty()) {
    std::string list;
    for (std::size_t i = 0; i < empty_sections.size(); ++i) {
      if (i > 0) list += i + 1 == empty_sections.size() ? " and " : ", ";
      list += empty_sections[i];
    }
    out += empty_sections.size() == 1 ? "- Section " + list + " is empty.\n" : "- Sections " + list + " are empty.\n";
  }
  if (basket_empty) out += "- The basket is empty.\n";
  return out;
}

}  // namespace nesy::llm
