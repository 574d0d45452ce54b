#include "widgets/views/scene_geometry.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "perception/sim_camera.h"
#include "robot/pose_conversion.h"
#include "world/table_box.h"

namespace nesy::widgets {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr int kCylinderSegments = 24;
constexpr double kMaxEdge = 0.08;  // metres: longer robot faces are split (see split())
constexpr double kLegSide = 0.05;
constexpr double kMarkingHalf = 0.035;  // section outline: a 7 cm square around the 5 cm footprint
constexpr double kBasketWall = 0.008;
constexpr double kCameraBody[3] = {0.124, 0.029, 0.026};  // RealSense D455
constexpr float kAboveTable = 0.0006f;                    // markings lie just above the top

// The palette of the cell's fixed parts: soft, slightly warm, readable on light and dark.
const QRgb kTableTop = qRgb(0xc4, 0xb8, 0xa6);
const QRgb kTableLeg = qRgb(0x75, 0x70, 0x69);
const QRgb kMarking = qRgb(0x7d, 0x72, 0x64);
const QRgb kSectionInk = qRgb(0x5e, 0x55, 0x4a);
const QRgb kBasketColour = qRgb(0xa8, 0x84, 0x5c);
const QRgb kBasketFloor = qRgb(0x8f, 0x72, 0x52);
const QRgb kCameraColour = qRgb(0x3c, 0x40, 0x46);

QRgb toRgb(const std::array<float, 4>& rgba) {
  auto c = [](float v) { return std::clamp(static_cast<int>(std::lround(v * 255.f)), 0, 255); };
  return qRgb(c(rgba[0]), c(rgba[1]), c(rgba[2]));
}

// Text reads for an operator standing at -x looking along +x: right is -y, up the page is +x.
const Vector3d kReadRight(0, -1, 0);
const Vector3d kReadUp(1, 0, 0);

}  // namespace

namespace scene_detail {

// A face in its part's frame (or the world's, for the cell).
struct LocalFace {
  std::array<Eigen::Vector3f, 4> v;
  Eigen::Vector3f n;
  QRgb colour;
  std::uint8_t count;
  bool outline;
};

}  // namespace scene_detail

struct SceneGeometry::Part {
  SceneOwner owner;
  int frame = 0;  // chain_frames index: 0 base, 1..6 links, 7 flange
  std::vector<scene_detail::LocalFace> faces;
};

namespace {

using scene_detail::LocalFace;
using Faces = std::vector<LocalFace>;

// Tessellation into a part's (or the world's) frame.
namespace tessellate {

template <typename Face>
void quad(std::vector<Face>& out, const Eigen::Isometry3d& t, const Vector3d& a, const Vector3d& b, const Vector3d& c,
          const Vector3d& d, QRgb colour, bool outline) {
  Face f{};
  f.v = {(t * a).cast<float>(), (t * b).cast<float>(), (t * c).cast<float>(), (t * d).cast<float>()};
  f.n = (t.linear() * (b - a).cross(d - a)).normalized().cast<float>();
  f.colour = colour;
  f.count = 4;
  f.outline = outline;
  out.push_back(f);
}

template <typename Face>
void triangle(std::vector<Face>& out, const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& n,
              QRgb colour) {
  Face f{};
  f.v = {a, b, c, c};
  f.n = n;
  f.colour = colour;
  f.count = 3;
  f.outline = false;
  out.push_back(f);
}

// The triangle, halved across its longest edge until no edge is longer than kMaxEdge: the
// painter's algorithm sorts faces by their centre, and a long sliver of a link's tube would
// otherwise sort in front of the joint housing it passes into.
template <typename Face>
void split(std::vector<Face>& out, const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& n,
           QRgb colour, int depth = 0) {
  const float ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  const float longest = std::max({ab, bc, ca});
  constexpr float kMax2 = static_cast<float>(kMaxEdge * kMaxEdge);
  if (longest <= kMax2 || depth >= 8) {
    triangle(out, a, b, c, n, colour);
    return;
  }
  if (longest == ab) {
    const Vector3f m = (a + b) / 2;
    split(out, a, m, c, n, colour, depth + 1);
    split(out, m, b, c, n, colour, depth + 1);
  } else if (longest == bc) {
    const Vector3f m = (b + c) / 2;
    split(out, a, b, m, n, colour, depth + 1);
    split(out, a, m, c, n, colour, depth + 1);
  } else {
    const Vector3f m = (c + a) / 2;
    split(out, a, b, m, n, colour, depth + 1);
    split(out, m, b, c, n, colour, depth + 1);
  }
}

// A box of full extents `size` centred at t.
template <typename Face>
void box(std::vector<Face>& out, const Eigen::Isometry3d& t, const Vector3d& size, QRgb colour, bool outline) {
  const Vector3d h = size / 2;
  auto p = [&](int sx, int sy, int sz) { return Vector3d(sx * h.x(), sy * h.y(), sz * h.z()); };
  quad(out, t, p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1), colour, outline);      // +z
  quad(out, t, p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), p(-1, -1, -1), colour, outline);  // -z
  quad(out, t, p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1), colour, outline);      // +x
  quad(out, t, p(-1, 1, -1), p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), colour, outline);  // -x
  quad(out, t, p(1, 1, -1), p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1), colour, outline);      // +y
  quad(out, t, p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1), colour, outline);  // -y
}

