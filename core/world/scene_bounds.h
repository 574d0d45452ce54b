#pragma once

// The ranges a scene file's geometry must be in (docs/world.md, "Bounds"). Every value is
// finite already (JsonNode::number); these catch what is finite but not a UR5e cell: a
// length in millimetres where metres belong, a sign lost, a size of nothing or of a house.
// Each refusal is located like every other error of the reader.

#include "world/cell.h"
#include "world/geometry.h"
#include "world/json_reader.h"

namespace nesy::world {

// Every position (sections, basket, arm bases, camera) within ±5 m of the origin on each
// axis: a two-arm UR5e cell (850 mm reach) fits in a few metres; 5 m takes any room and
// still refuses 790 for 0.79.
inline constexpr double kWorkspaceHalfExtent = 5.0;
// The table top above the world origin: 0 (origin on the table) to 2 m (a bench is 0.7–1.0).
inline constexpr double kMaxTableHeight = 2.0;
// A section's and the basket's z is where a 5 cm block standing there has its centre, so it
// is the table height plus 25 mm, to within this (the basket's floor may be a little
// higher): a place above or inside the table would plan blocks in the air or in the wood.
inline constexpr double kPlaceHeightTolerance = 0.01;
// A block's edge, metres (a UR5e gripper's fingers close on tens of millimetres).
inline constexpr double kMaxBlockSize = 0.5;
// Each side of the basket's outer size: more than nothing, at most 1 m (it stands on the table).
inline constexpr double kMaxBasketSize = 1.0;
// An image side in pixels: 4096 takes 4K (3840 × 2160); the simulated camera renders every
// pixel, so a bound on the side is a bound on its memory.
inline constexpr int kMaxImageSide = 4096;
// Focal lengths in pixels: more than 0, at most 100,000 (a D455's is about 640 at 1280 px).
inline constexpr double kMaxFocalLength = 1e5;

}  // namespace nesy::world

namespace nesy::world::detail {

// A position [x, y, z] inside the workspace.
[[nodiscard]] Vec3 read_position(const JsonNode& n);
// {"position": …, "orientation": [x, y, z, w]} with a unit quaternion.
[[nodiscard]] Pose read_pose(const JsonNode& n);
[[nodiscard]] double read_table_height(const JsonNode& n);
// `pose`'s z (the pose node) against the table: see kPlaceHeightTolerance.
void check_place_height(const JsonNode& pose, const Pose& place, double table_height);
[[nodiscard]] Vec3 read_basket_size(const JsonNode& n);
[[nodiscard]] double read_block_size(const JsonNode& n);
// {"width", "height", "fx", "fy", "cx", "cy"}: the principal point within the image.
[[nodiscard]] CameraIntrinsics read_intrinsics(const JsonNode& n);

}  // namespace nesy::world::detail
