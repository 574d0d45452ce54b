#include "world/cell.h"

#include <algorithm>
#include <cmath>

namespace nesy::world {

namespace {

// The paper's tool orientation over a section (gripper pointing down), in (x, y, z, w).
constexpr Quaternion kPlaceOrientation{0.5, -0.5, -0.5, -0.5};
// Section pitch: t1 → t2 in the paper is 0.225 m; rows use the same pitch.
constexpr double kPitch = 0.225;
constexpr double kBackRowX = -0.40;
constexpr double kFirstColumnY = -0.30;
constexpr double kBlockCentreZ = 0.79;  // the paper's z: table surface 0.765 + half a 5 cm block

// Positions are computed from the pitch; rounding to the micrometre keeps them readable in
// scene files (-0.525, not -0.5249999999999999).
double metres(double v) {
  return std::round(v * 1e6) / 1e6;
}

Vec3 at(double x, double y, double z) {
  return {metres(x), metres(y), metres(z)};
}

}  // namespace

const TableSection* Cell::section(std::string_view id) const {
  const auto it = std::find_if(sections.begin(), sections.end(), [&](const TableSection& s) { return s.id == id; });
  return it == sections.end() ? nullptr : &*it;
}

const Arm* Cell::arm(std::string_view id) const {
  const auto it = std::find_if(arms.begin(), arms.end(), [&](const Arm& a) { return a.id == id; });
  return it == arms.end() ? nullptr : &*it;
}

bool Cell::is_table_object(std::string_view id) const {
  return section(id) != nullptr || id == basket.id;
}

std::vector<std::string> Cell::table_objects() const {
  std::vector<std::string> out;
  out.reserve(sections.size() + 1);
  for (const TableSection& s : sections) out.push_back(s.id);
  out.push_back(basket.id);
  return out;
}

const Pose* Cell::place_pose(std::string_view table_object) const {
  if (const TableSection* s = section(table_object)) return &s->pose;
  if (table_object == basket.id) return &basket.pose;
  return nullptr;
}

Cell default_cell() {
  Cell cell;
  cell.table_height = 0.765;
  const char* const labels[2][3] = {{"back left", "back centre", "back right"},
                                    {"front left", "front centre", "front right"}};
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 3; ++column) {
      TableSection s;
      s.id = "t" + std::to_string(row * 3 + column + 1);
      s.label = labels[row][column];
      s.pose.position = at(kBackRowX - row * kPitch, kFirstColumnY - column * kPitch, kBlockCentreZ);
      s.pose.orientation = kPlaceOrientation;
      cell.sections.push_back(std::move(s));
    }
  }
  // The basket continues the front row to the right, one pitch beyond t6.
  cell.basket.pose.position = at(kBackRowX - kPitch, kFirstColumnY - 3 * kPitch, kBlockCentreZ);
  cell.basket.pose.orientation = kPlaceOrientation;
  // The arms stand on the table's centre line, 0.70 m either side of the middle column:
  // each reaches its own two columns and the middle one (the hand-over column).
  const double centre_x = kBackRowX - kPitch / 2;
  const double middle_y = kFirstColumnY - kPitch;
  cell.arms.push_back(Arm{"left", "robot/dual_ur5e.urdf", Pose{at(centre_x, middle_y + 0.70, cell.table_height), {}}});
  cell.arms.push_back(Arm{"right", "robot/dual_ur5e.urdf", Pose{at(centre_x, middle_y - 0.70, cell.table_height), {}}});
  // A RealSense D455 1 m above the table centre looking straight down (optical z = world -z:
  // a half turn about x).
  cell.camera.model = "Intel RealSense D455";
  cell.camera.pose = Pose{at(centre_x, middle_y, cell.table_height + 1.0), {1, 0, 0, 0}};
  return cell;
}

}  // namespace nesy::world