// A cylinder along z, centred at t.
template <typename Face>
void cylinder(std::vector<Face>& out, const Eigen::Isometry3d& t, double radius, double length, QRgb colour) {
  const double h = length / 2;
  for (int i = 0; i < kCylinderSegments; ++i) {
    const double a0 = 2 * M_PI * i / kCylinderSegments, a1 = 2 * M_PI * (i + 1) / kCylinderSegments;
    const Vector3d p0(radius * std::cos(a0), radius * std::sin(a0), 0),
        p1(radius * std::cos(a1), radius * std::sin(a1), 0);
    const Vector3d up(0, 0, h);
    // Long sides in short bands, so that each one sorts by depth near where it is.
    const int bands = std::max(1, static_cast<int>(std::ceil(length / kMaxEdge)));
    for (int k = 0; k < bands; ++k) {
      const Vector3d z0(0, 0, -h + length * k / bands), z1(0, 0, -h + length * (k + 1) / bands);
      quad(out, t, p0 + z0, p1 + z0, p1 + z1, p0 + z1, colour, false);
    }
    const Vector3f top = (t * up).cast<float>(), bottom = (t * -up).cast<float>();
    const Vector3f nz = (t.linear() * Vector3d::UnitZ()).cast<float>();
    triangle(out, top, (t * (p0 + up)).cast<float>(), (t * (p1 + up)).cast<float>(), nz, colour);
    triangle(out, bottom, (t * (p1 - up)).cast<float>(), (t * (p0 - up)).cast<float>(), -nz, colour);
  }
}

template <typename Face>
void sphere(std::vector<Face>& out, const Eigen::Isometry3d& t, double radius, QRgb colour) {
  constexpr int kRings = 8, kSegments = 16;
  auto at = [&](int ring, int seg) {
    const double theta = M_PI * ring / kRings, phi = 2 * M_PI * seg / kSegments;
    return Vector3d(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                    radius * std::cos(theta));
  };
  for (int r = 0; r < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      const Vector3d a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
      if (r == 0)
        triangle(out, (t * a).cast<float>(), (t * b).cast<float>(), (t * c).cast<float>(),
                 (t.linear() * (a + b + c).normalized()).cast<float>(), colour);
      else if (r == kRings - 1)
        triangle(out, (t * a).cast<float>(), (t * b).cast<float>(), (t * d).cast<float>(),
                 (t.linear() * (a + b + d).normalized()).cast<float>(), colour);
      else
        quad(out, t, a, b, c, d, colour, false);
    }
  }
}

