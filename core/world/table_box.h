#pragma once

// The table's extent, once for every floor that builds it: the collision world checks motion
// against it, the 3D view and the simulated camera draw it. The cell has no table outline (a
// scene file gives only its height), so the table is what its furniture needs.

#include <span>

#include "world/cell.h"
#include "world/geometry.h"

namespace nesy::world {

// A 4 cm slab (docs/robot.md "Collision world"), its top at the cell's table height.
inline constexpr double kTableThickness = 0.04;
// How far the table reaches beyond the sections' centres, the basket's footprint and the arm
// bases. It also covers a section's 7 cm marking and a 5 cm block standing there, so those
// need no padding of their own.
inline constexpr double kTableMargin = 0.15;

// Axis-aligned, in the world frame (metres).
struct TableBox {
  Vec3 min;
  Vec3 max;
  [[nodiscard]] Vec3 centre() const { return {(min.x + max.x) / 2, (min.y + max.y) / 2, (min.z + max.z) / 2}; }
  [[nodiscard]] Vec3 size() const { return {max.x - min.x, max.y - min.y, max.z - min.z}; }
  friend bool operator==(const TableBox&, const TableBox&) = default;
};

// The slab under the cell's sections, basket and arms, plus `more_arm_bases`: where arms stand
// that the cell does not place (a robot model's own mounts; this floor cannot see the model).
[[nodiscard]] TableBox table_box(const Cell& cell, std::span<const Vec3> more_arm_bases = {});

}  // namespace nesy::world
