// nesyplan-robot-generator OUT_DIR: writes the robot model of resources/robot: the two-UR5e
// URDF (dual_ur5e.urdf) and the OBJ meshes of its links (meshes/*.obj). The committed files
// are this program's output (tst_robot_model checks byte for byte); change the numbers here
// and regenerate, never edit the output:
//
//   ninja -C build/<dir> nesyplan-robot-generator
//   build/<dir>/tools/nesyplan-robot-generator resources/robot
//
// Kinematics: UR's DH table (robot/ur_kinematics.h kUr5eDh), written as URDF joint origins in
// UR's base frame (docs/robot.md). Mounts: world::default_cell(). Geometry: the UR5e's
// real link sizes, rounded up; every visual mesh lies inside its collision primitive.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "robot/ur_kinematics.h"
#include "world/cell.h"

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;
using nesy::robot::kUr5eDh;

constexpr double kPi = std::numbers::pi;
constexpr int kSegments = 24;  // around every cylinder: round enough, a few hundred triangles a link
constexpr int kArcSteps = 2;   // per rounded rim

// ---------------------------------------------------------------------------------------
// Geometry of one link: solids in the link frame. Each solid is one collision primitive and,
// unless collision-only, part of the link's visual mesh.

enum class Kind { Cylinder, Box };
enum Role { kVisual = 1, kCollision = 2, kBoth = 3 };

struct Solid {
  Kind kind = Kind::Cylinder;
  Vector3d xyz = Vector3d::Zero();   // centre
  Vector3d rpy = Vector3d::Zero();   // the cylinder's axis is this frame's z
  double radius = 0;                 // cylinder
  double length = 0;                 // cylinder, along its z
  Vector3d size = Vector3d::Zero();  // box: full extents
  double rounding = 0;               // visual only: radius of the rounded rims
  int role = kBoth;
};

// A cylinder on the axis through `axis_point` pointing along the z of `rpy`, covering that
// axis from `from` to `to` (measured from axis_point).
Solid cylinder(const Vector3d& axis_point, const Vector3d& rpy, double from, double to, double radius, double rounding,
               int role = kBoth) {
  Solid s;
  s.kind = Kind::Cylinder;
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
       Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
          .toRotationMatrix();
  s.xyz = axis_point + r * Vector3d(0, 0, (from + to) / 2);
  s.rpy = rpy;
  s.radius = radius;
  s.length = to - from;
  s.rounding = rounding;
  s.role = role;
  return s;
}

Solid box(const Vector3d& centre, const Vector3d& size) {
  Solid s;
  s.kind = Kind::Box;
  s.xyz = centre;
  s.size = size;
  return s;
}

// Cylinder axis directions as rpy: z stays z; z → x is Ry(π/2); z → -y is Rx(π/2).
const Vector3d kAlongZ(0, 0, 0);
const Vector3d kAlongX(0, kPi / 2, 0);
const Vector3d kAlongMinusY(kPi / 2, 0, 0);

// UR5e sizes (rounded up from the datasheet and drawings): base Ø152, shoulder and elbow
// joints Ø130 / Ø116, wrists Ø90, upper arm tube Ø100, forearm tube Ø80. The upper arm runs
// 0.138 m beside the base axis and the forearm 0.006 m, as on the real arm, so the arm can
// fold; the DH table keeps only the sum of these offsets (d4).
constexpr double kBaseRadius = 0.076;
constexpr double kBaseFlangeHeight = 0.020;  // the wide mounting flange under the joint 1 housing
constexpr double kBaseHeight = 0.096;
constexpr double kShoulderRadius = 0.065;
constexpr double kElbowRadius = 0.058;
constexpr double kWristRadius = 0.045;
constexpr double kUpperTubeRadius = 0.050;
constexpr double kForeTubeRadius = 0.040;
constexpr double kUpperArmOffset = 0.138;
constexpr double kForearmOffset = 0.006;
constexpr double kFlangeRadius = 0.0315;  // ISO 9409-1-50-4-M6 tool flange, Ø63
constexpr double kFlangeThickness = 0.013;

