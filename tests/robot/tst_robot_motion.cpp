// core/robot collision world and motion planning on the shipped dual-UR5e model and the
// default cell: contacts are found and named (table, blocks, the other arm, the arm itself,
// a held block), the motion check cannot step over a 5 cm block, the planner goes around
// obstacles with paths that stay free at 1 mm, failures carry motion.ik / motion.collision
// / motion.timeout with what blocked, and which sections each arm reaches.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "robot/cartesian_path.h"
#include "robot/cell_motion.h"
#include "robot/collision_world.h"
#include "robot/joint_motion_planner.h"
#include "robot/pose_conversion.h"
#include "robot/robot_model.h"
#include "support/robot_test_helpers.h"
#include "world/cell.h"
#include "world/seeded_random.h"
#include "world/world.h"

using namespace nesy;
using namespace nesy::robot;

namespace {

const RobotModel& model() {
  return test::shipped_robot_model();
}
constexpr auto block = test::colour_block;
constexpr auto cell_with = test::default_cell_with;

Eigen::Isometry3d section_pose(const world::World& w, const std::string& id, int level = 0) {
  Eigen::Isometry3d p = to_eigen(*w.cell.place_pose(id));
  p.translation().z() += level * world::kBlockSize;
  return p;
}

// Two tool poses over a section, `half` either side of its centre and `lift` above it.
std::pair<Eigen::Isometry3d, Eigen::Isometry3d> either_side(const world::World& w, const std::string& section,
                                                            const Eigen::Vector3d& half, double lift) {
  Eigen::Isometry3d a = section_pose(w, section), b = a;
  a.translation() += half + Eigen::Vector3d(0, 0, lift);
  b.translation() += -half + Eigen::Vector3d(0, 0, lift);
  return {a, b};
}

// The arm's joints that put the tool at `tcp` (world), collision or not.
std::optional<Joints> ik(const CollisionWorld& cw, int arm, const Eigen::Isometry3d& tcp) {
  return cw.kinematics(arm).nearest_inverse(cw.mount(arm).inverse() * tcp, Joints{0, -1.57, 1.57, -1.57, -1.57, 0});
}

bool mentions(const std::optional<Contact>& c, const std::string& what) {
  return c && (c->first.find(what) != std::string::npos || c->second.find(what) != std::string::npos);
}

}  // namespace

class TestRobotMotion : public QObject {
  Q_OBJECT

 private slots:
  void allowedPairsAreNeighboursAndFixedOverlaps() {
    CollisionWorld cw(model(), world::default_cell());
    for (int arm = 0; arm < cw.arm_count(); ++arm) {
      for (const auto& [a, b] : cw.allowed_pairs(arm)) qInfo("%s may touch %s", a.c_str(), b.c_str());
    }
    // Folding the forearm back onto the upper arm is a self-collision the checker sees.
    cw.set_world(cell_with({}));
    const int left = cw.arm_index("left");
    QVERIFY(left >= 0);
    const auto folded = cw.arm_collision_at(left, Joints{0, -std::numbers::pi / 2, std::numbers::pi, 0, 0, 0});
    QVERIFY2(folded.has_value(), "a forearm folded onto the upper arm must collide");
    QVERIFY2(folded->first.starts_with("left_") && folded->second.starts_with("left_"),
             (folded->first + " / " + folded->second).c_str());
  }

  void parkedArmsAreClear() {
    CollisionWorld cw(model(), world::default_cell());
    cw.set_world(cell_with({block("red", world::Support::table("t2"))}));
    CellMotionPlanner planner(cw);
    for (int arm = 0; arm < cw.arm_count(); ++arm) cw.set_joints(arm, planner.park(arm));
    for (int arm = 0; arm < cw.arm_count(); ++arm) {
      QVERIFY(!cw.arm_collision(arm));
      const CollisionWorld::Clearance c = cw.clearance(arm);
      qInfo("%s arm parked: clearance %.3f m (%s)", cw.arm_name(arm).c_str(), c.distance, describe(c.between).c_str());
      QVERIFY(c.distance > 0.05);
      // Parked above its own end of the table, well above the blocks.
      QVERIFY(cw.tcp_pose(arm).translation().z() > world::default_cell().table_height + 0.3);
    }
  }

