#include "script/symbolic_backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/object_label.h"

namespace nesy::script {

namespace {

std::string where(const world::Pose& p) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", p.position.x, p.position.y, p.position.z);
}

std::string describe_support(const world::Support& s) {
  if (s.kind == world::Support::Kind::Held) return fmt::format("the {} gripper", s.id.empty() ? "robot's" : s.id);
  return fmt::format("'{}'", s.id);
}

}  // namespace

SymbolicBackend::SymbolicBackend(world::World world, TrackerTolerances tolerances)
    : world_(std::move(world)), tol_(tolerances) {}

std::vector<std::string> SymbolicBackend::arm_ids() const {
  std::vector<std::string> ids;
  for (const world::Arm& a : world_.cell.arms) ids.push_back(a.id);
  if (ids.empty()) ids.emplace_back("arm");  // a cell without arms still has one gripper
  return ids;
}

SymbolicBackend::Column SymbolicBackend::column_at(const world::Pose& pose) const {
  Column best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const std::string& id : world_.cell.table_objects()) {
    const world::Pose* place = world_.cell.place_pose(id);
    if (place == nullptr) continue;
    const double d = std::hypot(pose.position.x - place->position.x, pose.position.y - place->position.y);
    if (d < best.distance) best = Column{id, place, d};
  }
  if (best.place == nullptr) throw PrimitiveError("the cell has no table sections");
  // A block fits anywhere on the basket's floor, not only at its centre.
  const world::Basket& basket = world_.cell.basket;
  const double tolerance =
      best.table_object == basket.id
          ? std::max(tol_.horizontal, (std::min(basket.size.x, basket.size.y) - world::kBlockSize) / 2)
          : tol_.horizontal;
  if (best.distance > tolerance) best.place = nullptr;
  return best;
}

double SymbolicBackend::resting_height(const std::string& table_object) const {
  const world::Pose* place = world_.cell.place_pose(table_object);
  // The floor (a 5 cm block's centre is half a block up), then the blocks already there.
  return place->position.z - world::kBlockSize / 2 + world_.stack_height(table_object);
}

Detection SymbolicBackend::detect_object(const std::string& label) {
  const world::LabelMatch m = world::resolve_label(world_, label);
  if (!m.block) throw PrimitiveError(fmt::format("detect_object: {}", m.error));
  const world::Block* b = world_.block(*m.block);
  if (b->on.kind == world::Support::Kind::Held) {
    throw PrimitiveError(fmt::format("detect_object: '{}' is in {}, not on the table", label, describe_support(b->on)));
  }
  Detection d;
  d.label = label;
  d.object = b->id;
  d.pose = world::pose_of(world_, b->id).value_or(world::Pose{});
  return d;
}

world::Pose SymbolicBackend::get_grasp_pose(const std::string& label, const Detection& bbox) {
  const world::LabelMatch m = world::resolve_label(world_, label);
  if (!m.block) throw PrimitiveError(fmt::format("get_grasp_pose: {}", m.error));
  if (*m.block != bbox.object) {
    throw PrimitiveError(
        fmt::format("get_grasp_pose: '{}' is not inside the bounding box, which holds '{}' (detected as "
                    "'{}')",
                    label, bbox.object, bbox.label));
  }
  // The grasp is where the block was seen (a stale box gives a stale pose, as on the
  // real cell), with the gripper pointing down as over the sections.
  world::Pose grasp = bbox.pose;
  const world::Pose* any =
      world_.cell.place_pose(world_.cell.sections.empty() ? world_.cell.basket.id : world_.cell.sections.front().id);
  if (any != nullptr) grasp.orientation = any->orientation;
  return grasp;
}

