#pragma once

// An operator moving a table section (a recalibration: the section is measured to stand
// elsewhere than the scene file says). Only its position on the table changes: height and
// the gripper's orientation stay, so a moved section is still a place on the table top.

#include <string_view>

#include "world/cell.h"
#include "world/issue.h"
#include "world/world.h"

namespace nesy::world {

// How far apart two sections' centres must be, along x or y (blocks stand axis-aligned, so
// what stands on neighbours touches along an axis first): a block and a finger's clearance.
// Moves and scene files keep the same spacing.
inline constexpr double kFingerClearance = 0.03;
inline constexpr double kSectionSpacing = kBlockSize + kFingerClearance;

// The Chebyshev distance between two centres on the table.
[[nodiscard]] double section_gap(double ax, double ay, double bx, double by);
// Whether a section at (x, y) stands in or against the basket (its walls' half size, plus
// half the spacing).
[[nodiscard]] bool against_basket(const Basket& basket, double x, double y);

// Why a section may not stand at (x, y), in metres in the world frame; empty = it may.
// It must be a section of the cell; at least a block and a finger's clearance away from
// every other section and from the basket's walls (what stands on neighbours must not
// touch, and a gripper needs room between them); and within reach of at least one arm
// (the UR5e's 850 mm, measured from its base's axis) yet not on top of a base.
[[nodiscard]] Issues check_section_move(const Cell& cell, std::string_view section, double x, double y);

// The cell with the section at (x, y), to the micrometre. Does not check: call
// check_section_move first.
[[nodiscard]] Cell with_section_moved(Cell cell, std::string_view section, double x, double y);

}  // namespace nesy::world