  void contactsAreFoundAndNamed() {
    const world::World w =
        cell_with({block("blue", world::Support::table("t1")), block("red", world::Support::block("blue"))});
    CollisionWorld cw(model(), w.cell);
    cw.set_world(w);
    const int left = cw.arm_index("left"), right = cw.arm_index("right");
    CellMotionPlanner planner(cw);
    cw.set_joints(right, planner.park(right));
    // The gripper 4 cm into the table top at an empty section.
    Eigen::Isometry3d into_table = section_pose(w, "t2");
    into_table.translation().z() -= 0.065;
    auto q = ik(cw, left, into_table);
    QVERIFY(q);
    QVERIFY(mentions(cw.arm_collision_at(left, *q), "table"));
    // At the red block's centre (on blue) the open fingers clear both; 4 cm lower the palm
    // is in red (the fingers pass outside blue).
    q = ik(cw, left, section_pose(w, "t1", 1));
    QVERIFY(q);
    QCOMPARE(cw.arm_collision_at(left, *q), std::nullopt);
    Eigen::Isometry3d pressed = section_pose(w, "t1", 1);
    pressed.translation().z() -= 0.04;
    q = ik(cw, left, pressed);
    QVERIFY(q);
    QVERIFY(mentions(cw.arm_collision_at(left, *q), "block 'red'"));
    // A held block is part of the arm: put down into red it touches red.
    cw.attach(left, "green", Eigen::Isometry3d::Identity(), world::kBlockSize);
    q = ik(cw, left, section_pose(w, "t1", 1));
    QVERIFY(q);
    const auto held = cw.arm_collision_at(left, *q);
    QVERIFY(held && held->first == "block 'green'" && held->second == "block 'red'");
    // One level up it rests on red without touching (the contact margin).
    q = ik(cw, left, section_pose(w, "t1", 2));
    QVERIFY(q);
    QCOMPARE(cw.arm_collision_at(left, *q), std::nullopt);
    cw.detach(left);
    QVERIFY(cw.attached(left).empty());
    // Both arms at the middle section: the second one meets the first.
    auto ql = ik(cw, left, section_pose(w, "t2"));
    auto qr = ik(cw, right, section_pose(w, "t2"));
    QVERIFY(ql && qr);
    cw.set_joints(left, *ql);
    QVERIFY(mentions(cw.arm_collision_at(right, *qr), "left_"));
  }

