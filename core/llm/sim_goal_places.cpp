#include "llm/sim_goal_places.h"

#include <algorithm>
#include <cmath>

#include "world/phrasing.h"

namespace nesy::llm::detail {

namespace {

// Sections closer than a block's width along an axis are in one column (or row): a moved
// section joins the column it stands in.
constexpr double kSameLine = world::kBlockSize;
// Distances closer than this are a tie (one tower, or blocks placed symmetrically).
constexpr double kTie = 1e-3;

using Lines = std::vector<std::vector<const world::TableSection*>>;

// Columns left to right (largest y first), or rows front to back (smallest x first).
Lines lines(const world::Cell& cell, bool columns) {
  std::vector<const world::TableSection*> sorted;
  for (const world::TableSection& s : cell.sections) sorted.push_back(&s);
  const auto key = [columns](const world::TableSection* s) {
    return columns ? -s->pose.position.y : s->pose.position.x;
  };
  std::stable_sort(sorted.begin(), sorted.end(), [&](auto* a, auto* b) { return key(a) < key(b); });
  Lines out;
  for (const world::TableSection* s : sorted) {
    if (out.empty() || key(s) - key(out.back().front()) > kSameLine) out.emplace_back();
    out.back().push_back(s);
  }
  return out;
}

// The middle one of an odd number of lines; none of an even number.
const std::vector<const world::TableSection*>* middle(const Lines& l) {
  return l.size() % 2 == 1 ? &l[l.size() / 2] : nullptr;
}

bool contains(const std::vector<const world::TableSection*>& line, const world::TableSection* s) {
  return std::find(line.begin(), line.end(), s) != line.end();
}

std::string quoted(const std::string& phrase) {
  return "'" + phrase + "'";
}

double plane_distance(const world::Vec3& a, const world::Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

Area area_of(const world::Cell& cell, const PositionWords& words, const std::string& phrase) {
  const Lines columns = lines(cell, true), rows = lines(cell, false);
  Area area;
  const std::vector<const world::TableSection*>* column = nullptr;
  const std::vector<const world::TableSection*>* row = nullptr;
  if (columns.empty()) {
    area.error = "this cell has no table sections";
    return area;
  }
  if (words.side) {
    if (*words.side != Side::Centre && words.nth > columns.size()) {
      area.error = quoted(phrase) + ": the cell has " + std::to_string(columns.size()) + " columns";
      return area;
    }
    column = *words.side == Side::Left    ? &columns[words.nth - 1]
             : *words.side == Side::Right ? &columns[columns.size() - words.nth]
                                          : middle(columns);
    if (column == nullptr) {
      area.error = quoted(phrase) + ": the cell's " + std::to_string(columns.size()) + " columns have no centre one";
      return area;
    }
  }
  if (words.depth) {
    row = *words.depth == Depth::Front ? &rows.front() : *words.depth == Depth::Back ? &rows.back() : middle(rows);
    if (row == nullptr || (rows.size() < 2 && *words.depth != Depth::Middle)) {
      area.error = quoted(phrase) + ": the cell's " + std::to_string(rows.size()) + " row" +
                   (rows.size() == 1 ? " has" : "s have") + " no such row";
      return area;
    }
  }
  for (const world::TableSection& s : cell.sections) {
    if ((column == nullptr || contains(*column, &s)) && (row == nullptr || contains(*row, &s)))
      area.sections.push_back(s.id);
  }
  if (area.sections.empty()) {
    area.error = "no section is at " + quoted(phrase);
    return area;
  }
  if (column != nullptr && row != nullptr) {
    area.one = area.sections.size() == 1 ? area.sections.front() : std::string();
    if (area.one.empty()) area.error = quoted(phrase) + " fits several sections";
  } else if (column != nullptr) {
    // A side alone: the section of that column nearest the operator ("the right side" is
    // the front right section, as the paper's stacking example reads).
    for (const auto& r : rows) {
      for (const world::TableSection* s : r)
        if (area.one.empty() && contains(*column, s)) area.one = s->id;
    }
  } else if (row != nullptr) {
    const auto* centre = middle(columns);
    for (const world::TableSection* s : *row)
      if (centre != nullptr && contains(*centre, s)) area.one = s->id;
    if (area.one.empty()) area.error = quoted(phrase) + " does not say which section of that row";
  }
  return area;
}

bool fits(const world::Block& block, BlockFilter filter) {
  return filter == BlockFilter::Any || (filter == BlockFilter::Plain) == block.letter.empty();
}

BlockPick block_on_sections(const world::World& world, const std::vector<std::string>& sections,
                            const std::string& phrase, BlockFilter filter) {
  std::vector<std::string> found;
  for (const std::string& s : sections) {
    for (const std::string& b : world.tower(s))
      if (fits(*world.block(b), filter)) found.push_back(b);
  }
  if (found.size() == 1) return {found.front(), {}};
  if (found.empty()) return {{}, "no block stands at " + quoted(phrase)};
  return {{}, quoted(phrase) + " could be " + spoken_list(world, found)};
}

BlockPick nth_block(const world::World& world, Side side, std::size_t nth, const std::string& phrase,
                    BlockFilter filter) {
  const double sign = side == Side::Left ? 1 : -1;  // left is +y
  struct Standing {
    std::string block;
    double key;  // distance from that side: smaller is nearer it
  };
  std::vector<Standing> standing;
  for (const world::Block& b : world.blocks) {
    const std::string base = base_of(world, b.id);
    const world::TableSection* s = base.empty() ? nullptr : world.cell.section(base);
    if (s != nullptr && fits(b, filter)) standing.push_back({b.id, -sign * s->pose.position.y});
  }
  if (standing.empty()) return {{}, "no block stands on a section for " + quoted(phrase)};
  std::stable_sort(standing.begin(), standing.end(),
                   [](const Standing& a, const Standing& b) { return a.key < b.key; });
  std::vector<std::vector<std::string>> columns;
  double column_key = 0;
  for (const Standing& s : standing) {
    if (columns.empty() || s.key - column_key > kSameLine) {
      columns.emplace_back();
      column_key = s.key;
    }
    columns.back().push_back(s.block);
  }
  if (nth > columns.size())
    return {{},
            quoted(phrase) + ": the blocks stand in " + std::to_string(columns.size()) + " column" +
                (columns.size() == 1 ? "" : "s")};
  const std::vector<std::string>& found = columns[nth - 1];
  if (found.size() == 1) return {found.front(), {}};
  return {{}, quoted(phrase) + " could be " + spoken_list(world, found)};
}

std::vector<std::string> towers(const world::World& world) {
  std::vector<std::string> out;
  for (const std::string& t : world.cell.table_objects())
    if (world.tower(t).size() >= 2) out.push_back(t);
  return out;
}

BlockPick tower_end(const world::World& world, bool top, const std::string& phrase, BlockFilter filter) {
  const std::vector<std::string> all = towers(world);
  if (all.size() != 1)
    return {{},
            quoted(phrase) + (all.empty() ? ": no block stands on another"
                                          : ": there are towers on " + all.front() + " and " + all[1])};
  std::vector<std::string> tower = world.tower(all.front());  // bottom to top
  std::erase_if(tower, [&](const std::string& b) { return !fits(*world.block(b), filter); });
  if (tower.empty()) return {{}, "no block fits " + quoted(phrase)};
  return {top ? tower.back() : tower.front(), {}};
}

BlockPick nearest_block(const world::World& world, const std::string& reference, bool farthest,
                        const std::string& phrase, BlockFilter filter) {
  const std::optional<world::Vec3> at = position_of(world, reference);
  if (!at) return {{}, quoted(phrase) + ": '" + reference + "' has no position"};
  // The reference's own tower: a block in the basket is not "the block nearest the basket".
  const std::string own_base = world.block(reference) != nullptr ? base_of(world, reference) : reference;
  struct Candidate {
    std::string block;
    double distance;
    double height;
    std::string base;
  };
  std::vector<Candidate> candidates;
  for (const world::Block& b : world.blocks) {
    const std::optional<world::Vec3> p = position_of(world, b.id);
    const std::string base = base_of(world, b.id);
    if (!p || base.empty() || base == own_base || !fits(b, filter)) continue;
    candidates.push_back({b.id, plane_distance(*p, *at), p->z, base});
  }
  if (candidates.empty()) return {{}, "no block to pick for " + quoted(phrase)};
  const auto better = [farthest](double a, double b) { return farthest ? a > b : a < b; };
  double best = candidates.front().distance;
  for (const Candidate& c : candidates)
    if (better(c.distance, best)) best = c.distance;
  std::vector<const Candidate*> tied;
  for (const Candidate& c : candidates)
    if (std::abs(c.distance - best) <= kTie) tied.push_back(&c);
  const Candidate* top = tied.front();
  std::vector<std::string> towers;
  for (const Candidate* c : tied) {
    if (c->height > top->height) top = c;
    if (std::find(towers.begin(), towers.end(), c->base) == towers.end()) towers.push_back(c->base);
  }
  if (towers.size() > 1) {
    std::vector<std::string> names;
    for (const Candidate* c : tied) names.push_back(c->block);
    return {{}, quoted(phrase) + " could be " + spoken_list(world, names) + " (they are equally far)"};
  }
  return {top->block, {}};
}

std::optional<world::Vec3> position_of(const world::World& world, const std::string& id) {
  if (const world::Pose* p = world.cell.place_pose(id)) return p->position;
  if (world.block(id) == nullptr) return std::nullopt;
  const std::optional<world::Pose> pose = world::pose_of(world, id);
  if (!pose) return std::nullopt;
  return pose->position;
}

std::string base_of(const world::World& world, const std::string& block) {
  std::string at = block;
  for (std::size_t steps = 0; steps <= world.blocks.size(); ++steps) {
    const world::Block* b = world.block(at);
    if (b == nullptr) return world.cell.is_table_object(at) ? at : std::string();
    if (b->on.kind == world::Support::Kind::Held) return {};
    at = b->on.id;
  }
  return {};  // a cycle: an inconsistent world
}

std::string spoken_list(const world::World& world, const std::vector<std::string>& blocks, const char* last) {
  std::string out;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (i > 0) out += i + 1 == blocks.size() ? std::string(" ") + last + " " : ", ";
    out += world::spoken_name(world, blocks[i]);
  }
  return out;
}

}  // namespace nesy::llm::detail
