#include "robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>
#include <system_error>

#include "about/resource_path.h"
#include "robot/urdf_source.h"

namespace nesy::robot {
namespace {

using detail::UrdfSource;

// A joint origin is UR-shaped if its zero entries are zero and its rotation is the DH alpha
// to this precision: the file's numbers, not rounding, must define the arm.
constexpr double kShapeTolerance = 1e-9;
constexpr double kHalfPi = std::numbers::pi / 2;

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().matrix();
  return t;
}

Eigen::Isometry3d rot_z(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

std::string type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// One arm's chain position: which DH lengths a joint origin carries and its alpha rotation.
struct ExpectedOrigin {
  bool x_free = false;    // a2 or a3 along x
  bool z_free = false;    // d_i along z
  double alpha = 0;       // the previous DH row's alpha about x
  const char* text = "";  // for the message
};
constexpr std::array<ExpectedOrigin, 7> kExpected{{
    {false, false, 0, "xyz=\"0 0 0\" rpy=\"0 0 0\""},
    {false, true, kHalfPi, "xyz=\"0 0 d1\" rpy=\"pi/2 0 0\""},
    {true, false, 0, "xyz=\"a2 0 0\" rpy=\"0 0 0\""},
    {true, false, 0, "xyz=\"a3 0 0\" rpy=\"0 0 0\""},
    {false, true, kHalfPi, "xyz=\"0 0 d4\" rpy=\"pi/2 0 0\""},
    {false, true, -kHalfPi, "xyz=\"0 0 d5\" rpy=\"-pi/2 0 0\""},
    {false, true, 0, "xyz=\"0 0 d6\" rpy=\"0 0 0\" (the fixed joint to the flange)"},
}};

bool ur_shaped(const Eigen::Isometry3d& t, const ExpectedOrigin& e) {
  const Eigen::Vector3d p = t.translation();
  if (!e.x_free && std::abs(p.x()) > kShapeTolerance) return false;
  if (std::abs(p.y()) > kShapeTolerance) return false;
  if (!e.z_free && std::abs(p.z()) > kShapeTolerance) return false;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(e.alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return (t.linear() - r).cwiseAbs().maxCoeff() <= kShapeTolerance;
}

class Builder {
 public:
  Builder(const UrdfSource& source, std::filesystem::path dir) : src_(source), dir_(std::move(dir)) {}

  RobotModel build(const std::filesystem::path& path) {
    RobotModel model;
    model.source = path;
    const urdf::LinkConstSharedPtr root = src_.model->getRoot();
    if (root == nullptr) throw RobotModelError(src_.file + ": URDF has no root link");
    walk_fixed(*root, Eigen::Isometry3d::Identity(), model);
    if (model.arms.empty()) throw RobotModelError(src_.file + ": no arm found (a chain of six revolute joints)");
    for (std::size_t i = 0; i < model.arms.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (model.arms[i].name == model.arms[j].name)
          fail_link(model.arms[i].base.link, "a second arm named '" + model.arms[i].name +
                                                 "' (arms are named by their links' and joints' prefix)");
    return model;
  }

 private:
  [[noreturn]] void fail_link(const std::string& link, const std::string& message) const {
    throw RobotModelError(src_.where_link(link) + ": link '" + link + "': " + message);
  }
  // "link 'x' visual mesh 'm': reason": the element and its file in one phrase.
  [[noreturn]] void fail_mesh(const std::string& link, const std::string& role, const std::string& mesh,
                              const std::string& message) const {
    throw RobotModelError(src_.where_link(link) + ": link '" + link + "' " + role + " mesh '" + mesh + "': " + message);
  }
  [[noreturn]] void fail_joint(const std::string& joint, const std::string& message) const {
    throw RobotModelError(src_.where_joint(joint) + ": joint '" + joint + "': " + message);
  }

  const urdf::Link& link(const std::string& name) const {
    const urdf::LinkConstSharedPtr l = src_.model->getLink(name);
    if (l == nullptr) throw RobotModelError(src_.file + ": link '" + name + "' not found");
    return *l;
  }

  static std::vector<const urdf::Joint*> children(const urdf::Link& l, bool movable) {
    std::vector<const urdf::Joint*> out;
    for (const urdf::JointSharedPtr& j : l.child_joints)
      if ((j->type != urdf::Joint::FIXED) == movable) out.push_back(j.get());
    return out;
  }

  // Links reached from the root through fixed joints are either an arm's base (a movable
  // child joint) or a fixed part, kept with its shapes in the world frame.
  void walk_fixed(const urdf::Link& l, const Eigen::Isometry3d& world_from_link, RobotModel& model) {
    const std::vector<const urdf::Joint*> movable = children(l, true);
    if (movable.size() > 1)
      fail_link(l.name,
                "has movable joints '" + movable[0]->name + "' and '" + movable[1]->name + "'; an arm's base has one");
    if (movable.empty()) {
      PartModel part = part_of(l, world_from_link);
      if (!part.collision.empty() || !part.visual.empty()) model.fixed.push_back(std::move(part));
    } else {
      model.arms.push_back(read_arm(l, world_from_link));
    }
    for (const urdf::Joint* j : children(l, false))
      walk_fixed(link(j->child_link_name), world_from_link * to_eigen(j->parent_to_joint_origin_transform), model);
  }

  ArmModel read_arm(const urdf::Link& base, const Eigen::Isometry3d& mount) {
    ArmModel arm;
    arm.mount = mount;
    arm.base = part_of(base, Eigen::Isometry3d::Identity());
    std::vector<std::string> names{base.name};
    const urdf::Link* current = &base;
    std::array<double, 7> d{};  // the free entry of each origin, in chain order
    for (std::size_t i = 0; i < kUrJoints; ++i) {
      const std::vector<const urdf::Joint*> movable = children(*current, true);
      if (movable.empty())
        fail_link(current->name, "the arm from '" + base.name + "' ends here after " + std::to_string(i) +
                                     " revolute joint" + (i == 1 ? "" : "s") + "; a UR arm has six");
      if (movable.size() > 1)
        fail_link(current->name, "branches into movable joints '" + movable[0]->name + "' and '" + movable[1]->name +
                                     "'; an arm is one chain");
      if (i > 0 && !children(*current, false).empty())
        fail_joint(children(*current, false).front()->name,
                   "a fixed joint on an arm link is not supported (fix tools below the flange)");
      const urdf::Joint& j = *movable.front();
      check_revolute_z(j);
      const Eigen::Isometry3d origin = to_eigen(j.parent_to_joint_origin_transform);
      if (!ur_shaped(origin, kExpected[i]))
        fail_joint(j.name, std::string("origin is not UR-shaped: expected ") + kExpected[i].text +
                               " (UR's DH convention, docs/robot.md)");
      d[i] = kExpected[i].x_free ? origin.translation().x() : origin.translation().z();
      arm.joint_origins[i] = origin;
      arm.joint_names[i] = j.name;
      arm.limits.lower[i] = j.limits->lower;
      arm.limits.upper[i] = j.limits->upper;
      arm.max_velocity[i] = j.limits->velocity;
      arm.max_effort[i] = j.limits->effort;
      names.push_back(j.name);
      current = &link(j.child_link_name);
      names.push_back(current->name);
      arm.links[i] = part_of(*current, Eigen::Isometry3d::Identity());
    }
    const urdf::Link& last = *current;
    if (const auto extra = children(last, true); !extra.empty())
      fail_joint(extra.front()->name, "a seventh movable joint after '" + arm.joint_names[5] + "'; a UR arm has six");
    const std::vector<const urdf::Joint*> fixed = children(last, false);
    if (fixed.size() != 1)
      fail_link(last.name, "expected one fixed joint to the flange, found " + std::to_string(fixed.size()));
    arm.flange_origin = to_eigen(fixed.front()->parent_to_joint_origin_transform);
    if (!ur_shaped(arm.flange_origin, kExpected[6]))
      fail_joint(fixed.front()->name, std::string("origin is not UR-shaped: expected ") + kExpected[6].text);
    d[6] = arm.flange_origin.translation().z();
    arm.dh = UrDh{d[1], d[2], d[3], d[4], d[5], d[6]};

    const std::string prefix = common_prefix(names);
    arm.name = prefix.empty() || prefix.back() != '_' ? prefix : prefix.substr(0, prefix.size() - 1);
    const urdf::Link& flange = link(fixed.front()->child_link_name);
    std::map<std::string, Eigen::Isometry3d> tool_frames;
    read_tool(flange, Eigen::Isometry3d::Identity(), arm, tool_frames);
    const std::string tcp = prefix + "tcp";
    const auto it = tool_frames.find(tcp);
    if (it == tool_frames.end()) fail_link(flange.name, "no TCP link '" + tcp + "' fixed below the flange");
    arm.flange_to_tcp = it->second;
    return arm;
  }

  void check_revolute_z(const urdf::Joint& j) const {
    if (j.type != urdf::Joint::REVOLUTE)
      fail_joint(j.name, "expected a revolute joint about z, found " + type_name(j.type));
    const urdf::Vector3& a = j.axis;
    if (std::abs(a.x) > kShapeTolerance || std::abs(a.y) > kShapeTolerance || std::abs(a.z - 1) > kShapeTolerance)
      fail_joint(j.name, "expected a revolute joint about z, found revolute about (" + number(a.x) + " " + number(a.y) +
                             " " + number(a.z) + ")");
    if (j.limits == nullptr) fail_joint(j.name, "revolute joint without <limit>");
    if (!(j.limits->lower < j.limits->upper)) fail_joint(j.name, "lower limit not below the upper limit");
  }

  // The flange and everything fixed below it, each part's shapes in the flange frame.
  void read_tool(const urdf::Link& l, const Eigen::Isometry3d& flange_from_link, ArmModel& arm,
                 std::map<std::string, Eigen::Isometry3d>& frames) {
    if (const auto movable = children(l, true); !movable.empty())
      fail_joint(movable.front()->name,
                 "a " + type_name(movable.front()->type) + " joint below the flange; the gripper is modelled fixed");
    arm.tool.push_back(part_of(l, flange_from_link));
    frames.emplace(l.name, flange_from_link);
    for (const urdf::Joint* j : children(l, false))
      read_tool(link(j->child_link_name), flange_from_link * to_eigen(j->parent_to_joint_origin_transform), arm,
                frames);
  }

  static std::string common_prefix(const std::vector<std::string>& names) {
    std::string prefix = names.front();
    for (const std::string& n : names) {
      std::size_t k = 0;
      while (k < prefix.size() && k < n.size() && prefix[k] == n[k]) ++k;
      prefix.resize(k);
    }
    // Up to the last '_': "left_s" of left_shoulder_* alone is not a name.
    const std::size_t cut = prefix.rfind('_');
    return cut == std::string::npos ? std::string() : prefix.substr(0, cut + 1);
  }

  PartModel part_of(const urdf::Link& l, const Eigen::Isometry3d& part_from_link) {
    PartModel part;
    part.link = l.name;
    for (const urdf::VisualSharedPtr& v : l.visual_array) {
      if (v == nullptr) continue;
      Shape s = shape_of(l.name, "visual", v->geometry, part_from_link * to_eigen(v->origin));
      if (v->material != nullptr) {
        const urdf::Color& c = v->material->color;
        s.rgba = {c.r, c.g, c.b, c.a};
      }
      part.visual.push_back(std::move(s));
    }
    for (const urdf::CollisionSharedPtr& c : l.collision_array) {
      if (c == nullptr) continue;
      part.collision.push_back(shape_of(l.name, "collision", c->geometry, part_from_link * to_eigen(c->origin)));
    }
    return part;
  }

  Shape shape_of(const std::string& link_name, const std::string& role, const urdf::GeometrySharedPtr& g,
                 const Eigen::Isometry3d& origin) {
    if (g == nullptr) fail_link(link_name, role + " without geometry");
    Shape s;
    s.origin = origin;
    auto positive = [&](std::initializer_list<double> values, const char* what) {
      for (double v : values)
        if (!(std::isfinite(v) && v > 0)) fail_link(link_name, role + " " + what + ": sizes must be positive");
    };
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*g);
        s.kind = ShapeKind::Box;
        s.size = {b.dim.x, b.dim.y, b.dim.z};
        positive({b.dim.x, b.dim.y, b.dim.z}, "box");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        s.kind = ShapeKind::Cylinder;
        s.size = {c.radius, c.length, 0};
        positive({c.radius, c.length}, "cylinder");
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sp = static_cast<const urdf::Sphere&>(*g);
        s.kind = ShapeKind::Sphere;
        s.size = {sp.radius, 0, 0};
        positive({sp.radius}, "sphere");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*g);
        s.kind = ShapeKind::Mesh;
        s.size = {m.scale.x, m.scale.y, m.scale.z};
        const std::filesystem::path file = resolve(link_name, role, m.filename);
        s.mesh_file = file.string();
        s.mesh = mesh(link_name, role, m.filename, file);
        break;
      }
      default:
        fail_link(link_name, role + ": unknown geometry");
    }
    return s;
  }

