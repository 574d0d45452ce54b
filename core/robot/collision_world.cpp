#include "robot/collision_world.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "robot/pose_conversion.h"
#include "world/seeded_random.h"
#include "world/table_box.h"

namespace nesy::robot {

struct CollisionWorld::Body {
  std::string name;
  int arm = -1;  // -1: an obstacle
  ArmPart part = ArmPart::Base;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // the shape in its part's frame
  double extent = 0;                                        // how far the shape reaches from its part's frame origin
  fcl::CollisionObjectd object;
  fcl::AABBd box;

  Body(std::string n, std::shared_ptr<fcl::CollisionGeometryd> geometry)
      : name(std::move(n)), object(std::move(geometry)) {}

  void place(const Eigen::Isometry3d& part_frame) {
    object.setTransform(part_frame * local);
    object.computeAABB();
    box = object.getAABB();
  }
};

struct CollisionWorld::ArmState {
  ArmModel model;
  UrKinematics kinematics;
  Eigen::Isometry3d mount;
  Joints q{};
  std::vector<std::unique_ptr<Body>> bodies;  // parts Base … Tool
  std::unique_ptr<Body> held;
  std::string held_block;
  Eigen::Isometry3d tcp_to_block = Eigen::Isometry3d::Identity();
  std::array<std::array<bool, kArmParts>, kArmParts> allowed{};  // self pairs that may touch
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();

  ArmState(ArmModel m, const Eigen::Isometry3d& base)
      : model(std::move(m)), kinematics(model.flange_to_tcp, model.dh, model.limits), mount(base) {}
};

namespace {

constexpr int part_index(ArmPart p) {
  return static_cast<int>(p);
}

double half_diagonal(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::Box:
      return 0.5 * s.size.norm();
    case ShapeKind::Cylinder:
      return std::hypot(s.size.x(), s.size.y() / 2);
    case ShapeKind::Sphere:
      return s.size.x();
    case ShapeKind::Mesh: {
      double r = 0;
      if (s.mesh) {
        for (const Eigen::Vector3f& v : s.mesh->vertices) r = std::max(r, v.cast<double>().cwiseProduct(s.size).norm());
      }
      return r;
    }
  }
  return 0;
}

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::Box:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case ShapeKind::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case ShapeKind::Sphere:
      return std::make_shared<fcl::Sphered>(s.size.x());
    case ShapeKind::Mesh: {
      auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<Eigen::Vector3d> points;
      std::vector<fcl::Triangle> triangles;
      if (s.mesh) {
        for (const Eigen::Vector3f& v : s.mesh->vertices) points.push_back(v.cast<double>().cwiseProduct(s.size));
        for (const auto& t : s.mesh->triangles) triangles.emplace_back(t[0], t[1], t[2]);
      }
      bvh->beginModel();
      bvh->addSubModel(points, triangles);
      bvh->endModel();
      return bvh;
    }
  }
  throw std::logic_error("unknown shape kind");
}

std::unique_ptr<CollisionWorld::Body> make_box(std::string name, const Eigen::Vector3d& size,
                                               const Eigen::Isometry3d& pose) {
  auto body = std::make_unique<CollisionWorld::Body>(std::move(name),
                                                     std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()));
  body->extent = 0.5 * size.norm();
  body->place(pose);
  return body;
}

std::string block_body_name(const std::string& block) {
  return fmt::format("block '{}'", block);
}

bool collide(const CollisionWorld::Body& a, const CollisionWorld::Body& b) {
  if (!a.box.overlap(b.box)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a.object, &b.object, request, result);
  return result.isCollision();
}

double distance(const CollisionWorld::Body& a, const CollisionWorld::Body& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&a.object, &b.object, request, result);
  return std::max(0.0, result.min_distance);
}

}  // namespace

