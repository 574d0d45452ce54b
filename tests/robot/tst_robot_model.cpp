// core/robot robot model: the shipped dual-UR5e URDF loads with UR5e kinematics, limits and
// the cell's mounts; its URDF chain is the DH chain of UrKinematics on 1,000 seeded random
// configurations; every mesh loads and lies inside its link's collision primitives; the
// gripper holds a 5 cm cube without touching it; broken files give one-line errors naming
// the file and the element; and the committed files are the generator's output.

#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "robot/robot_model.h"
#include "robot/ur_kinematics.h"
#include "support/pddl_test_helpers.h"
#include "support/run_process.h"
#include "world/cell.h"
#include "world/seeded_random.h"

using namespace nesy::robot;
using nesy::test::data_path;
using nesy::test::read_file;
using nesy::test::resource_path;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

std::string shipped_urdf() {
  return resource_path("robot/dual_ur5e.urdf");
}

const RobotModel& shipped() {
  static const RobotModel model = load_robot_model(shipped_urdf());
  return model;
}

double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

Eigen::Isometry3d to_eigen(const nesy::world::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).matrix();
  return t;
}

// The error `f` throws, or "" if it throws none (a crash fails the whole run).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const RobotModelError& e) {
    return e.what();
  }
  return {};
}

// An oriented box: centre, axes (columns) and half extents.
struct Obb {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;
  Eigen::Vector3d half;
};

// A primitive's bounding box: exact for a box, enclosing for a cylinder or sphere, so "the
// boxes are apart" proves the shapes are.
Obb bounding_box(const Shape& s) {
  Eigen::Vector3d half;
  switch (s.kind) {
    case ShapeKind::Box:
      half = s.size / 2;
      break;
    case ShapeKind::Cylinder:
      half = {s.size.x(), s.size.x(), s.size.y() / 2};
      break;
    case ShapeKind::Sphere:
      half = Eigen::Vector3d::Constant(s.size.x());
      break;
    case ShapeKind::Mesh:
      qFatal("collision meshes are not expected here");
  }
  return {s.origin.translation(), s.origin.linear(), half};
}

// Separating-axis test of two oriented boxes (15 axes); true if they overlap.
bool overlap(const Obb& a, const Obb& b) {
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(a.axes.col(i));
    axes.push_back(b.axes.col(i));
    for (int j = 0; j < 3; ++j) axes.push_back(a.axes.col(i).cross(b.axes.col(j)));
  }
  const Eigen::Vector3d d = b.centre - a.centre;
  for (const Eigen::Vector3d& axis : axes) {
    if (axis.norm() < 1e-9) continue;  // parallel edges: covered by the face axes
    const Eigen::Vector3d n = axis.normalized();
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += a.half[i] * std::abs(a.axes.col(i).dot(n));
      rb += b.half[i] * std::abs(b.axes.col(i).dot(n));
    }
    if (std::abs(d.dot(n)) > ra + rb) return false;
  }
  return true;
}

// Whether point p (in the part's frame) is inside primitive s, to `tol`.
bool inside(const Shape& s, const Eigen::Vector3d& p, double tol) {
  const Eigen::Vector3d l = s.origin.inverse() * p;
  switch (s.kind) {
    case ShapeKind::Box:
      return (l.cwiseAbs() - s.size / 2).maxCoeff() <= tol;
    case ShapeKind::Cylinder:
      return std::hypot(l.x(), l.y()) <= s.size.x() + tol && std::abs(l.z()) <= s.size.y() / 2 + tol;
    case ShapeKind::Sphere:
      return l.norm() <= s.size.x() + tol;
    case ShapeKind::Mesh:
      return false;
  }
  return false;
}

std::vector<const PartModel*> parts_of(const ArmModel& arm) {
  std::vector<const PartModel*> parts{&arm.base};
  for (const PartModel& p : arm.links) parts.push_back(&p);
  for (const PartModel& p : arm.tool) parts.push_back(&p);
  return parts;
}

std::vector<const Shape*> fingers(const ArmModel& arm) {
  std::vector<const Shape*> out;
  for (const PartModel& p : arm.tool)
    if (p.link.find("finger") != std::string::npos)
      for (const Shape& s : p.collision) out.push_back(&s);
  return out;
}