  std::filesystem::path resolve(const std::string& link_name, const std::string& role, const std::string& name) const {
    if (name.starts_with("package://"))
      fail_mesh(link_name, role, name, "package:// paths are not supported; give the path relative to the URDF");
    if (name.starts_with("file://")) return std::filesystem::path(name.substr(7)).lexically_normal();
    const std::filesystem::path p(name);
    return (p.is_absolute() ? p : dir_ / p).lexically_normal();
  }

  std::shared_ptr<const Mesh> mesh(const std::string& link_name, const std::string& role, const std::string& name,
                                   const std::filesystem::path& file) {
    if (auto it = meshes_.find(file.string()); it != meshes_.end()) return it->second;
    try {
      auto m = std::make_shared<const Mesh>(detail::read_mesh(file));
      meshes_.emplace(file.string(), m);
      return m;
    } catch (const RobotModelError& e) {
      fail_mesh(link_name, role, name, std::string(e.what()) + " (" + file.string() + ")");
    }
  }

  const UrdfSource& src_;
  std::filesystem::path dir_;
  std::map<std::string, std::shared_ptr<const Mesh>> meshes_;  // one load per file, shared by both arms
};

}  // namespace

std::array<Eigen::Isometry3d, 8> ArmModel::chain_frames(const Joints& q) const {
  std::array<Eigen::Isometry3d, 8> f;
  f[0] = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < kUrJoints; ++i) f[i + 1] = f[i] * joint_origins[i] * rot_z(q[i]);
  f[7] = f[6] * flange_origin;
  return f;
}

const ArmModel* RobotModel::arm(std::string_view name) const {
  const auto it = std::find_if(arms.begin(), arms.end(), [&](const ArmModel& a) { return a.name == name; });
  return it == arms.end() ? nullptr : &*it;
}

RobotModel parse_robot_model(std::string_view urdf_text, const std::filesystem::path& source) {
  const UrdfSource src = detail::read_urdf(urdf_text, source.string());
  return Builder(src, source.parent_path()).build(source);
}

RobotModel load_robot_model(const std::filesystem::path& urdf) {
  std::error_code ec;
  if (!std::filesystem::exists(urdf, ec)) throw RobotModelError(urdf.string() + ": file not found");
  if (!std::filesystem::is_regular_file(urdf, ec)) throw RobotModelError(urdf.string() + ": not a regular file");
  std::ifstream in(urdf, std::ios::binary);
  if (!in) throw RobotModelError(urdf.string() + ": cannot open");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw RobotModelError(urdf.string() + ": cannot read");
  return parse_robot_model(text, urdf);
}

std::filesystem::path default_robot_model_path() {
  return about::resource_path("robot/dual_ur5e.urdf");
}

}  // namespace nesy::robot