// A mesh, scaled then placed at t. Each triangle is wound so that its geometric normal agrees
// with the mesh's vertex normals (the renderer culls by screen winding), and is shaded with
// their average: still one colour per face, but curved housings read as curved.
template <typename Face>
void mesh(std::vector<Face>& out, const Eigen::Isometry3d& t, const Vector3d& scale, const robot::Mesh& m,
          QRgb colour) {
  const Eigen::Affine3f placed = (t * Eigen::Scaling(scale)).cast<float>();
  const Eigen::Matrix3f normalMatrix = (t.linear() * scale.cwiseInverse().asDiagonal()).cast<float>();
  const bool haveNormals = m.normals.size() == m.vertices.size();
  for (const auto& tri : m.triangles) {
    if (tri[0] >= m.vertices.size() || tri[1] >= m.vertices.size() || tri[2] >= m.vertices.size()) continue;
    Vector3f a = placed * m.vertices[tri[0]], b = placed * m.vertices[tri[1]], c = placed * m.vertices[tri[2]];
    const Vector3f g = (b - a).cross(c - a);
    if (g.squaredNorm() < 1e-14f) continue;  // degenerate
    Vector3f n = g.normalized();
    if (haveNormals) {
      const Vector3f avg = normalMatrix * (m.normals[tri[0]] + m.normals[tri[1]] + m.normals[tri[2]]);
      if (avg.squaredNorm() > 1e-12f) {
        if (avg.dot(g) < 0) {
          std::swap(b, c);
          n = -n;
        }
        n = avg.normalized();
      }
    }
    split(out, a, b, c, n, colour);
  }
}

}  // namespace tessellate

}  // namespace

std::size_t SceneFrame::facesOf(SceneOwner::Kind kind, int arm) const {
  return static_cast<std::size_t>(std::count_if(faces.begin(), faces.end(), [&](const SceneFace& f) {
    const SceneOwner& o = owners[f.owner];
    return o.kind == kind && (arm < 0 || o.arm == arm);
  }));
}

int SceneFrame::ownerIndex(const std::string& name) const {
  for (std::size_t i = 0; i < owners.size(); ++i)
    if (owners[i].name == name) return static_cast<int>(i);
  return -1;
}

QColor blockColour(const std::string& word) {
  const cv::Scalar bgr = perception::render_colour(word);
  return QColor(static_cast<int>(bgr[2]), static_cast<int>(bgr[1]), static_cast<int>(bgr[0]));
}

SceneGeometry::SceneGeometry() {
  setCell(world::default_cell());
}

SceneGeometry::~SceneGeometry() = default;

void SceneGeometry::setRobotModel(std::shared_ptr<const robot::RobotModel> model) {
  model_ = std::move(model);
  buildArmParts();
  buildCellFaces();  // the table spans the arm bases
}

void SceneGeometry::setCell(const world::Cell& cell) {
  cell_ = cell;
  buildArmParts();
  buildCellFaces();
}

int SceneGeometry::armCount() const {
  return model_ ? static_cast<int>(model_->arms.size()) : 0;
}

int SceneGeometry::armIndex(const std::string& name) const {
  for (int i = 0; i < armCount(); ++i)
    if (model_->arms[i].name == name) return i;
  return -1;
}

std::string SceneGeometry::armName(int arm) const {
  return model_->arms.at(arm).name;
}

Eigen::Isometry3d SceneGeometry::tcpPose(int arm, const robot::Joints& q) const {
  const robot::ArmModel& m = model_->arms.at(arm);
  return mounts_.at(arm) * m.chain_frames(q)[7] * m.flange_to_tcp;
}