// Every file under `dir`, relative to it.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).generic_string());
  return out;
}

}  // namespace

class TestRobotModel : public QObject {
  Q_OBJECT

 private slots:
  void shippedModelHasTwoUr5eArms() {
    QVERIFY(fs::path(default_robot_model_path()).filename() == "dual_ur5e.urdf");
    QVERIFY(fs::exists(default_robot_model_path()));
    const RobotModel& m = shipped();
    QCOMPARE(m.arms.size(), std::size_t{2});
    QVERIFY(m.arm("left") != nullptr);
    QVERIFY(m.arm("right") != nullptr);
    QVERIFY(m.arm("middle") == nullptr);
    QVERIFY(m.fixed.empty());  // the table and basket are core/world's
    const nesy::world::Cell cell = nesy::world::default_cell();
    for (const ArmModel& arm : m.arms) {
      const UrDh& dh = arm.dh;
      for (auto [got, want] : {std::pair{dh.d1, kUr5eDh.d1},
                               {dh.a2, kUr5eDh.a2},
                               {dh.a3, kUr5eDh.a3},
                               {dh.d4, kUr5eDh.d4},
                               {dh.d5, kUr5eDh.d5},
                               {dh.d6, kUr5eDh.d6}})
        QVERIFY2(std::abs(got - want) <= 1e-12, arm.name.c_str());
      const Joints max_effort{150, 150, 150, 28, 28, 28};
      for (std::size_t i = 0; i < kUrJoints; ++i) {
        QCOMPARE(arm.limits.lower[i], -2 * kPi);
        QCOMPARE(arm.limits.upper[i], 2 * kPi);
        QCOMPARE(arm.max_velocity[i], kPi);  // 180°/s, UR5e datasheet
        QCOMPARE(arm.max_effort[i], max_effort[i]);
      }
      QCOMPARE(arm.joint_names[2], arm.name + "_elbow_joint");
      QCOMPARE(arm.base.link, arm.name + "_base_link");
      QCOMPARE(arm.links[5].link, arm.name + "_wrist_3_link");
      const nesy::world::Arm* cell_arm = cell.arm(arm.name);
      QVERIFY(cell_arm != nullptr);
      QVERIFY2(pose_error(arm.mount, to_eigen(cell_arm->base)) <= 1e-12, arm.name.c_str());
    }
    QCOMPARE(m.arm("left")->mount.translation().y(), 0.175);
    QCOMPARE(m.arm("right")->mount.translation().y(), -1.225);
  }

