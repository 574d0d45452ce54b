#include "world/world.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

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
        if (world.block(b.on.id) == nullptr) {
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
  // Every block must rest, through blocks, on a table object or a gripper.
  for (const Block& start : world.blocks) {
    const Block* b = &start;
    std::size_t steps = 0;
    while (b != nullptr && b->on.kind == Support::Kind::Block && steps++ <= world.blocks.size())
      b = world.block(b->on.id);
    if (b != nullptr && b->on.kind == Support::Kind::Block && b->on.id != b->id) {
      issues.push_back({"world.cycle", "block '" + start.id +
                                           "' rests on no table: the blocks under it stand on each other in a ring"});
    }
  }
  if (!issues.empty()) return issues;
  // Symbolically sound, but two sections (or a section and the basket) may be so close that
  // what stands on them intersects: blocks that overlap in space.
  std::vector<std::pair<const Block*, Pose>> placed;
  for (const Block& b : world.blocks) {
    if (const std::optional<Pose> p = pose_of(world, b.id)) placed.emplace_back(&b, *p);
  }
  for (std::size_t i = 0; i < placed.size(); ++i) {
    for (std::size_t k = i + 1; k < placed.size(); ++k) {
      const auto& [a, pa] = placed[i];
      const auto& [b, pb] = placed[k];
      const double reach = (a->size + b->size) / 2 - 1e-6;  // faces may touch
      const Vec3 d{pa.position.x - pb.position.x, pa.position.y - pb.position.y, pa.position.z - pb.position.z};
      if (std::fabs(d.x) < reach && std::fabs(d.y) < reach && std::fabs(d.z) < reach) {
        issues.push_back({"world.overlap", fmt::format("blocks '{}' and '{}' overlap: their centres are {:.3f} m apart "
                                                       "(their sections are too close for their size)",
                                                       a->id, b->id, std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z))});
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