robot::Joints SceneGeometry::restJoints(int arm) const {
  // The same posture robot::CellMotionPlanner parks an arm in, without its collision check.
  const robot::ArmModel& m = model_->arms.at(arm);
  const robot::Joints ready{0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
  Vector3d centre = Vector3d::Zero();
  for (const Eigen::Isometry3d& mt : mounts_) centre += mt.translation();
  centre /= std::max<std::size_t>(1, mounts_.size());
  Vector3d outward = mounts_[arm].translation() - centre;
  outward.z() = 0;
  outward = outward.norm() > 1e-9 ? outward.normalized() : Vector3d::UnitY();
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  // A section's pose is the tool pointing down onto it.
  if (!cell_.sections.empty()) tcp = robot::to_eigen(cell_.sections.front().pose);
  tcp.translation() = mounts_[arm].translation() + 0.25 * outward + Vector3d(0, 0, 0.45);
  const robot::UrKinematics kin(m.flange_to_tcp, m.dh, m.limits);
  return kin.nearest_inverse(mounts_[arm].inverse() * tcp, ready).value_or(ready);
}

void SceneGeometry::buildArmParts() {
  arms_.clear();
  mounts_.clear();
  if (!model_) return;
  for (const robot::ArmModel& m : model_->arms) {
    Eigen::Isometry3d mount = m.mount;
    if (const world::Arm* a = cell_.arm(m.name)) mount = robot::to_eigen(a->base);
    mounts_.push_back(mount);
    std::vector<Part> parts;
    const int arm = static_cast<int>(arms_.size());
    auto add = [&](const robot::PartModel& pm, SceneOwner::Kind kind, int frame, int link) {
      Part part;
      part.owner = SceneOwner{kind, arm, link, pm.link};
      part.frame = frame;
      for (const robot::Shape& s : pm.visual) {
        const QRgb colour = toRgb(s.rgba);
        switch (s.kind) {
          case robot::ShapeKind::Box:
            tessellate::box(part.faces, s.origin, s.size, colour, false);
            break;
          case robot::ShapeKind::Cylinder:
            tessellate::cylinder(part.faces, s.origin, s.size.x(), s.size.y(), colour);
            break;
          case robot::ShapeKind::Sphere:
            tessellate::sphere(part.faces, s.origin, s.size.x(), colour);
            break;
          case robot::ShapeKind::Mesh:
            if (s.mesh) tessellate::mesh(part.faces, s.origin, s.size, *s.mesh, colour);
            break;
        }
      }
      if (!part.faces.empty()) parts.push_back(std::move(part));
    };
    add(m.base, SceneOwner::Kind::ArmBase, 0, -1);
    for (int i = 0; i < 6; ++i) add(m.links[i], SceneOwner::Kind::ArmLink, i + 1, i);
    for (const robot::PartModel& pm : m.tool) add(pm, SceneOwner::Kind::Tool, 7, -1);
    arms_.push_back(std::move(parts));
  }
}

Eigen::Vector3d SceneGeometry::cellCentre() const {
  return tableBox_.center();
}

double SceneGeometry::cellRadius() const {
  // Half the table's diagonal plus an arm's reach above it.
  return tableBox_.sizes().head<2>().norm() / 2 + 0.2;
}

void SceneGeometry::buildCellFaces() {
  SceneFrame& f = cellFrame_;
  f = SceneFrame{};
  auto owner = [&](SceneOwner::Kind kind, const std::string& name) {
    f.owners.push_back(SceneOwner{kind, -1, -1, name});
    return static_cast<std::uint16_t>(f.owners.size() - 1);
  };
  auto addFaces = [&](const Faces& faces, std::uint16_t who, SceneLayer layer) {
    for (const LocalFace& lf : faces)
      f.faces.push_back(SceneFace{lf.v, lf.n, lf.colour, who, lf.count, layer, lf.outline});
  };

  // The table the collision world checks motion against (world::table_box), with the
  // model's mounts for arms the cell does not place. tableBox_ reaches down to the floor:
  // the home view frames the table with its legs.
  const double top = cell_.table_height;
  std::vector<world::Vec3> mounts;
  for (const Eigen::Isometry3d& m : mounts_) mounts.push_back(robot::to_vec3(m.translation()));
  const world::TableBox extent = world::table_box(cell_, mounts);
  const Eigen::Vector2d size = robot::to_eigen(extent.size()).head<2>();
  const Eigen::Vector2d mid = robot::to_eigen(extent.centre()).head<2>();
  const double thickness = extent.size().z;
  tableBox_ = Eigen::AlignedBox3d(Vector3d(extent.min.x, extent.min.y, 0), robot::to_eigen(extent.max));

  // Floor grid, 25 cm squares fading out around the table.
  {
    constexpr double kStep = 0.25;
    constexpr int kHalf = 12;
    const Vector3f centre(static_cast<float>(mid.x()), static_cast<float>(mid.y()), 0.f);
    for (int i = -kHalf; i <= kHalf; ++i) {
      for (int axis = 0; axis < 2; ++axis) {
        ScenePolyline line;
        for (int j = -kHalf; j <= kHalf; ++j) {
          const double a = i * kStep, b = j * kStep;
          const Vector3d p = axis == 0 ? Vector3d(mid.x() + a, mid.y() + b, 0) : Vector3d(mid.x() + b, mid.y() + a, 0);
          line.points.push_back(p.cast<float>());
        }
        line.colour = QColor(0x80, 0x88, 0x92, i == 0 ? 110 : 70);
        line.width = 1;
        line.layer = SceneLayer::Ground;
        line.fadeRadius = static_cast<float>(kHalf * kStep);
        line.fadeCentre = centre;
        f.lines.push_back(std::move(line));
      }
    }
  }

  // Slab and legs.
  {
    const std::uint16_t table = owner(SceneOwner::Kind::Table, "table");
    Faces slab, legs;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() << mid, top - thickness / 2;
    tessellate::box(slab, t, Vector3d(size.x(), size.y(), thickness), kTableTop, true);
    const double legHeight = top - thickness;
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        Eigen::Isometry3d leg = Eigen::Isometry3d::Identity();
        leg.translation() << mid.x() + sx * (size.x() / 2 - 0.08), mid.y() + sy * (size.y() / 2 - 0.08), legHeight / 2;
        tessellate::box(legs, leg, Vector3d(kLegSide, kLegSide, legHeight), kTableLeg, false);
      }
    }
    addFaces(legs, table, SceneLayer::Ground);
    addFaces(slab, table, SceneLayer::Table);

    // Sections: a square outline each and its name painted on the table in front of it.
    const float z = static_cast<float>(top) + kAboveTable;
    for (const world::TableSection& s : cell_.sections) {
      const Vector3d c(s.pose.position.x, s.pose.position.y, 0);
      ScenePolyline outline;
      for (const auto& [dx, dy] : std::array<std::pair<int, int>, 5>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}}}) {
        outline.points.push_back(
            Vector3f(static_cast<float>(c.x() + dx * kMarkingHalf), static_cast<float>(c.y() + dy * kMarkingHalf), z));
      }
      outline.colour = QColor::fromRgb(kMarking);
      outline.width = 1.5f;
      outline.layer = SceneLayer::TableTop;
      f.lines.push_back(std::move(outline));

      const Vector3d centre = c - kReadUp * (kMarkingHalf + 0.024);
      const double w = 0.07, h = 0.034;
      SceneDecal d;
      auto corner = [&](double sx, double sy) -> Vector3f {
        Vector3d p = centre + kReadRight * (sx * w / 2) + kReadUp * (sy * h / 2);
        p.z() = z;
        return p.cast<float>();
      };
      d.corners = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
      d.normal = Vector3f::UnitZ();
      d.text = QString::fromStdString(s.id);
      d.ink = kSectionInk;
      d.owner = table;
      d.layer = SceneLayer::TableTop;
      f.decals.push_back(std::move(d));
    }
  }

  // The basket: four walls and a floor standing on the table.
  {
    const std::uint16_t who = owner(SceneOwner::Kind::Basket, cell_.basket.id);
    const world::Vec3& bs = cell_.basket.size;
    const Vector3d c(cell_.basket.pose.position.x, cell_.basket.pose.position.y, top);
    Faces walls;
    auto wall = [&](double x, double y, const Vector3d& extent3) {
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = c + Vector3d(x, y, bs.z / 2);
      tessellate::box(walls, t, extent3, kBasketColour, true);
    };
    wall(+(bs.x - kBasketWall) / 2, 0, {kBasketWall, bs.y, bs.z});
    wall(-(bs.x - kBasketWall) / 2, 0, {kBasketWall, bs.y, bs.z});
    wall(0, +(bs.y - kBasketWall) / 2, {bs.x - 2 * kBasketWall, kBasketWall, bs.z});
    wall(0, -(bs.y - kBasketWall) / 2, {bs.x - 2 * kBasketWall, kBasketWall, bs.z});
    addFaces(walls, who, SceneLayer::Above);
    Faces floor;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = c + Vector3d(0, 0, kAboveTable);
    const double hx = bs.x / 2 - kBasketWall, hy = bs.y / 2 - kBasketWall;
    tessellate::quad(floor, t, Vector3d(-hx, -hy, 0), Vector3d(hx, -hy, 0), Vector3d(hx, hy, 0), Vector3d(-hx, hy, 0),
                     kBasketFloor, false);
    addFaces(floor, who, SceneLayer::TableTop);
    f.labels.push_back(SceneLabel{(c + Vector3d(0, 0, bs.z + 0.05)).cast<float>(),
                                  QCoreApplication::translate("nesy::widgets::SceneGeometry", "basket"),
                                  SceneLabel::Kind::Object});
  }

  // The camera body where the cell has it, and its field of view on the table (faint).
  {
    const std::uint16_t who = owner(SceneOwner::Kind::Camera, cell_.camera.id);
    const Eigen::Isometry3d pose = robot::to_eigen(cell_.camera.pose);
    Faces body;
    tessellate::box(body, pose, Vector3d(kCameraBody[0], kCameraBody[1], kCameraBody[2]), kCameraColour, true);
    addFaces(body, who, SceneLayer::Above);
    const world::CameraIntrinsics& k = cell_.camera.intrinsics;
    std::vector<Vector3f> footprint;
    const Vector3d eye = pose.translation();
    for (const auto& [u, v] : std::array<std::pair<double, double>, 4>{
             {{0.0, 0.0}, {double(k.width), 0.0}, {double(k.width), double(k.height)}, {0.0, double(k.height)}}}) {
      const Vector3d ray = pose.linear() * Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      if (ray.z() > -1e-6) continue;  // not looking down at the table
      const double s = (top - eye.z()) / ray.z();
      const Vector3d hit = eye + s * ray;
      footprint.push_back(
          Vector3f(static_cast<float>(hit.x()), static_cast<float>(hit.y()), static_cast<float>(top) + kAboveTable));
      ScenePolyline edge;
      edge.points = {eye.cast<float>(), footprint.back()};
      edge.colour = QColor(0x6f, 0x9c, 0xc8, 40);
      edge.width = 1;
      edge.dashed = true;
      edge.layer = SceneLayer::Overlay;
      f.lines.push_back(std::move(edge));
    }
    if (footprint.size() == 4) {
      ScenePolyline rect;
      rect.points = footprint;
      rect.points.push_back(footprint.front());
      rect.colour = QColor(0x6f, 0x9c, 0xc8, 110);
      rect.width = 1;
      rect.dashed = true;
      rect.layer = SceneLayer::TableTop;
      f.lines.push_back(std::move(rect));
    }
    f.labels.push_back(SceneLabel{(eye + Vector3d(0, 0, 0.04)).cast<float>(),
                                  QCoreApplication::translate("nesy::widgets::SceneGeometry", "camera"),
                                  SceneLabel::Kind::Object});
  }
}

