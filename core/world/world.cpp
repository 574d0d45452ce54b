#include "world/world.h"

#include <absl/container/flat_hash_map.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace nesy::world {

const Block* World::held_by(std::string_view arm) const {
  const auto it = std::find_if(blocks.begin(), blocks.end(),
                               [&](const Block& b) { return b.on.kind == Support::Kind::Held && b.on.id == arm; });
  return it == blocks.end() ? nullptr : &*it;
}

const Block* World::block(std::string_view id) const {
  const auto it = std::find_if(blocks.begin(), blocks.end(), [&](const Block& b) { return b.id == id; });
  return it == blocks.end() ? nullptr : &*it;
}

Block* World::block(std::string_view id) {
  return const_cast<Block*>(std::as_const(*this).block(id));
}

const Block* World::block_on(std::string_view id) const {
  for (const Block& b : blocks) {
    if (b.on.kind != Support::Kind::Held && b.on.id == id) return &b;
  }
  return nullptr;
}

double World::stack_height(std::string_view table_object) const {
  double height = 0;
  for (const std::string& id : tower(table_object)) height += block(id)->size;
  return height;
}

std::vector<std::string> World::tower(std::string_view table_object) const {
  std::vector<std::string> out;
  std::string_view below = table_object;
  // Bounded by the block count so that a cycle cannot loop forever.
  while (out.size() <= blocks.size()) {
    const Block* b = block_on(below);
    if (b == nullptr) break;
    out.push_back(b->id);
    below = b->id;
  }
  return out;
}

std::vector<std::string> World::free_sections() const {
  std::vector<std::string> out;
  for (const TableSection& s : cell.sections) {
    if (block_on(s.id) == nullptr) out.push_back(s.id);
  }
  return out;
}

std::optional<Support> World::resolve(std::string_view name) const {
  if (cell.is_table_object(name)) return Support::table(std::string(name));
  if (block(name) != nullptr) return Support::block(std::string(name));
  return std::nullopt;
}