  void urdfChainIsTheDhChain() {
    nesy::world::SeededRandom rng(20240606);
    for (const ArmModel& arm : shipped().arms) {
      const UrKinematics ur(arm.flange_to_tcp, arm.dh, arm.limits);
      double worst = 0;
      for (int n = 0; n < 1000; ++n) {
        Joints q;
        for (std::size_t i = 0; i < kUrJoints; ++i)
          q[i] = arm.limits.lower[i] + rng.real() * (arm.limits.upper[i] - arm.limits.lower[i]);
        // A plain URDF forward kinematics from the parsed origins: T = Π origin_i · Rz(q_i).
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        std::array<Eigen::Isometry3d, 8> urdf;
        urdf[0] = t;
        for (std::size_t i = 0; i < kUrJoints; ++i) {
          t = t * arm.joint_origins[i] * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ());
          urdf[i + 1] = t;
        }
        urdf[7] = t * arm.flange_origin;
        const auto chain = arm.chain_frames(q);
        const auto dh = ur.link_frames(q);
        for (std::size_t i = 0; i < kUrJoints; ++i) {
          // URDF link L_{i+1} = DH frame i turned by q_{i+1}.
          const Eigen::Isometry3d want = dh[i] * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ());
          worst = std::max({worst, pose_error(urdf[i + 1], want), pose_error(chain[i + 1], want)});
        }
        worst = std::max({worst, pose_error(urdf[7], dh[6]), pose_error(chain[7], dh[6])});
        worst = std::max(worst, pose_error(arm.mount * urdf[7] * arm.flange_to_tcp, arm.mount * ur.tool_pose(q)));
      }
      QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
    }
  }

  void tcpIsAlongTheApproachAxis() {
    for (const ArmModel& arm : shipped().arms) {
      const Eigen::Isometry3d& t = arm.flange_to_tcp;
      const double length = t.translation().z();
      QVERIFY(length >= 0.15 && length <= 0.17);
      QVERIFY(t.translation().head<2>().norm() < 1e-12);
      // TCP x = flange z (approach): the paper's grasp orientation (0.5, -0.5, -0.5, -0.5)
      // then points the fingers down.
      QVERIFY((t.linear().col(0) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
      const Eigen::Quaterniond grasp(-0.5, 0.5, -0.5, -0.5);  // (w, x, y, z)
      const Eigen::Vector3d approach = grasp * Eigen::Vector3d::UnitX();
      QVERIFY((approach - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
      QCOMPARE(arm.tool.front().link, arm.name + "_flange");
    }
  }

  void everyMeshLoadsAndLiesInsideTheCollisionShapes() {
    const RobotModel& m = shipped();
    std::set<const Mesh*> distinct;
    for (const ArmModel& arm : m.arms) {
      for (const PartModel* part : parts_of(arm)) {
        for (const Shape& s : part->collision) {
          QVERIFY2(s.kind != ShapeKind::Mesh, part->link.c_str());
          QVERIFY2(s.size.x() > 0, part->link.c_str());
          if (s.kind != ShapeKind::Sphere) QVERIFY2(s.size.y() > 0, part->link.c_str());
          if (s.kind == ShapeKind::Box) QVERIFY2(s.size.z() > 0, part->link.c_str());
        }
        const bool frame_only = part->link.ends_with("flange") || part->link.ends_with("tcp");
        QCOMPARE(part->visual.empty(), frame_only);
        QCOMPARE(part->collision.empty(), frame_only);
        for (const Shape& v : part->visual) {
          QCOMPARE(v.kind, ShapeKind::Mesh);
          QVERIFY(v.mesh != nullptr);
          QVERIFY(fs::exists(v.mesh_file));
          QVERIFY(fs::path(v.mesh_file).is_absolute());
          const Mesh& mesh = *v.mesh;
          distinct.insert(&mesh);
          QVERIFY2(mesh.triangles.size() >= 12, v.mesh_file.c_str());
          QCOMPARE(mesh.normals.size(), mesh.vertices.size());
          for (const auto& t : mesh.triangles)
            for (std::uint32_t i : t) QVERIFY(i < mesh.vertices.size());
          for (const Eigen::Vector3f& n : mesh.normals) QVERIFY(std::abs(n.norm() - 1) < 1e-4);
          // The collision primitives enclose the drawn link (1 µm: the OBJ's rounding).
          for (const Eigen::Vector3f& p : mesh.vertices) {
            const Eigen::Vector3d q = v.origin * p.cast<double>();
            const bool enclosed = std::any_of(part->collision.begin(), part->collision.end(),
                                              [&](const Shape& c) { return inside(c, q, 1e-6); });
            if (!enclosed)
              QFAIL(qPrintable(QString("%1: vertex outside its collision shapes").arg(v.mesh_file.c_str())));
          }
        }
      }
    }
    QCOMPARE(distinct.size(), std::size_t{9});  // one load per file, shared by both arms
  }

  void gripperHoldsA5cmCubeWithoutTouchingIt() {
    for (const ArmModel& arm : shipped().arms) {
      const std::vector<const Shape*> f = fingers(arm);
      QCOMPARE(f.size(), std::size_t{3});
      for (const Shape* s : f) {
        QCOMPARE(s->kind, ShapeKind::Box);
        // Fingers stand along the approach axis; their inner face is ≥ 4 cm from it.
        QVERIFY((s->origin.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
        const Eigen::Vector3d axis_in_box = s->origin.inverse() * Eigen::Vector3d::Zero();
        const Eigen::Vector2d gap = (axis_in_box.head<2>().cwiseAbs() - s->size.head<2>() / 2).cwiseMax(0.0);
        QVERIFY2(gap.norm() >= 0.040, qPrintable(QString::number(gap.norm())));
      }
      const double tcp_plane = arm.flange_to_tcp.translation().z();
      for (int yaw_deg = 0; yaw_deg < 120; yaw_deg += 5) {
        const Eigen::Isometry3d cube_pose =
            arm.flange_to_tcp * Eigen::AngleAxisd(yaw_deg * kPi / 180, Eigen::Vector3d::UnitX());
        const Obb cube{cube_pose.translation(), cube_pose.linear(), Eigen::Vector3d::Constant(0.025)};
        for (const PartModel& part : arm.tool)
          for (const Shape& s : part.collision)
            QVERIFY2(!overlap(cube, bounding_box(s)), qPrintable(QString::fromStdString(part.link)));
      }
      // Nothing of the gripper reaches more than 5 mm past the TCP: the block below a
      // grasped one in a stack stays untouched.
      for (const PartModel& part : arm.tool) {
        for (const Shape& s : part.collision) {
          const Obb b = bounding_box(s);
          const double lowest = b.centre.z() + (b.axes.row(2).cwiseAbs() * b.half)(0);
          QVERIFY2(lowest <= tcp_plane + 0.005, part.link.c_str());
        }
      }
    }
  }

  void singleArmWithAnyPrefix() {
    std::string text = read_file(data_path("robot/bad/missing_mesh.urdf"));
    const std::size_t at = text.find("    <visual>");
    text.erase(at, text.find('\n', at) - at + 1);
    const RobotModel m = parse_robot_model(text, data_path("robot/bad/fixed.urdf"));
    QCOMPARE(m.arms.size(), std::size_t{1});
    QCOMPARE(m.arms[0].name, std::string("a"));
    QVERIFY(pose_error(m.arms[0].mount, Eigen::Isometry3d::Identity()) == 0);
    QCOMPARE(m.arms[0].dh.a3, -0.3922);
  }

  void badFilesNameTheFileAndTheElement_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("pattern");  // a regular expression the message must match
    QTest::newRow("malformed XML") << "malformed.urdf"
                                   << R"(malformed\.urdf:\d+:\d+: XML error: )";
    QTest::newRow("missing mesh")
        << "missing_mesh.urdf"
        << R"(missing_mesh\.urdf:\d+:\d+: link 'a_forearm_link' visual mesh 'meshes/no_such_mesh\.obj': file not found)";
    QTest::newRow("wrong axis") << "wrong_axis.urdf"
                                << R"(wrong_axis\.urdf:\d+:\d+: joint 'a_elbow_joint': expected a revolute joint )"
                                   R"(about z, found revolute about \(1 0 0\))";
    QTest::newRow("five joints") << "five_joints.urdf"
                                 << R"(five_joints\.urdf:\d+:\d+: link 'a_wrist_2_link': the arm from 'a_base_link' )"
                                    R"(ends here after 5 revolute joints; a UR arm has six)";
    QTest::newRow("empty") << "empty.urdf"
                           << R"(empty\.urdf: empty file)";
    QTest::newRow("not there") << "no_such_file.urdf"
                               << R"(no_such_file\.urdf: file not found)";
    QTest::newRow("a directory") << "."
                                 << R"(bad/?\.?: not a regular file)";
    QTest::newRow("urdfdom rejects") << "dangling_joint.urdf"
                                     << R"(dangling_joint\.urdf.*: URDF error: .+)";
    QTest::newRow("not a robot") << "not_a_robot.urdf"
                                 << R"(not_a_robot\.urdf:3:1: expected the root element <robot>, found <scene>)";
  }

  void badFilesNameTheFileAndTheElement() {
    QFETCH(QString, file);
    QFETCH(QString, pattern);
    const std::string path = data_path("robot/bad/" + file.toStdString());
    const std::string message = error_of([&] { load_robot_model(path); });
    QVERIFY2(!message.empty(), "no RobotModelError");
    QVERIFY2(message.find('\n') == std::string::npos, message.c_str());
    QVERIFY2(message.starts_with(path), message.c_str());  // the file as the caller named it
    QVERIFY2(QRegularExpression(pattern).match(QString::fromStdString(message)).hasMatch(), message.c_str());
  }

  void malformedXmlGivesTheLine() {
    const std::string message =
        error_of([] { parse_robot_model("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n", "x.urdf"); });
    QVERIFY2(QRegularExpression(R"(^x\.urdf:[23]:\d+: XML error: )").match(QString::fromStdString(message)).hasMatch(),
             message.c_str());
  }

  // Edits of the shipped file: the messages of the issue, each naming the element.
  void brokenShippedModel_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("expected");
    QTest::newRow("prismatic elbow") << R"(<joint name="left_elbow_joint" type="revolute">)"
                                     << R"(<joint name="left_elbow_joint" type="prismatic">)"
                                     << "joint 'left_elbow_joint': expected a revolute joint about z, found prismatic";
    QTest::newRow("continuous wrist")
        << R"(<joint name="right_wrist_3_joint" type="revolute">)"
        << R"(<joint name="right_wrist_3_joint" type="continuous">)"
        << "joint 'right_wrist_3_joint': expected a revolute joint about z, found continuous";
    QTest::newRow("missing mesh") << "meshes/forearm.obj"
                                  << "meshes/no_forearm.obj"
                                  << "link 'left_forearm_link' visual mesh 'meshes/no_forearm.obj': file not found";
    QTest::newRow("package path") << "meshes/base.obj"
                                  << "package://ur_description/meshes/base.obj"
                                  << "link 'left_base_link' visual mesh 'package://ur_description/meshes/base.obj': "
                                     "package:// paths are not supported";
    QTest::newRow("not UR-shaped") << R"(<origin xyz="-0.425 0 0" rpy="0 0 0"/>)"
                                   << R"(<origin xyz="-0.425 0.01 0" rpy="0 0 0"/>)"
                                   << "joint 'left_elbow_joint': origin is not UR-shaped";
    QTest::newRow("no tcp") << R"("left_tcp")"
                            << R"("left_tool0")"
                            << "link 'left_flange': no TCP link 'left_tcp' fixed below the flange";
    QTest::newRow("zero radius") << R"(<cylinder radius="0.065" length="0.148"/>)"
                                 << R"(<cylinder radius="0" length="0.148"/>)"
                                 << "link 'left_shoulder_link': collision cylinder: sizes must be positive";
  }

  void brokenShippedModel() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, expected);
    std::string text = read_file(shipped_urdf());
    QVERIFY(text.find(from.toStdString()) != std::string::npos);
    for (std::size_t at = 0; (at = text.find(from.toStdString(), at)) != std::string::npos; at += to.size())
      text.replace(at, from.size(), to.toStdString());  // in both arms: the left one is reported
    const std::string message = error_of([&] { parse_robot_model(text, shipped_urdf()); });
    QVERIFY2(message.find(expected.toStdString()) != std::string::npos, message.c_str());
    QVERIFY2(
        QRegularExpression(R"(^\S*dual_ur5e\.urdf(:\d+:\d+)?: )").match(QString::fromStdString(message)).hasMatch(),
        message.c_str());
  }

  void noArm() {
    const std::string message =
        error_of([] { parse_robot_model(R"(<robot name="x"><link name="world"/></robot>)", "/tmp/x.urdf"); });
    QCOMPARE(message, std::string("/tmp/x.urdf: no arm found (a chain of six revolute joints)"));
  }

  void loadMeshErrors() {
    const std::string missing = data_path("robot/bad/meshes/none.obj");
    QCOMPARE(error_of([&] { load_mesh(missing); }), missing + ": file not found");
    const std::string not_mesh = data_path("robot/bad/empty.urdf");
    QVERIFY(error_of([&] { load_mesh(not_mesh); }).starts_with(not_mesh + ": "));
    const Mesh m = load_mesh(resource_path("robot/meshes/gripper_finger.obj"));
    QCOMPARE(m.triangles.size(), std::size_t{12});
  }

  void committedFilesAreTheGeneratorsOutput() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto r = nesy::test::run_process({NESY_ROBOT_GENERATOR_PATH, dir.path().toStdString()}, 60);
    QVERIFY2(r.exit_code == 0, r.err.c_str());
    const fs::path generated = dir.path().toStdString();
    const fs::path committed = resource_path("robot");
    const std::set<std::string> names = files_under(generated);
    QCOMPARE(names, files_under(committed));
    QVERIFY(names.count("dual_ur5e.urdf") == 1);
    for (const std::string& name : names)
      QVERIFY2(read_file((generated / name).string()) == read_file((committed / name).string()),
               qPrintable(QString::fromStdString(name + " differs from the generator's output; regenerate "
                                                        "(tools/robot_model_generator.cpp)")));
  }
};

QTEST_MAIN(TestRobotModel)
#include "tst_robot_model.moc"