void SymbolicBackend::pick_up_object(const world::Pose& pose, const std::string& requested_arm) {
  std::string arm = requested_arm;
  if (arm.empty()) {
    for (const std::string& id : arm_ids()) {
      if (world_.held_by(id) == nullptr) {
        arm = id;
        break;
      }
    }
    if (arm.empty()) throw PrimitiveError("pick_up_object: every arm already holds a block");
  } else if (const world::Block* held = world_.held_by(arm)) {
    throw PrimitiveError(fmt::format("pick_up_object: the {} arm already holds '{}'", arm, held->id));
  }
  const Column c = column_at(pose);
  if (c.place == nullptr) {
    throw PrimitiveError(
        fmt::format("pick_up_object: there is no block at {}: it is over no table section (nearest: "
                    "{}, {:.3f} m away)",
                    where(pose), c.table_object, c.distance));
  }
  const std::vector<std::string> tower = world_.tower(c.table_object);
  for (std::size_t i = 0; i < tower.size(); ++i) {
    const auto centre = world::pose_of(world_, tower[i]);
    if (!centre || std::fabs(centre->position.z - pose.position.z) > tol_.grasp_vertical) continue;
    if (i + 1 < tower.size()) {
      throw PrimitiveError(fmt::format("pick_up_object: cannot grasp '{}' on {}: '{}' stands on it", tower[i],
                                       c.table_object, tower[i + 1]));
    }
    world::Block* b = world_.block(tower[i]);
    log_.push_back(fmt::format("pick_up_object: {} arm took '{}' from {}", arm, b->id, describe_support(b->on)));
    b->on = world::Support::held(arm);
    return;
  }
  if (tower.empty()) {
    throw PrimitiveError(
        fmt::format("pick_up_object: there is no block at {}: {} is empty", where(pose), c.table_object));
  }
  throw PrimitiveError(
      fmt::format("pick_up_object: there is no block at {}: the stack on {} has {} block{}, its top "
                  "block '{}' is centred at z = {:.3f}",
                  where(pose), c.table_object, tower.size(), tower.size() == 1 ? "" : "s", tower.back(),
                  world::pose_of(world_, tower.back())->position.z));
}

void SymbolicBackend::place_object(const world::Pose& pose, const std::string& requested_arm) {
  std::string arm = requested_arm;
  if (arm.empty()) {
    std::vector<std::string> holding;
    for (const std::string& id : arm_ids()) {
      if (world_.held_by(id) != nullptr) holding.push_back(id);
    }
    if (holding.empty()) throw PrimitiveError("place_object: no arm holds a block");
    if (holding.size() > 1) {
      throw PrimitiveError("place_object: both arms hold a block; say which one places with arm='left' or arm='right'");
    }
    arm = holding.front();
  }
  const world::Block* held = world_.held_by(arm);
  if (held == nullptr) throw PrimitiveError(fmt::format("place_object: the {} arm holds no block", arm));
  const Column c = column_at(pose);
  if (c.place == nullptr) {
    throw PrimitiveError(
        fmt::format("place_object: {} is over no table section or the basket (nearest: {}, {:.3f} m "
                    "away)",
                    where(pose), c.table_object, c.distance));
  }
  const std::vector<std::string> tower = world_.tower(c.table_object);
  const double rest = resting_height(c.table_object) + held->size / 2;  // the held block's centre once down
  const double dz = pose.position.z - rest;
  if (dz < -tol_.below_top) {
    throw PrimitiveError(fmt::format("place_object: the pose is {:.3f} m too low for {}: '{}' would be pushed into {}",
                                     -dz, c.table_object, held->id,
                                     tower.empty() ? "the table" : fmt::format("'{}'", tower.back())));
  }
  if (dz > tol_.max_drop) {
    throw PrimitiveError(
        fmt::format("place_object: the pose is {:.3f} m above where '{}' would rest on {}; it would be "
                    "dropped",
                    dz, held->id, c.table_object));
  }
  world::Block* b = world_.block(held->id);
  b->on = tower.empty() ? world::Support::table(c.table_object) : world::Support::block(tower.back());
  log_.push_back(fmt::format("place_object: {} arm put '{}' on {}", arm, b->id, describe_support(b->on)));
}

}  // namespace nesy::script