std::vector<PlacedBlock> SceneGeometry::placeBlocks(const world::World& world,
                                                    const std::vector<robot::Joints>& joints) const {
  std::vector<PlacedBlock> out;
  for (const world::Block& b : world.blocks) {
    PlacedBlock placed{&b, Eigen::Isometry3d::Identity()};
    if (b.on.kind == world::Support::Kind::Held) {
      // In the gripper, centred at the tool centre point (as the executor grasps it), upright.
      const int arm = armIndex(b.on.id);
      if (arm < 0) continue;
      const robot::Joints q = arm < static_cast<int>(joints.size()) ? joints[arm] : restJoints(arm);
      placed.pose.translation() = tcpPose(arm, q).translation();
    } else if (const auto pose = world::pose_of(world, b.id)) {
      placed.pose = robot::to_eigen(*pose);
    } else {
      continue;  // an inconsistent world: nothing sensible to draw
    }
    out.push_back(placed);
  }
  return out;
}

SceneFrame SceneGeometry::build(const std::vector<robot::Joints>& joints, const std::vector<PlacedBlock>& blocks,
                                std::vector<ScenePolyline> overlays) const {
  SceneFrame f = cellFrame_;
  std::size_t total = f.faces.size() + 6 * blocks.size();
  for (const auto& parts : arms_)
    for (const Part& p : parts) total += p.faces.size();
  f.faces.reserve(total);

  for (int arm = 0; arm < static_cast<int>(arms_.size()); ++arm) {
    const robot::ArmModel& m = model_->arms[arm];
    const robot::Joints q = arm < static_cast<int>(joints.size()) ? joints[arm] : restJoints(arm);
    const std::array<Eigen::Isometry3d, 8> chain = m.chain_frames(q);
    std::array<Eigen::Affine3f, 8> world;
    for (int i = 0; i < 8; ++i) world[i] = (mounts_[arm] * chain[i]).cast<float>();
    for (const Part& part : arms_[arm]) {
      f.owners.push_back(part.owner);
      const auto who = static_cast<std::uint16_t>(f.owners.size() - 1);
      const Eigen::Affine3f& t = world[part.frame];
      const Eigen::Matrix3f r = t.linear();
      for (const LocalFace& lf : part.faces) {
        SceneFace face{{t * lf.v[0], t * lf.v[1], t * lf.v[2], t * lf.v[3]},
                       r * lf.n,
                       lf.colour,
                       who,
                       lf.count,
                       SceneLayer::Above,
                       lf.outline};
        f.faces.push_back(face);
      }
    }
    f.tcp.push_back(mounts_[arm] * chain[7] * m.flange_to_tcp);
    const QString name = QString::fromStdString(m.name);
    const QString label = m.name == "left" ? QCoreApplication::translate("nesy::widgets::SceneGeometry", "left arm")
                          : m.name == "right"
                              ? QCoreApplication::translate("nesy::widgets::SceneGeometry", "right arm")
                              : QCoreApplication::translate("nesy::widgets::SceneGeometry", "%1 arm").arg(name);
    f.labels.push_back(SceneLabel{(mounts_[arm] * Vector3d(0, 0, 0.005)).cast<float>(), label, SceneLabel::Kind::Arm});
  }

  for (const PlacedBlock& pb : blocks) {
    const world::Block& b = *pb.block;
    f.owners.push_back(SceneOwner{SceneOwner::Kind::Block, -1, -1, b.id});
    const auto who = static_cast<std::uint16_t>(f.owners.size() - 1);
    const QColor colour = blockColour(b.colour);
    Faces cube;
    tessellate::box(cube, pb.pose, Vector3d::Constant(b.size), colour.rgb(), true);
    for (const LocalFace& lf : cube)
      f.faces.push_back(SceneFace{lf.v, lf.n, lf.colour, who, lf.count, SceneLayer::Above, lf.outline});
    // Its letter (or, for a plain colour block, its name) on the top face.
    SceneDecal d;
    const double h = b.size / 2, inset = b.letter.empty() ? 0.92 : 0.8;
    auto corner = [&](double sx, double sy) -> Vector3f {
      return (pb.pose * ((kReadRight * sx + kReadUp * sy) * h * inset + Vector3d(0, 0, h + 1e-4))).cast<float>();
    };
    d.corners = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
    d.normal = (pb.pose.linear() * Vector3d::UnitZ()).cast<float>();
    d.text = QString::fromStdString(b.letter.empty() ? b.id : b.letter);
    d.ink = colour.lightnessF() > 0.6 ? qRgb(0x20, 0x20, 0x22) : qRgb(0xf4, 0xf4, 0xf2);
    d.owner = who;
    d.layer = SceneLayer::Above;
    d.bold = !b.letter.empty();
    f.decals.push_back(std::move(d));
  }

  for (ScenePolyline& line : overlays) f.lines.push_back(std::move(line));
  return f;
}

}  // namespace nesy::widgets