CollisionWorld::CollisionWorld(const RobotModel& model, const world::Cell& cell) {
  for (const world::Arm& arm : cell.arms) {
    if (model.arm(arm.id) == nullptr) {
      throw std::invalid_argument(
          fmt::format("the cell has an arm '{}' that the robot model {} does not", arm.id, model.source.string()));
    }
  }
  for (const ArmModel& m : model.arms) {
    Eigen::Isometry3d mount = m.mount;
    for (const world::Arm& arm : cell.arms) {
      if (arm.id == m.name) mount = to_eigen(arm.base);
    }
    auto state = std::make_unique<ArmState>(m, mount);
    build_arm_bodies(*state, m, static_cast<int>(arms_.size()));
    arms_.push_back(std::move(state));
  }
  for (auto& arm : arms_) {
    update_arm(*arm);
    learn_always_colliding_pairs(*arm);
    arm->q = Joints{};
    update_arm(*arm);
  }
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::build_arm_bodies(ArmState& arm, const ArmModel& model, int index) {
  auto add = [&](const PartModel& part, ArmPart which) {
    for (const Shape& s : part.collision) {
      auto body = std::make_unique<Body>(part.link, make_geometry(s));
      body->arm = index;
      body->part = which;
      body->local = s.origin;
      body->extent = s.origin.translation().norm() + half_diagonal(s);
      arm.bodies.push_back(std::move(body));
    }
  };
  add(model.base, ArmPart::Base);
  for (int i = 0; i < 6; ++i) add(model.links[i], static_cast<ArmPart>(i + 1));
  for (const PartModel& part : model.tool) add(part, ArmPart::Tool);
  // Neighbours in the chain touch at their joint; the gripper holds its block.
  for (int p = 0; p + 1 < kArmParts; ++p) arm.allowed[p][p + 1] = arm.allowed[p + 1][p] = true;
  for (int p = 0; p < kArmParts; ++p) arm.allowed[p][p] = true;
}

void CollisionWorld::learn_always_colliding_pairs(ArmState& arm) {
  constexpr int kSamples = 1000;
  std::array<std::array<int, kArmParts>, kArmParts> hits{};
  world::SeededRandom rng(0x5eed);
  for (int s = 0; s < kSamples; ++s) {
    for (std::size_t j = 0; j < kUrJoints; ++j) {
      const double lo = arm.model.limits.lower[j], hi = arm.model.limits.upper[j];
      arm.q[j] = lo + (hi - lo) * rng.real();
    }
    update_arm(arm);
    std::array<std::array<bool, kArmParts>, kArmParts> seen{};
    for (std::size_t i = 0; i < arm.bodies.size(); ++i) {
      for (std::size_t k = i + 1; k < arm.bodies.size(); ++k) {
        const int a = part_index(arm.bodies[i]->part), b = part_index(arm.bodies[k]->part);
        if (arm.allowed[a][b] || seen[a][b]) continue;
        if (collide(*arm.bodies[i], *arm.bodies[k])) seen[a][b] = seen[b][a] = true;
      }
    }
    for (int a = 0; a < kArmParts; ++a)
      for (int b = 0; b < kArmParts; ++b) hits[a][b] += seen[a][b] ? 1 : 0;
  }
  for (int a = 0; a < kArmParts; ++a)
    for (int b = 0; b < kArmParts; ++b)
      if (hits[a][b] == kSamples) arm.allowed[a][b] = true;
}

void CollisionWorld::update_arm(ArmState& arm) {
  const std::array<Eigen::Isometry3d, 7> frames = arm.kinematics.link_frames(arm.q);
  std::array<Eigen::Isometry3d, kArmParts> part_frame;
  part_frame[0] = arm.mount;
  for (int i = 0; i < 6; ++i) {
    part_frame[i + 1] = arm.mount * frames[i] * Eigen::AngleAxisd(arm.q[i], Eigen::Vector3d::UnitZ());
  }
  part_frame[part_index(ArmPart::Tool)] = arm.mount * frames[6];
  arm.tcp = part_frame[part_index(ArmPart::Tool)] * arm.kinematics.tool_offset();
  part_frame[part_index(ArmPart::Held)] = arm.tcp * arm.tcp_to_block;
  for (auto& body : arm.bodies) body->place(part_frame[part_index(body->part)]);
  if (arm.held) arm.held->place(part_frame[part_index(ArmPart::Held)]);
}

int CollisionWorld::arm_index(std::string_view name) const {
  for (std::size_t i = 0; i < arms_.size(); ++i)
    if (arms_[i]->model.name == name) return static_cast<int>(i);
  return -1;
}

const std::string& CollisionWorld::arm_name(int arm) const {
  return arms_.at(arm)->model.name;
}
const UrKinematics& CollisionWorld::kinematics(int arm) const {
  return arms_.at(arm)->kinematics;
}
const Eigen::Isometry3d& CollisionWorld::mount(int arm) const {
  return arms_.at(arm)->mount;
}
const ArmModel& CollisionWorld::arm_model(int arm) const {
  return arms_.at(arm)->model;
}
const Joints& CollisionWorld::joints(int arm) const {
  return arms_.at(arm)->q;
}
Eigen::Isometry3d CollisionWorld::tcp_pose(int arm) const {
  return arms_.at(arm)->tcp;
}
const std::string& CollisionWorld::attached(int arm) const {
  return arms_.at(arm)->held_block;
}
const Eigen::Isometry3d& CollisionWorld::attached_transform(int arm) const {
  return arms_.at(arm)->tcp_to_block;
}

void CollisionWorld::set_joints(int arm, const Joints& q) {
  ArmState& a = *arms_.at(arm);
  a.q = q;
  update_arm(a);
}

void CollisionWorld::add_box(std::string name, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  obstacles_.push_back(make_box(std::move(name), size, pose));
}

void CollisionWorld::set_world(const world::World& w) {
  obstacles_.clear();
  for (auto& arm : arms_) {
    arm->held.reset();
    arm->held_block.clear();
    arm->tcp_to_block = Eigen::Isometry3d::Identity();
  }
  const world::Cell& cell = w.cell;
  // The table the view and the simulated camera show too (world::table_box). Every arm's
  // mount is passed: one the cell does not place stands where the model puts it.
  std::vector<world::Vec3> mounts;
  for (const auto& arm : arms_) mounts.push_back(to_vec3(arm->mount.translation()));
  const world::TableBox table_box = world::table_box(cell, mounts);
  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translation() = to_eigen(table_box.centre());
  add_box("table", to_eigen(table_box.size()), table);

  // The basket: four walls standing on the table (its floor is the table).
  constexpr double kWall = 0.005;
  const world::Vec3& bs = cell.basket.size;
  const Eigen::Isometry3d centre = to_eigen(world::Pose{cell.basket.pose.position, {}});
  const double wall_z = cell.table_height + bs.z / 2 - cell.basket.pose.position.z;
  auto wall = [&](double x, double y, const Eigen::Vector3d& extent_xyz) {
    Eigen::Isometry3d t = centre;
    t.translate(Eigen::Vector3d(x, y, wall_z));
    add_box("basket", extent_xyz, t);
  };
  wall(+(bs.x - kWall) / 2, 0, {kWall, bs.y, bs.z});
  wall(-(bs.x - kWall) / 2, 0, {kWall, bs.y, bs.z});
  wall(0, +(bs.y - kWall) / 2, {bs.x, kWall, bs.z});
  wall(0, -(bs.y - kWall) / 2, {bs.x, kWall, bs.z});

  // A RealSense D455 body (124 × 29 × 26 mm) where the camera is.
  add_box("camera", {0.124, 0.029, 0.026}, to_eigen(cell.camera.pose));

  for (const world::Block& b : w.blocks) {
    if (b.on.kind == world::Support::Kind::Held) {
      const int arm = arm_index(b.on.id);
      if (arm < 0) continue;  // held by no arm this model has: nowhere to put it
      // Held blocks hang axis-aligned from the tool centre point.
      Eigen::Isometry3d to_block = Eigen::Isometry3d::Identity();
      to_block.linear() = arms_[arm]->tcp.linear().transpose();
      attach(arm, b.id, to_block, b.size);
      continue;
    }
    const std::optional<world::Pose> pose = world::pose_of(w, b.id);
    if (!pose) continue;
    add_box(block_body_name(b.id), Eigen::Vector3d::Constant(b.size - 2 * kBlockContactMargin), to_eigen(*pose));
  }
}

void CollisionWorld::attach(int arm, const std::string& block, const Eigen::Isometry3d& tcp_to_block, double size) {
  ArmState& a = *arms_.at(arm);
  const std::string name = block_body_name(block);
  std::erase_if(obstacles_, [&](const std::unique_ptr<Body>& b) { return b->name == name; });
  const double s = size - 2 * kBlockContactMargin;
  a.held = make_box(name, Eigen::Vector3d::Constant(s), Eigen::Isometry3d::Identity());
  a.held->arm = arm;
  a.held->part = ArmPart::Held;
  a.held_block = block;
  a.tcp_to_block = tcp_to_block;
  update_arm(a);
}

void CollisionWorld::detach(int arm) {
  ArmState& a = *arms_.at(arm);
  if (!a.held) return;
  const Eigen::Isometry3d pose = a.held->object.getTransform();
  const auto& box = static_cast<const fcl::Boxd&>(*a.held->object.collisionGeometry());
  add_box(a.held->name, box.side, pose);
  a.held.reset();
  a.held_block.clear();
  a.tcp_to_block = Eigen::Isometry3d::Identity();
}

bool CollisionWorld::may_touch(const Body& a, const Body& b) const {
  if (a.arm >= 0 && a.arm == b.arm) return arms_[a.arm]->allowed[part_index(a.part)][part_index(b.part)];
  // An arm stands on the table; its base and shoulder cannot leave it.
  auto on_table = [](const Body& arm_body, const Body& other) {
    return arm_body.arm >= 0 && other.arm < 0 && other.name == "table" &&
           (arm_body.part == ArmPart::Base || arm_body.part == ArmPart::Link1);
  };
  return on_table(a, b) || on_table(b, a);
}

std::optional<Contact> CollisionWorld::arm_collision(int arm) const {
  const ArmState& a = *arms_.at(arm);
  std::vector<const Body*> mine;
  mine.reserve(a.bodies.size() + 1);
  for (const auto& b : a.bodies) mine.push_back(b.get());
  if (a.held) mine.push_back(a.held.get());

  auto check = [&](const Body& x, const Body& y) -> std::optional<Contact> {
    if (may_touch(x, y) || !collide(x, y)) return std::nullopt;
    return Contact{x.name, y.name, x.part == ArmPart::Tool || x.part == ArmPart::Held};
  };
  for (const Body* x : mine) {
    for (const auto& o : obstacles_)
      if (auto c = check(*x, *o)) return c;
  }
  for (std::size_t i = 0; i < arms_.size(); ++i) {
    if (static_cast<int>(i) == arm) continue;
    const ArmState& other = *arms_[i];
    for (const Body* x : mine) {
      for (const auto& o : other.bodies)
        if (auto c = check(*x, *o)) return c;
      if (other.held)
        if (auto c = check(*x, *other.held)) return c;
    }
  }
  for (std::size_t i = 0; i < mine.size(); ++i)
    for (std::size_t k = i + 1; k < mine.size(); ++k)
      if (auto c = check(*mine[i], *mine[k])) return c;
  return std::nullopt;
}

std::optional<Contact> CollisionWorld::arm_collision_at(int arm, const Joints& q) {
  set_joints(arm, q);
  return arm_collision(arm);
}

CollisionWorld::Clearance CollisionWorld::clearance(int arm) const {
  const ArmState& a = *arms_.at(arm);
  Clearance best{std::numeric_limits<double>::infinity(), {}};
  auto consider = [&](const Body& x, const Body& y) {
    if (may_touch(x, y)) return;
    const double d = distance(x, y);
    if (d < best.distance) best = Clearance{d, Contact{x.name, y.name}};
  };
  std::vector<const Body*> mine;
  for (const auto& b : a.bodies) mine.push_back(b.get());
  if (a.held) mine.push_back(a.held.get());
  for (const Body* x : mine) {
    for (const auto& o : obstacles_) consider(*x, *o);
    for (std::size_t i = 0; i < arms_.size(); ++i) {
      if (static_cast<int>(i) == arm) continue;
      for (const auto& o : arms_[i]->bodies) consider(*x, *o);
      if (arms_[i]->held) consider(*x, *arms_[i]->held);
    }
  }
  return best;
}

Joints CollisionWorld::sweep_radii(int arm) const {
  const ArmState& a = *arms_.at(arm);
  const UrDh& dh = a.model.dh;
  // Distances between consecutive part frame origins: L1→L2 … L6→flange, flange→TCP.
  const std::array<double, 7> segment{
      dh.d1, std::abs(dh.a2), std::abs(dh.a3), dh.d4, dh.d5, dh.d6, a.kinematics.tool_offset().translation().norm()};
  // Chain length from the origin of link frame L_{j+1} (on joint j's axis) to a part's frame origin.
  auto chain = [&](std::size_t joint, ArmPart part) {
    const int p = part_index(part);
    double length = 0;
    const int last = p == part_index(ArmPart::Held) ? 7 : p == part_index(ArmPart::Tool) ? 6 : p - 1;
    for (int k = static_cast<int>(joint); k < last; ++k) length += segment[k];
    return length;
  };
  Joints radii{};
  for (std::size_t j = 0; j < kUrJoints; ++j) {
    for (const auto& b : a.bodies) {
      if (part_index(b->part) < static_cast<int>(j) + 1) continue;  // not moved by joint j
      radii[j] = std::max(radii[j], chain(j, b->part) + b->extent);
    }
    if (a.held) {
      radii[j] = std::max(radii[j], chain(j, ArmPart::Held) + a.tcp_to_block.translation().norm() + a.held->extent);
    }
  }
  return radii;
}

std::vector<std::pair<std::string, std::string>> CollisionWorld::allowed_pairs(int arm) const {
  const ArmState& a = *arms_.at(arm);
  std::vector<std::pair<std::string, std::string>> out;
  auto name_of = [&](int part) -> std::string {
    if (part == part_index(ArmPart::Held)) return "held block";
    for (const auto& b : a.bodies)
      if (part_index(b->part) == part) return b->name;
    return fmt::format("part {}", part);
  };
  for (int p = 0; p < kArmParts; ++p)
    for (int q = p + 1; q < kArmParts; ++q)
      if (a.allowed[p][q]) out.emplace_back(name_of(p), name_of(q));
  out.emplace_back(name_of(0), "table");
  out.emplace_back(name_of(1), "table");
  return out;
}

}  // namespace nesy::robot
