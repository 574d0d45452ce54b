#include "world/section_move.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "world/world.h"

namespace nesy::world {

namespace {

constexpr double kArmReach = 0.85;    // UR5e, base axis to tool flange
constexpr double kBaseRadius = 0.15;  // the base and shoulder's footprint, with margin

}  // namespace

double section_gap(double ax, double ay, double bx, double by) {
  return std::max(std::fabs(ax - bx), std::fabs(ay - by));
}

bool against_basket(const Basket& basket, double x, double y) {
  const double half = std::max(basket.size.x, basket.size.y) / 2;
  return section_gap(x, y, basket.pose.position.x, basket.pose.position.y) < half + kSectionSpacing / 2;
}

Issues check_section_move(const Cell& cell, std::string_view section, double x, double y) {
  Issues issues;
  const TableSection* moved = cell.section(section);
  if (moved == nullptr) {
    issues.push_back({"world.unknown-object", "'" + std::string(section) + "' is not a table section"});
    return issues;
  }
  if (!std::isfinite(x) || !std::isfinite(y)) {
    issues.push_back({"world.section-pose", "a section's position must be a finite number of metres"});
    return issues;
  }
  for (const TableSection& other : cell.sections) {
    if (other.id == moved->id) continue;
    const double gap = section_gap(x, y, other.pose.position.x, other.pose.position.y);
    if (gap < kSectionSpacing)
      issues.push_back({"world.section-overlap",
                        fmt::format("{} would be {:.0f} mm from {} ({}); sections need {:.0f} mm between centres",
                                    moved->id, 1000 * gap, other.id, other.label, 1000 * kSectionSpacing)});
  }
  if (against_basket(cell.basket, x, y))
    issues.push_back({"world.section-overlap", fmt::format("{} would stand in or against the basket", moved->id)});

  bool reachable = false;
  for (const Arm& arm : cell.arms) {
    const double d = std::hypot(x - arm.base.position.x, y - arm.base.position.y);
    if (d < kBaseRadius)
      issues.push_back({"world.section-pose", fmt::format("{} would stand on the {} arm's base", moved->id, arm.id)});
    if (d <= kArmReach) reachable = true;
  }
  if (!reachable && !cell.arms.empty())
    issues.push_back({"world.section-pose", fmt::format("{} at ({:.3f}, {:.3f}) is out of both arms' reach ({:.0f} mm)",
                                                        moved->id, x, y, 1000 * kArmReach)});
  return issues;
}

Cell with_section_moved(Cell cell, std::string_view section, double x, double y) {
  for (TableSection& s : cell.sections) {
    if (s.id != section) continue;
    // To the micrometre, as scene files keep positions: a moved cell survives a save unchanged.
    s.pose.position.x = std::round(x * 1e6) / 1e6;
    s.pose.position.y = std::round(y * 1e6) / 1e6;
  }
  return cell;
}

}  // namespace nesy::world
