#include "world/table_box.h"

#include <algorithm>

namespace nesy::world {

TableBox table_box(const Cell& cell, std::span<const Vec3> more_arm_bases) {
  // The basket always exists, so its footprint seeds the extent: a cell with no sections and
  // no arms still has a table under its basket.
  const Vec3& b = cell.basket.pose.position;
  double x_min = b.x - cell.basket.size.x / 2, x_max = b.x + cell.basket.size.x / 2;
  double y_min = b.y - cell.basket.size.y / 2, y_max = b.y + cell.basket.size.y / 2;
  const auto include = [&](const Vec3& p) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
  };
  for (const TableSection& s : cell.sections) include(s.pose.position);
  for (const Arm& a : cell.arms) include(a.base.position);
  for (const Vec3& p : more_arm_bases) include(p);
  return {{x_min - kTableMargin, y_min - kTableMargin, cell.table_height - kTableThickness},
          {x_max + kTableMargin, y_max + kTableMargin, cell.table_height}};
}

}  // namespace nesy::world