// The gripper (flange frame, z = approach): a palm and three fingers 120° apart, open.
// A 5 cm cube grasped at the TCP clears the fingers by 17 mm at its faces and 7 mm at its
// corners (35 mm from the axis), and the palm by 30 mm; fingertips end 4 mm past the TCP, so
// they never reach the block below in a stack.
constexpr double kPalmRadius = 0.055;
constexpr double kPalmLength = 0.105;
constexpr double kFingerInner = 0.042;  // radius of the fingers' inner faces
constexpr double kFingerThickness = 0.012;
constexpr double kFingerWidth = 0.022;
constexpr double kFingerOvershoot = 0.004;  // below the TCP plane
constexpr double kTcpDistance = 0.160;      // flange → TCP along the approach axis

struct LinkSpec {
  std::string name;  // without the arm prefix
  std::string mesh;  // meshes/<mesh>.obj
  std::string material;
  std::vector<Solid> solids;
};

std::vector<LinkSpec> arm_links() {
  const auto& dh = kUr5eDh;
  std::vector<LinkSpec> links;
  // Base (DH frame 0, z up): mounting flange and the joint 1 housing.
  links.push_back({"base_link",
                   "base",
                   "ur_dark",
                   {cylinder({0, 0, 0}, kAlongZ, 0, kBaseFlangeHeight, kBaseRadius, 0.003),
                    cylinder({0, 0, 0}, kAlongZ, kBaseFlangeHeight, kBaseHeight, kShoulderRadius, 0.008)}});
  // A housing round a joint's own axis looks the same whichever side of the joint turns it,
  // so each one belongs to the outer link: the parts that always sit a few millimetres apart
  // (shoulder housing and upper arm cap, wrist housings and tool) are then chain neighbours,
  // which the collision check lets touch, instead of a permanent near-contact.
  //
  // Shoulder (L1, z up, joint 2 axis = -y at height d1): the joint 2 housing and the upper
  // arm's cap beside it, both round joint 2.
  links.push_back({"shoulder_link",
                   "shoulder",
                   "ur_grey",
                   {cylinder({0, 0, dh.d1}, kAlongMinusY, -0.068, 0.080, kShoulderRadius, 0.012),
                    cylinder({0, 0, dh.d1}, kAlongMinusY, 0.082, 0.194, kShoulderRadius, 0.012)}});
  // Upper arm (L2, z = joint 2 axis, elbow at x = a2): the tube and the elbow housing.
  links.push_back({"upper_arm_link",
                   "upper_arm",
                   "ur_grey",
                   {cylinder({0, 0, kUpperArmOffset}, kAlongX, dh.a2, 0, kUpperTubeRadius, 0),
                    cylinder({dh.a2, 0, 0}, kAlongZ, 0.060, 0.194, kElbowRadius, 0.010)}});
  // Forearm (L3, z = elbow axis, wrist 1 at x = a3): the elbow cap and the tube.
  links.push_back({"forearm_link",
                   "forearm",
                   "ur_grey",
                   {cylinder({0, 0, 0}, kAlongZ, -0.046, 0.058, 0.050, 0.010),
                    cylinder({0, 0, kForearmOffset}, kAlongX, dh.a3, 0, kForeTubeRadius, 0)}});
  // Wrist 1 (L4, z = joint 4 axis): the wrist 1 housing, up to where the wrist 2 housing
  // begins (d4 less its radius).
  links.push_back({"wrist_1_link",
                   "wrist_1",
                   "ur_grey",
                   {cylinder({0, 0, 0}, kAlongZ, -0.046, dh.d4 - kWristRadius - 0.002, kWristRadius, 0.009)}});
  // Wrist 2 (L5, z = joint 5 axis): the wrist 2 housing, up to the wrist 3 housing.
  links.push_back({"wrist_2_link",
                   "wrist_2",
                   "ur_grey",
                   {cylinder({0, 0, 0}, kAlongZ, -0.046, dh.d5 - kWristRadius - 0.002, kWristRadius, 0.009)}});
  // Wrist 3 (L6, z = joint 6 axis): the wrist 3 housing and the tool flange, its face at d6.
  links.push_back({"wrist_3_link",
                   "wrist_3",
                   "ur_grey",
                   {cylinder({0, 0, 0}, kAlongZ, -0.046, dh.d6 - kFlangeThickness, kWristRadius, 0.009),
                    cylinder({0, 0, 0}, kAlongZ, dh.d6 - kFlangeThickness, dh.d6, kFlangeRadius, 0.002)}});
  return links;
}