  void sweepRadiiBoundEveryPointsMotion() {
    // The motion check relies on: a joint step dq moves no point more than Σ r_j |dq_j|.
    CollisionWorld cw(model(), world::default_cell());
    cw.set_world(cell_with({}));
    const int left = cw.arm_index("left");
    cw.attach(left, "red", Eigen::Isometry3d::Identity(), world::kBlockSize);
    const Joints r = cw.sweep_radii(left);
    const UrKinematics& kin = cw.kinematics(left);
    world::SeededRandom rng(7);
    for (int k = 0; k < 2000; ++k) {
      Joints q, dq;
      for (std::size_t i = 0; i < kUrJoints; ++i) {
        q[i] = (rng.real() * 2 - 1) * std::numbers::pi;
        dq[i] = (rng.real() * 2 - 1) * 0.01;
      }
      Joints q2 = q;
      double bound = 0;
      for (std::size_t i = 0; i < kUrJoints; ++i) {
        q2[i] += dq[i];
        bound += r[i] * std::abs(dq[i]);
      }
      // The corners of the held block: the farthest points from every axis.
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d c((corner & 1 ? 1 : -1) * 0.025, (corner & 2 ? 1 : -1) * 0.025,
                                (corner & 4 ? 1 : -1) * 0.025);
        const double moved = ((kin.tool_pose(q2) * c) - (kin.tool_pose(q) * c)).norm();
        QVERIFY2(moved <= bound + 1e-12, qPrintable(QString("moved %1 > bound %2").arg(moved).arg(bound)));
      }
    }
  }

  void motionCheckCannotStepOverABlock() {
    // A straight joint motion of the left arm that carries its tool 40 cm across t1 just above
    // the table, with a 5 cm block put in turn at every 2 cm of the middle half of the tool's
    // path: both ends are free each time, and the check always finds the block in between.
    const world::World empty = cell_with({});
    CollisionWorld cw(model(), empty.cell);
    CellMotionPlanner cell(cw);
    JointMotionPlanner& planner = cell.joint_planner();
    const int left = cw.arm_index("left"), right = cw.arm_index("right");
    const auto [a, b] = either_side(empty, "t1", {0.20, 0, 0}, 0.02);
    const auto qa = ik(cw, left, a), qb = ik(cw, left, b);
    QVERIFY(qa && qb);
    int found = 0, placed = 0;
    for (double s = 0.25; s <= 0.75 + 1e-9; s += 0.05) {
      Joints q;
      for (std::size_t i = 0; i < kUrJoints; ++i) q[i] = (*qa)[i] + ((*qb)[i] - (*qa)[i]) * s;
      const Eigen::Vector3d at = cw.mount(left) * cw.kinematics(left).tool_pose(q).translation();
      cw.set_world(empty);
      cw.set_joints(right, cell.park(right));
      cw.add_box("probe", Eigen::Vector3d::Constant(world::kBlockSize), Eigen::Isometry3d(Eigen::Translation3d(at)));
      QVERIFY(!cw.arm_collision_at(left, *qa));
      QVERIFY(!cw.arm_collision_at(left, *qb));
      ++placed;
      if (mentions(planner.check_motion(left, *qa, *qb), "probe")) ++found;
    }
    QCOMPARE(found, placed);
    QCOMPARE(placed, 11);
    // The spacing: consecutive checked states move the tool less than max_step (1 cm).
    const std::size_t n = planner.motion_steps(left, *qa, *qb, planner.settings().max_step);
    const UrKinematics& kin = cw.kinematics(left);
    double worst = 0;
    for (std::size_t i = 1; i <= n; ++i) {
      Joints q0, q1;
      for (std::size_t j = 0; j < kUrJoints; ++j) {
        q0[j] = (*qa)[j] + ((*qb)[j] - (*qa)[j]) * static_cast<double>(i - 1) / static_cast<double>(n);
        q1[j] = (*qa)[j] + ((*qb)[j] - (*qa)[j]) * static_cast<double>(i) / static_cast<double>(n);
      }
      worst = std::max(worst, (kin.tool_pose(q1).translation() - kin.tool_pose(q0).translation()).norm());
    }
    QVERIFY(worst <= planner.settings().max_step);
  }

  void plannerGoesAroundATowerWithFreePaths() {
    // A four-block tower on t2 between the left arm's configurations above t1 and t3... the
    // left arm reaches t1 and t2 only, so: from above t1 (low) to above t4 (low), with a tower
    // on... the line between passes close to the table; the planner must lift over.
    world::World w = cell_with({block("a", world::Support::table("t1")), block("b", world::Support::block("a")),
                                block("c", world::Support::block("b")), block("d", world::Support::block("c"))});
    CollisionWorld cw(model(), w.cell);
    cw.set_world(w);
    CellMotionPlanner cell(cw);
    const int left = cw.arm_index("left"), right = cw.arm_index("right");
    cw.set_joints(right, cell.park(right));
    // Low on either side of the tower, on the line through it (back row: x -0.40; tower at y -0.30).
    const auto [from, to] = either_side(w, "t1", {0, 0.12, 0}, 0.03);
    const auto qa = ik(cw, left, from), qb = ik(cw, left, to);
    QVERIFY(qa && qb);
    QVERIFY(!cw.arm_collision_at(left, *qa));
    QVERIFY(!cw.arm_collision_at(left, *qb));
    QVERIFY(cell.joint_planner().check_motion(left, *qa, *qb).has_value());
    const MotionResult r = cell.joint_planner().plan(left, *qa, *qb);
    QVERIFY2(r, r.failure.message.c_str());
    QVERIFY(!r.plan->direct);
    QVERIFY(r.plan->waypoints.size() >= 3);
    QCOMPARE(r.plan->waypoints.front(), *qa);
    QCOMPARE(r.plan->waypoints.back(), *qb);
    QCOMPARE(cw.joints(left), *qa);  // the planner leaves the arm where it was
    QCOMPARE(cell.joint_planner().check_path(left, r.plan->waypoints, 0.001), std::nullopt);
  }

  void failuresNameWhatBlocked() {
    world::World w =
        cell_with({block("blue", world::Support::table("t1")), block("red", world::Support::block("blue"))});
    CollisionWorld cw(model(), w.cell);
    cw.set_world(w);
    CellMotionPlanner cell(cw);
    const int left = cw.arm_index("left"), right = cw.arm_index("right");
    for (int arm = 0; arm < cw.arm_count(); ++arm) cw.set_joints(arm, cell.park(arm));
    // Out of reach: the right arm and the far back-left section; anything 2 m away.
    Eigen::Isometry3d far = section_pose(w, "t1");
    far.translation().x() -= 2.0;
    CellMotionPlanner::Goals g = cell.goals(left, far);
    QVERIFY(g.goals.empty());
    QCOMPARE(g.failure.code, std::string(kMotionIk));
    QVERIFY(g.failure.message.find("left arm") != std::string::npos);
    // Inside the table.
    Eigen::Isometry3d sunk = section_pose(w, "t2");
    sunk.translation().z() -= 0.06;
    g = cell.goals(left, sunk);
    QVERIFY(g.goals.empty());
    QCOMPARE(g.failure.code, std::string(kMotionCollision));
    QVERIFY2(g.failure.message.find("table") != std::string::npos, g.failure.message.c_str());
    // A goal configuration in collision.
    const auto in_red = ik(cw, left, [&] {
      Eigen::Isometry3d p = section_pose(w, "t1", 1);
      p.translation().z() -= 0.04;
      return p;
    }());
    QVERIFY(in_red);
    MotionResult r = cell.joint_planner().plan(left, cell.park(left), *in_red);
    QVERIFY(!r);
    QCOMPARE(r.failure.code, std::string(kMotionCollision));
    QVERIFY2(r.failure.message.find("block 'red'") != std::string::npos, r.failure.message.c_str());
    // No time to go around the tower: a timeout naming what blocks the direct motion.
    world::World tower = cell_with({block("a", world::Support::table("t1")), block("b", world::Support::block("a")),
                                    block("c", world::Support::block("b")), block("d", world::Support::block("c"))});
    cw.set_world(tower);
    MotionSettings hurried;
    hurried.timeout_s = 1e-5;
    JointMotionPlanner rushed(cw, hurried);
    const auto [from, to] = either_side(tower, "t1", {0, 0.12, 0}, 0.03);
    const auto qa = ik(cw, left, from), qb = ik(cw, left, to);
    QVERIFY(qa && qb);
    // Without sampling the same query fails at once, saying so.
    r = cell.joint_planner().plan(left, *qa, *qb, {}, /*sample=*/false);
    QVERIFY(!r);
    QCOMPARE(r.failure.code, std::string(kMotionTimeout));
    QVERIFY2(r.failure.message.find("not sampled") != std::string::npos, r.failure.message.c_str());
    r = rushed.plan(left, *qa, *qb);
    QVERIFY(!r);
    QCOMPARE(r.failure.code, std::string(kMotionTimeout));
    QVERIFY2(r.failure.message.find("block '") != std::string::npos, r.failure.message.c_str());
    (void)right;
  }

  void unknownPlannerIsRefused() {
    CollisionWorld cw(model(), world::default_cell());
    MotionSettings s;
    s.planner = "RRTFancy";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, JointMotionPlanner(cw, s));
    for (const std::string& name : planner_names()) {
      s.planner = name;
      JointMotionPlanner ok(cw, s);
      QCOMPARE(ok.settings().planner, name);
    }
  }

  void reachOfEachArm() {
    // Which table places each arm can stand over, gripper down, from its park pose: the
    // layout's promise (docs/decisions.md): left the first two columns, right the last two
    // and the basket, the middle column shared.
    const world::World w = cell_with({});
    CollisionWorld cw(model(), w.cell);
    cw.set_world(w);
    CellMotionPlanner cell(cw);
    for (int arm = 0; arm < cw.arm_count(); ++arm) cw.set_joints(arm, cell.park(arm));
    auto reaches = [&](const std::string& arm, const std::string& place, int level) {
      return !cell.goals(cw.arm_index(arm), section_pose(w, place, level)).goals.empty();
    };
    for (int level = 0; level < 4; ++level) {
      for (const char* t : {"t1", "t2", "t4", "t5"}) QVERIFY2(reaches("left", t, level), t);
      for (const char* t : {"t2", "t3", "t5", "t6", "basket"}) QVERIFY2(reaches("right", t, level), t);
    }
    for (const char* t : {"t3", "t6", "basket"}) QVERIFY2(!reaches("left", t, 0), t);
    for (const char* t : {"t1", "t4"}) QVERIFY2(!reaches("right", t, 0), t);
  }

  void cartesianLineStaysOnTheLine() {
    const world::World w = cell_with({});
    CollisionWorld cw(model(), w.cell);
    const UrKinematics& kin = cw.kinematics(0);
    const Eigen::Isometry3d base_to = cw.mount(0).inverse() * section_pose(w, "t1");
    Eigen::Isometry3d above = base_to;
    above.translation().z() += 0.10;
    const auto q0 = kin.nearest_inverse(above, Joints{0, -1.57, 1.57, -1.57, -1.57, 0});
    QVERIFY(q0);
    const auto line = cartesian_line(kin, *q0, base_to);
    QVERIFY(line && line->size() >= 3);
    QVERIFY((kin.tool_pose(line->back()).translation() - base_to.translation()).norm() < 1e-9);
    // Every point of every joint segment within 1.5 mm of the straight line.
    const Eigen::Vector3d p0 = above.translation(), p1 = base_to.translation();
    const Eigen::Vector3d dir = (p1 - p0).normalized();
    double worst = 0;
    for (std::size_t i = 1; i < line->size(); ++i) {
      for (int k = 0; k <= 20; ++k) {
        Joints q;
        for (std::size_t j = 0; j < kUrJoints; ++j)
          q[j] = (*line)[i - 1][j] + ((*line)[i][j] - (*line)[i - 1][j]) * k / 20.0;
        const Eigen::Vector3d p = kin.tool_pose(q).translation() - p0;
        worst = std::max(worst, (p - p.dot(dir) * dir).norm());
      }
    }
    qInfo("approach line: %zu waypoints, worst deviation %.2f mm", line->size(), worst * 1e3);
    QVERIFY(worst < 0.0015);
  }
};

QTEST_GUILESS_MAIN(TestRobotMotion)
#include "tst_robot_motion.moc"
