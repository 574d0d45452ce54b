#include "world/scene_bounds.h"

#include <fmt/format.h>

#include <cmath>
#include <tuple>
#include <utility>

#include "world/world.h"

namespace nesy::world::detail {

namespace {

// 6 significant digits: "1e+308", "-5", "0.765" — the value as the file gives it, near enough.
std::string number(double v) {
  return fmt::format("{:g}", v);
}

}  // namespace

Vec3 read_position(const JsonNode& n) {
  const std::vector<double> v = n.numbers(3);
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::fabs(v[i]) > kWorkspaceHalfExtent)
      n.items()[i].fail(fmt::format("{} = {} m is outside the workspace (each coordinate within ±{:g} m of the origin)",
                                    "xyz"[i], number(v[i]), kWorkspaceHalfExtent));
  }
  return {v[0], v[1], v[2]};
}

Pose read_pose(const JsonNode& n) {
  n.only({"position", "orientation"});
  Pose pose;
  pose.position = read_position(n.at("position"));
  const JsonNode q = n.at("orientation");
  const std::vector<double> v = q.numbers(4);
  pose.orientation = {v[0], v[1], v[2], v[3]};
  const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
  if (std::abs(norm - 1) > 1e-3) q.fail("the orientation [x, y, z, w] is not a unit quaternion");
  return pose;
}

double read_table_height(const JsonNode& n) {
  const double h = n.number();
  if (h < 0 || h > kMaxTableHeight)
    n.fail(fmt::format("a table height of {} m: the table top is 0 to {:g} m above the world origin", number(h),
                       kMaxTableHeight));
  return h;
}

void check_place_height(const JsonNode& pose, const Pose& place, double table_height) {
  const double want = table_height + kBlockSize / 2;
  if (std::fabs(place.position.z - want) > kPlaceHeightTolerance)
    pose.at("position")
        .items()[2]
        .fail(fmt::format(
            "z = {} m is not on the table: a place's z is a 5 cm block's centre there, the table height {:g} + 0.025 "
            "= {:g} m (within {:g} mm)",
            number(place.position.z), table_height, want, 1000 * kPlaceHeightTolerance));
}

Vec3 read_basket_size(const JsonNode& n) {
  const std::vector<double> v = n.numbers(3);
  for (std::size_t i = 0; i < 3; ++i) {
    if (v[i] <= 0 || v[i] > kMaxBasketSize)
      n.items()[i].fail(fmt::format("the basket's {} size is {} m: each side is more than 0 and at most {:g} m",
                                    "xyz"[i], number(v[i]), kMaxBasketSize));
  }
  return {v[0], v[1], v[2]};
}

double read_block_size(const JsonNode& n) {
  const double size = n.number();
  if (size <= 0 || size > kMaxBlockSize)
    n.fail(fmt::format("a block's size is its edge in metres, in (0, {:g}]; found {}", kMaxBlockSize, number(size)));
  return size;
}

CameraIntrinsics read_intrinsics(const JsonNode& n) {
  n.only({"width", "height", "fx", "fy", "cx", "cy"});
  CameraIntrinsics k;
  for (auto [key, side] : {std::pair{"width", &k.width}, std::pair{"height", &k.height}}) {
    const JsonNode v = n.at(key);
    *side = v.integer();
    if (*side < 1 || *side > kMaxImageSide)
      v.fail(
          fmt::format("an image {} of {} pixels: the image size is 1 to {} pixels a side", key, *side, kMaxImageSide));
  }
  for (auto [key, focal] : {std::pair{"fx", &k.fx}, std::pair{"fy", &k.fy}}) {
    const JsonNode v = n.at(key);
    *focal = v.number();
    if (*focal <= 0 || *focal > kMaxFocalLength)
      v.fail(fmt::format("a focal length {} of {} pixels: it is more than 0 and at most {:g}", key, number(*focal),
                         kMaxFocalLength));
  }
  for (auto [key, centre, side] : {std::tuple{"cx", &k.cx, k.width}, std::tuple{"cy", &k.cy, k.height}}) {
    const JsonNode v = n.at(key);
    *centre = v.number();
    if (*centre < 0 || *centre > side)
      v.fail(
          fmt::format("a principal point {} of {} pixels is outside the image (0 to {})", key, number(*centre), side));
  }
  return k;
}

}  // namespace nesy::world::detail