LinkSpec palm_link() {
  return {"gripper_palm",
          "gripper_palm",
          "gripper_dark",
          {cylinder({0, 0, 0}, kAlongZ, 0, 0.012, 0.040, 0.002, kVisual),
           cylinder({0, 0, 0}, kAlongZ, 0.012, kPalmLength, kPalmRadius, 0.010, kVisual),
           cylinder({0, 0, 0}, kAlongZ, 0, kPalmLength, kPalmRadius, 0, kCollision)}};
}

// One finger in its own frame (the flange frame turned about z): a bar along the approach
// axis from the palm to just past the TCP, its inner face kFingerInner from the axis.
LinkSpec finger_link(int k) {
  const double bottom = kTcpDistance + kFingerOvershoot;
  return {"gripper_finger_" + std::to_string(k),
          "gripper_finger",
          "gripper_grey",
          {box({kFingerInner + kFingerThickness / 2, 0, (kPalmLength + bottom) / 2},
               {kFingerThickness, kFingerWidth, bottom - kPalmLength})}};
}

// ---------------------------------------------------------------------------------------
// Meshes

struct MeshData {
  std::vector<Vector3d> v, n;
  std::vector<std::array<int, 3>> f;
};

Eigen::Isometry3d frame_of(const Solid& s) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = s.xyz;
  t.linear() = (Eigen::AngleAxisd(s.rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(s.rpy.y(), Vector3d::UnitY()) *
                Eigen::AngleAxisd(s.rpy.x(), Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

struct ProfilePoint {
  double r, z, nr, nz;  // radius, height, and the outward normal in the (r, z) plane
};

// Revolves a smooth profile (bottom centre to top centre) about z: normals follow the profile.
void lathe(const std::vector<ProfilePoint>& profile, const Eigen::Isometry3d& t, MeshData& m) {
  std::vector<std::vector<int>> rings;
  for (const ProfilePoint& p : profile) {
    std::vector<int> ring;
    const int count = p.r == 0 ? 1 : kSegments;  // the axis is one vertex
    for (int j = 0; j < count; ++j) {
      const double phi = 2 * kPi * j / kSegments;
      ring.push_back(static_cast<int>(m.v.size()));
      m.v.push_back(t * Vector3d(p.r * std::cos(phi), p.r * std::sin(phi), p.z));
      m.n.push_back(t.linear() * Vector3d(p.nr * std::cos(phi), p.nr * std::sin(phi), p.nz));
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
    const auto& lo = rings[k];
    const auto& hi = rings[k + 1];
    for (int j = 0; j < kSegments; ++j) {
      const int j1 = (j + 1) % kSegments;
      const int a = lo[j % lo.size()], b = lo[j1 % lo.size()], c = hi[j1 % hi.size()], d = hi[j % hi.size()];
      if (a != b) m.f.push_back({a, b, c});  // counter-clockwise seen from outside
      if (c != d) m.f.push_back({a, c, d});
    }
  }
}

void add_cylinder(const Solid& s, MeshData& m) {
  const double h = s.length / 2, r = s.radius, rho = s.rounding;
  const Eigen::Isometry3d t = frame_of(s);
  if (rho <= 0) {  // sharp rims: three smooth pieces
    lathe({{0, -h, 0, -1}, {r, -h, 0, -1}}, t, m);
    lathe({{r, -h, 1, 0}, {r, h, 1, 0}}, t, m);
    lathe({{r, h, 0, 1}, {0, h, 0, 1}}, t, m);
    return;
  }
  std::vector<ProfilePoint> p{{0, -h, 0, -1}};
  for (int k = 0; k <= kArcSteps; ++k) {  // bottom rim, -90° … 0°
    const double a = -kPi / 2 + kPi / 2 * k / kArcSteps;
    p.push_back({r - rho + rho * std::cos(a), -h + rho + rho * std::sin(a), std::cos(a), std::sin(a)});
  }
  for (int k = 0; k <= kArcSteps; ++k) {  // top rim, 0° … 90°
    const double a = kPi / 2 * k / kArcSteps;
    p.push_back({r - rho + rho * std::cos(a), h - rho + rho * std::sin(a), std::cos(a), std::sin(a)});
  }
  p.push_back({0, h, 0, 1});
  lathe(p, t, m);
}

void add_box(const Solid& s, MeshData& m) {
  const Eigen::Isometry3d t = frame_of(s);
  const Vector3d h = s.size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Vector3d n = Vector3d::Zero();
      n[axis] = sign;
      // Two in-face directions u, v with u × v = n.
      Vector3d u = Vector3d::Zero(), w = Vector3d::Zero();
      u[(axis + 1) % 3] = 1;
      w[(axis + 2) % 3] = 1;
      if (sign < 0) std::swap(u, w);
      const int first = static_cast<int>(m.v.size());
      for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        const Vector3d p = n.cwiseProduct(h) + a * u.cwiseProduct(h) + b * w.cwiseProduct(h);
        m.v.push_back(t * p);
        m.n.push_back(t.linear() * n);
      }
      m.f.push_back({first, first + 1, first + 2});
      m.f.push_back({first, first + 2, first + 3});
    }
  }
}

MeshData mesh_of(const LinkSpec& link) {
  MeshData m;
  for (const Solid& s : link.solids) {
    if ((s.role & kVisual) == 0) continue;
    if (s.kind == Kind::Cylinder) add_cylinder(s, m);
    if (s.kind == Kind::Box) add_box(s, m);
  }
  return m;
}

// Fixed six decimals (micrometres), never "-0.000000": the same text on every machine.
std::string fixed6(double v) {
  if (std::abs(v) < 5e-7) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string obj_text(const std::string& name, const MeshData& m) {
  std::ostringstream out;
  out << "# " << name << ": generated by nesyplan-robot-generator (tools/robot_model_generator.cpp), do not edit\n";
  out << "# " << m.v.size() << " vertices, " << m.f.size() << " triangles, metres, in the link frame\n";
  out << "o " << name << "\n";
  for (const Vector3d& p : m.v) out << "v " << fixed6(p.x()) << " " << fixed6(p.y()) << " " << fixed6(p.z()) << "\n";
  for (const Vector3d& p : m.n) {
    const Vector3d u = p.normalized();
    out << "vn " << fixed6(u.x()) << " " << fixed6(u.y()) << " " << fixed6(u.z()) << "\n";
  }
  for (const auto& f : m.f) {
    out << "f";
    for (int i : f) out << " " << i + 1 << "//" << i + 1;
    out << "\n";
  }
  return out.str();
}

// ---------------------------------------------------------------------------------------
// URDF

// Lengths to the micrometre (0.2275, not 0.22749999999999998); angles exactly, shortest
// round-trip text, so the file's numbers are the constants' values.
std::string num(double v) {
  if (std::abs(v) < 1e-15) v = 0;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string len(double v) {
  return num(std::round(v * 1e6) / 1e6);
}
std::string xyz(const Vector3d& p) {
  return len(p.x()) + " " + len(p.y()) + " " + len(p.z());
}
std::string rpy(const Vector3d& a) {
  return num(a.x()) + " " + num(a.y()) + " " + num(a.z());
}
std::string origin(const Vector3d& p, const Vector3d& a) {
  return "<origin xyz=\"" + xyz(p) + "\" rpy=\"" + rpy(a) + "\"/>";
}

void write_link(std::ostream& out, const std::string& prefix, const LinkSpec& link) {
  out << "  <link name=\"" << prefix << link.name << "\">\n";
  if (!link.mesh.empty()) {
    out << "    <visual>\n      " << origin({0, 0, 0}, {0, 0, 0}) << "\n"
        << "      <geometry><mesh filename=\"meshes/" << link.mesh << ".obj\"/></geometry>\n"
        << "      <material name=\"" << link.material << "\"/>\n    </visual>\n";
  }
  for (const Solid& s : link.solids) {
    if ((s.role & kCollision) == 0) continue;
    out << "    <collision>\n      " << origin(s.xyz, s.rpy) << "\n      <geometry>";
    if (s.kind == Kind::Cylinder)
      out << "<cylinder radius=\"" << len(s.radius) << "\" length=\"" << len(s.length) << "\"/>";
    else
      out << "<box size=\"" << xyz(s.size) << "\"/>";
    out << "</geometry>\n    </collision>\n";
  }
  out << "  </link>\n";
}

void write_fixed_joint(std::ostream& out, const std::string& name, const std::string& parent, const std::string& child,
                       const Vector3d& p, const Vector3d& a) {
  out << "  <joint name=\"" << name << "\" type=\"fixed\">\n"
      << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child << "\"/>\n"
      << "    " << origin(p, a) << "\n  </joint>\n";
}

struct JointSpec {
  const char* name;
  Vector3d xyz, rpy;  // the previous DH row: Tz(d)·Tx(a)·Rx(alpha)
  double effort;      // N·m, UR5e datasheet
};

void write_arm(std::ostream& out, const std::string& prefix, const nesy::world::Pose& mount) {
  const auto& dh = kUr5eDh;
  const std::array<JointSpec, 6> joints{{
      {"shoulder_pan_joint", {0, 0, 0}, {0, 0, 0}, 150},
      {"shoulder_lift_joint", {0, 0, dh.d1}, {kPi / 2, 0, 0}, 150},
      {"elbow_joint", {dh.a2, 0, 0}, {0, 0, 0}, 150},
      {"wrist_1_joint", {dh.a3, 0, 0}, {0, 0, 0}, 28},
      {"wrist_2_joint", {0, 0, dh.d4}, {kPi / 2, 0, 0}, 28},
      {"wrist_3_joint", {0, 0, dh.d5}, {-kPi / 2, 0, 0}, 28},
  }};
  const std::vector<LinkSpec> links = arm_links();
  const Eigen::Matrix3d r =
      Eigen::Quaterniond(mount.orientation.w, mount.orientation.x, mount.orientation.y, mount.orientation.z)
          .normalized()
          .toRotationMatrix();
  // URDF rpy: R = Rz(yaw)·Ry(pitch)·Rx(roll).
  const Vector3d mount_rpy(std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
                           std::atan2(r(1, 0), r(0, 0)));
  out << "\n  <!-- " << prefix << "arm -->\n";
  write_fixed_joint(out, prefix + "mount_joint", "world", prefix + "base_link",
                    {mount.position.x, mount.position.y, mount.position.z}, mount_rpy);
  write_link(out, prefix, links[0]);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointSpec& j = joints[i];
    out << "  <joint name=\"" << prefix << j.name << "\" type=\"revolute\">\n"
        << "    <parent link=\"" << prefix << links[i].name << "\"/>\n"
        << "    <child link=\"" << prefix << links[i + 1].name << "\"/>\n"
        << "    " << origin(j.xyz, j.rpy)
        << "\n    <axis xyz=\"0 0 1\"/>\n"
        // ±2π (docs/decisions.md "Robot"); 180°/s on every joint (UR5e datasheet).
        << "    <limit lower=\"" << num(-2 * kPi) << "\" upper=\"" << num(2 * kPi) << "\" velocity=\"" << num(kPi)
        << "\" effort=\"" << num(j.effort) << "\"/>\n  </joint>\n";
    write_link(out, prefix, links[i + 1]);
  }
  // Tool: flange (DH frame 6), the gripper fixed to it, the TCP at the fingertips' centre
  // with x = approach (the paper's grasp orientations point the tool x down).
  write_fixed_joint(out, prefix + "flange_joint", prefix + "wrist_3_link", prefix + "flange", {0, 0, dh.d6}, {0, 0, 0});
  out << "  <link name=\"" << prefix << "flange\"/>\n";
  write_fixed_joint(out, prefix + "gripper_palm_joint", prefix + "flange", prefix + "gripper_palm", {0, 0, 0},
                    {0, 0, 0});
  write_link(out, prefix, palm_link());
  for (int k = 1; k <= 3; ++k) {
    const LinkSpec finger = finger_link(k);
    write_fixed_joint(out, prefix + finger.name + "_joint", prefix + "gripper_palm", prefix + finger.name, {0, 0, 0},
                      {0, 0, 2 * kPi / 3 * (k - 1)});
    write_link(out, prefix, finger);
  }
  write_fixed_joint(out, prefix + "tcp_joint", prefix + "flange", prefix + "tcp", {0, 0, kTcpDistance},
                    {0, -kPi / 2, 0});
  out << "  <link name=\"" << prefix << "tcp\"/>\n";
}

std::string urdf_text() {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- Generated by nesyplan-robot-generator (tools/robot_model_generator.cpp): do not edit, regenerate.\n"
      << "     Two UR5e arms beside the table, each with a three-finger gripper (modelled open).\n"
      << "     Link frames follow UR's DH base frame, not ROS's base_link (docs/robot.md). -->\n"
      << "<robot name=\"dual_ur5e\">\n"
      << "  <material name=\"ur_grey\"><color rgba=\"0.82 0.84 0.86 1\"/></material>\n"
      << "  <material name=\"ur_dark\"><color rgba=\"0.26 0.28 0.31 1\"/></material>\n"
      << "  <material name=\"gripper_dark\"><color rgba=\"0.18 0.18 0.2 1\"/></material>\n"
      << "  <material name=\"gripper_grey\"><color rgba=\"0.55 0.57 0.6 1\"/></material>\n"
      << "  <link name=\"world\"/>\n";
  for (const nesy::world::Arm& arm : nesy::world::default_cell().arms) write_arm(out, arm.id + "_", arm.base);
  out << "</robot>\n";
  return out.str();
}

bool write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) std::cerr << "nesyplan-robot-generator: cannot write " << path.string() << "\n";
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: nesyplan-robot-generator OUT_DIR   (writes OUT_DIR/dual_ur5e.urdf and OUT_DIR/meshes/*.obj)\n";
    return 2;
  }
  const fs::path out = argv[1];
  std::error_code ec;
  fs::create_directories(out / "meshes", ec);
  if (ec) {
    std::cerr << "nesyplan-robot-generator: cannot create " << (out / "meshes").string() << ": " << ec.message()
              << "\n";
    return 1;
  }
  std::vector<LinkSpec> parts = arm_links();
  parts.push_back(palm_link());
  parts.push_back(finger_link(1));  // the three fingers share one mesh
  bool ok = true;
  for (const LinkSpec& part : parts)
    ok = write_file(out / "meshes" / (part.mesh + ".obj"), obj_text(part.mesh, mesh_of(part))) && ok;
  ok = write_file(out / "dual_ur5e.urdf", urdf_text()) && ok;
  return ok ? 0 : 1;
}