Issues check_world(const World& world) {
  Issues issues;
  std::set<std::string, std::less<>> names;
  for (const std::string& t : world.cell.table_objects()) {
    if (!names.insert(t).second) issues.push_back({"world.duplicate-id", "the name '" + t + "' is used twice"});
  }
  for (const Block& b : world.blocks) {
    if (b.id.empty())
      issues.push_back({"world.duplicate-id", "a block has no id"});
    else if (!names.insert(b.id).second)
      issues.push_back({"world.duplicate-id", "the name '" + b.id + "' is used twice"});
  }
  // Blocks by name, once: every lookup below is constant time, so checking is linear in the
  // blocks (a 10,000-block tower loads as fast as ten towers of a thousand).
  absl::flat_hash_map<std::string_view, std::size_t> index;
  index.reserve(world.blocks.size());
  for (std::size_t i = 0; i < world.blocks.size(); ++i) index.emplace(world.blocks[i].id, i);
  // At most one thing directly on each support (and in each gripper).
  std::set<std::string, std::less<>> occupied, held_by;
  for (const Block& b : world.blocks) {
    switch (b.on.kind) {
      case Support::Kind::Table:
        if (!world.cell.is_table_object(b.on.id)) {
          issues.push_back({"world.unknown-object", "block '" + b.id + "' stands on '" + b.on.id +
                                                        "', which is not a table section or the basket"});
        } else if (!occupied.insert(b.on.id).second) {
          issues.push_back({"world.two-bases", "two blocks stand directly on '" + b.on.id + "'"});
        }
        break;
      case Support::Kind::Block:
        if (!index.contains(b.on.id)) {
          issues.push_back(
              {"world.unknown-object", "block '" + b.id + "' stands on '" + b.on.id + "', which is not a block"});
        } else if (b.on.id == b.id) {
          issues.push_back({"world.cycle", "block '" + b.id + "' stands on itself"});
        } else if (!occupied.insert(b.on.id).second) {
          issues.push_back({"world.two-on-block", "two blocks stand directly on '" + b.on.id + "'"});
        }
        break;
      case Support::Kind::Held:
        if (!b.on.id.empty() && world.cell.arm(b.on.id) == nullptr)
          issues.push_back(
              {"world.unknown-object", "block '" + b.id + "' is held by '" + b.on.id + "', which is not an arm"});
        else if (!held_by.insert(b.on.id).second)
          issues.push_back(
              {"world.arm", "two blocks are held by " + (b.on.id.empty() ? "the arm" : "'" + b.on.id + "'")});
        break;
    }
  }
  // Every block must rest, through blocks, on a table object or a gripper. Each block is
  // walked once: a walk ends on a block already known.
  const auto below = [&](std::size_t i) -> std::optional<std::size_t> {
    const Block& b = world.blocks[i];
    if (b.on.kind != Support::Kind::Block) return std::nullopt;
    const auto it = index.find(b.on.id);
    return it == index.end() ? std::nullopt : std::optional<std::size_t>(it->second);
  };
  // SelfRing: the chain ends on a block standing on itself, reported once above.
  enum class Rest : unsigned char { Unknown, Walking, Rests, Ring, SelfRing };
  std::vector<Rest> rest(world.blocks.size(), Rest::Unknown);
  std::vector<std::size_t> walk;
  for (std::size_t start = 0; start < world.blocks.size(); ++start) {
    walk.clear();
    std::optional<std::size_t> at = start;
    while (at && rest[*at] == Rest::Unknown) {
      rest[*at] = Rest::Walking;
      walk.push_back(*at);
      at = below(*at);
    }
    // Ended on a table, a gripper or an unknown name (reported above), on a block already
    // known, or back on this walk: a ring.
    Rest outcome = !at ? Rest::Rests : rest[*at] == Rest::Walking ? Rest::Ring : rest[*at];
    if (outcome == Rest::Ring && world.blocks[*at].on.id == world.blocks[*at].id) outcome = Rest::SelfRing;
    for (const std::size_t i : walk) rest[i] = outcome;
  }
  for (std::size_t i = 0; i < world.blocks.size(); ++i) {
    if (rest[i] == Rest::Ring) {
      issues.push_back({"world.cycle", "block '" + world.blocks[i].id +
                                           "' rests on no table: the blocks under it stand on each other in a ring"});
    }
  }
  if (!issues.empty()) return issues;
  // Symbolically sound, but two sections (or a section and the basket) may be so close that
  // what stands on them intersects: blocks that overlap in space. Poses top down from each
  // support, then a grid of cells as wide as the largest block: only blocks in neighbouring
  // cells can overlap.
  std::vector<std::optional<Pose>> poses(world.blocks.size());
  std::vector<bool> posed(world.blocks.size(), false);
  for (std::size_t start = 0; start < world.blocks.size(); ++start) {
    walk.clear();
    std::optional<std::size_t> at = start;
    while (at && !posed[*at]) {
      walk.push_back(*at);
      at = below(*at);
    }
    // Down to a support with a pose (or none): now back up the walk.
    std::optional<Pose> base;
    double top = 0;
    if (at) {
      base = poses[*at];
      if (base) top = base->position.z + world.blocks[*at].size / 2;
    } else {
      const Block& lowest = world.blocks[walk.back()];
      if (lowest.on.kind == Support::Kind::Table) {
        if (const Pose* place = world.cell.place_pose(lowest.on.id)) {
          base = Pose{{place->position.x, place->position.y, 0}, {}};
          top = place->position.z - kBlockSize / 2;  // a place pose's z is a 5 cm block's centre
        }
      }
    }
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
      posed[*it] = true;
      if (!base) continue;
      const double size = world.blocks[*it].size;
      poses[*it] = Pose{{base->position.x, base->position.y, top + size / 2}, {}};
      top += size;
    }
  }
  double cell = kBlockSize;
  for (const Block& b : world.blocks) cell = std::max(cell, b.size);
  const auto cell_of = [cell](double v) { return static_cast<long long>(std::floor(v / cell)); };
  absl::flat_hash_map<std::tuple<long long, long long, long long>, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i])
      grid[{cell_of(poses[i]->position.x), cell_of(poses[i]->position.y), cell_of(poses[i]->position.z)}].push_back(i);
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i]) continue;
    const Vec3& pa = poses[i]->position;
    const long long cx = cell_of(pa.x), cy = cell_of(pa.y), cz = cell_of(pa.z);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto found = grid.find(std::tuple{cx + dx, cy + dy, cz + dz});
          if (found == grid.end()) continue;
          for (const std::size_t k : found->second) {
            if (k <= i) continue;  // each pair once
            const Block& a = world.blocks[i];
            const Block& b = world.blocks[k];
            const Vec3& pb = poses[k]->position;
            const double reach = (a.size + b.size) / 2 - 1e-6;  // faces may touch
            const Vec3 d{pa.x - pb.x, pa.y - pb.y, pa.z - pb.z};
            if (std::fabs(d.x) < reach && std::fabs(d.y) < reach && std::fabs(d.z) < reach) {
              issues.push_back(
                  {"world.overlap", fmt::format("blocks '{}' and '{}' overlap: their centres are {:.3f} m apart "
                                                "(their sections are too close for their size)",
                                                a.id, b.id, std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z))});
            }
          }
        }
      }
    }
  }
  return issues;
}

std::optional<Pose> pose_of(const World& world, std::string_view id) {
  const Block* b = world.block(id);
  double height_above = 0;  // from the block's centre down to the top of the table object
  std::size_t steps = 0;
  while (b != nullptr && steps++ <= world.blocks.size()) {
    height_above += b->size / 2;
    switch (b->on.kind) {
      case Support::Kind::Held:
        return std::nullopt;
      case Support::Kind::Table: {
        const Pose* place = world.cell.place_pose(b->on.id);
        if (place == nullptr) return std::nullopt;
        // The place pose's z is a 5 cm block's centre; its floor is half a block lower.
        const double floor = place->position.z - kBlockSize / 2;
        return Pose{{place->position.x, place->position.y, floor + height_above}, {}};
      }
      case Support::Kind::Block:
        b = world.block(b->on.id);
        if (b != nullptr) height_above += b->size / 2;
        break;
    }
  }
  return std::nullopt;
}

}  // namespace nesy::world
