#include "exec/workspace_box.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "robot/pose_conversion.h"

namespace nesy::exec {

bool WorkspaceBox::contains(const world::Vec3& p) const {
  return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z && p.z <= max.z;
}

WorkspaceBox cell_workspace(const world::Cell& cell, double margin, double height) {
  WorkspaceBox box{{1e9, 1e9, cell.table_height}, {-1e9, -1e9, cell.table_height + height}};
  const auto include = [&box](const world::Vec3& p) {
    box.min.x = std::min(box.min.x, p.x);
    box.min.y = std::min(box.min.y, p.y);
    box.max.x = std::max(box.max.x, p.x);
    box.max.y = std::max(box.max.y, p.y);
  };
  for (const world::TableSection& s : cell.sections) include(s.pose.position);
  include(cell.basket.pose.position);
  for (const world::Arm& a : cell.arms) include(a.base.position);
  box.min.x -= margin;
  box.min.y -= margin;
  box.max.x += margin;
  box.max.y += margin;
  return box;
}

WorkspaceCheck workspace_check(const robot::RobotModel& model, const world::Cell& cell, const WorkspaceBox& box) {
  std::map<std::string, Eigen::Isometry3d> mounts;
  for (const robot::ArmModel& a : model.arms) mounts[a.name] = a.mount;
  for (const world::Arm& a : cell.arms)
    if (mounts.contains(a.id)) mounts[a.id] = robot::to_eigen(a.base);
  return [&model, mounts, box](const std::string& arm, const robot::Joints& q) -> std::optional<std::string> {
    const robot::ArmModel* a = model.arm(arm);
    if (a == nullptr) return fmt::format("the robot model has no arm '{}'", arm);
    const Eigen::Vector3d tcp = (mounts.at(arm) * a->chain_frames(q)[7] * a->flange_to_tcp).translation();
    const world::Vec3 p{tcp.x(), tcp.y(), tcp.z()};
    if (box.contains(p)) return std::nullopt;
    return fmt::format(
        "the {} arm's tool would be at ({:.3f}, {:.3f}, {:.3f}), outside the workspace box "
        "({:.3f}…{:.3f}, {:.3f}…{:.3f}, {:.3f}…{:.3f})",
        arm, p.x, p.y, p.z, box.min.x, box.max.x, box.min.y, box.max.y, box.min.z, box.max.z);
  };
}

}  // namespace nesy::exec
