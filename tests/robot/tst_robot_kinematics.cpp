// core/robot UR5e kinematics: the home pose the DH table implies, FK(IK(p)) = p on 10,000
// seeded random reachable poses (with and without a tool offset), the generating joint vector
// among the solutions, unreachable and degenerate poses, limits, and the nearest-solution choice.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "robot/ur_kinematics.h"
#include "world/seeded_random.h"

using namespace nesy::robot;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;

double position_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
// Frobenius norm of the rotation difference: √2 × the angle for small angles.
double rotation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.linear() - b.linear()).norm();
}

bool same_modulo_2pi(const Joints& a, const Joints& b, double tol) {
  for (std::size_t i = 0; i < kUrJoints; ++i)
    if (std::abs(std::remainder(a[i] - b[i], 2 * kPi)) > tol) return false;
  return true;
}

bool finite(const Joints& q) {
  for (double v : q)
    if (!std::isfinite(v)) return false;
  return true;
}

Joints random_joints(nesy::world::SeededRandom& rng, const JointLimits& l) {
  Joints q;
  for (std::size_t i = 0; i < kUrJoints; ++i) q[i] = l.lower[i] + rng.real() * (l.upper[i] - l.lower[i]);
  return q;
}

Eigen::Isometry3d gripper_offset() {
  // A TCP 15 cm out along the flange z, slightly off-axis and turned, so no term cancels.
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0.01, -0.02, 0.15));
  t.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  return t;
}

}  // namespace

class TestRobotKinematics : public QObject {
  Q_OBJECT

 private slots:
  void homePoseFromDhTable() {
    const UrKinematics ur;
    const auto f = ur.link_frames(Joints{});
    QVERIFY(f[0].isApprox(Eigen::Isometry3d::Identity()));
    // Every origin at q = 0, read off the DH table (x = a2 + a3, y = -d4 - d6, z = d1 - d5).
    const std::array<Eigen::Vector3d, 7> origins{Eigen::Vector3d(0, 0, 0),
                                                 Eigen::Vector3d(0, 0, 0.1625),
                                                 Eigen::Vector3d(-0.425, 0, 0.1625),
                                                 Eigen::Vector3d(-0.8172, 0, 0.1625),
                                                 Eigen::Vector3d(-0.8172, -0.1333, 0.1625),
                                                 Eigen::Vector3d(-0.8172, -0.1333, 0.0628),
                                                 Eigen::Vector3d(-0.8172, -0.2329, 0.0628)};
    for (std::size_t i = 0; i < 7; ++i) {
      QVERIFY2((f[i].translation() - origins[i]).norm() < 1e-12, qPrintable(QString("frame %1").arg(i)));
    }
    // Flange axes: x along base x, y up, z towards base -y (out of the wrist).
    Eigen::Matrix3d r;
    r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    QVERIFY((f[6].linear() - r).norm() < 1e-12);
    QVERIFY(ur.flange_pose(Joints{}).isApprox(f[6]));
  }

  void toolPoseIsFlangeTimesOffset() {
    const UrKinematics ur(gripper_offset());
    const Joints q{0.3, -1.2, 1.1, -0.4, 1.3, 0.2};
    const Eigen::Isometry3d expected = UrKinematics().flange_pose(q) * gripper_offset();
    QVERIFY(position_error(ur.tool_pose(q), expected) < 1e-12);
    QVERIFY(rotation_error(ur.tool_pose(q), expected) < 1e-12);
    QVERIFY(position_error(ur.tool_pose(q), ur.flange_pose(q)) > 0.1);
  }

  void roundTripRandomPoses_data() {
    QTest::addColumn<bool>("with_tool");
    QTest::newRow("flange") << false;
    QTest::newRow("tool") << true;
  }

  void roundTripRandomPoses() {
    QFETCH(bool, with_tool);
    const UrKinematics ur(with_tool ? gripper_offset() : Eigen::Isometry3d::Identity());
    nesy::world::SeededRandom rng(20261213);
    double max_pos = 0, max_rot = 0;
    std::size_t solutions = 0;
    for (int n = 0; n < 10000; ++n) {
      const Joints q = random_joints(rng, ur.limits());
      const Eigen::Isometry3d pose = ur.tool_pose(q);
      const IkSolutions all = ur.inverse(pose);
      QVERIFY(all.size() >= 1 && all.size() <= 8);
      bool found = false;
      for (const Joints& s : all) {
        QVERIFY(finite(s));
        QVERIFY(ur.limits().contains(s));
        const Eigen::Isometry3d back = ur.tool_pose(s);
        max_pos = std::max(max_pos, position_error(back, pose));
        max_rot = std::max(max_rot, rotation_error(back, pose));
        found = found || same_modulo_2pi(s, q, 1e-6);
      }
      for (std::size_t i = 0; i < all.size(); ++i)
        for (std::size_t j = i + 1; j < all.size(); ++j) QVERIFY(!same_modulo_2pi(all[i], all[j], 1e-9));
      if (!found)
        QFAIL(qPrintable(QString("pose %1: generating joints not among %2 solutions").arg(n).arg(all.size())));
      solutions += all.size();
    }
    qInfo("max position error %.3g m, max rotation error %.3g, %.2f solutions per pose", max_pos, max_rot,
          static_cast<double>(solutions) / 10000.0);
    QVERIFY(max_pos < kTol);
    QVERIFY(max_rot < kTol);
    // Most poses have 8 solutions, some only 4 (the other shoulder's elbow cannot reach);
    // measured 7.10 per pose. A lost branch would halve this.
    QVERIFY(static_cast<double>(solutions) / 10000.0 > 6.5);
  }

  void genericPoseHasEightSolutions() {
    const UrKinematics ur;
    const IkSolutions all = ur.inverse(ur.flange_pose(Joints{0.3, -1.2, 1.1, -0.4, 1.3, 0.2}));
    QCOMPARE(all.size(), std::size_t{8});
  }

  void unreachablePosesGiveNone() {
    const UrKinematics ur;
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() = Eigen::Vector3d(3.0, 0, 0);
    QVERIFY(ur.inverse(far).empty());
    QVERIFY(!ur.nearest_inverse(far, Joints{}).has_value());
    // Wrist centre on the base axis: closer to it than d4, no shoulder angle reaches.
    Eigen::Isometry3d axis = Eigen::Isometry3d::Identity();
    axis.translation() = Eigen::Vector3d(0, 0, 0.5 + 0.0996);
    QVERIFY(ur.inverse(axis).empty());
    Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
    nan.translation().x() = std::nan("");
    QVERIFY(ur.inverse(nan).empty());
  }

  void wristSingularityIsFinite() {
    const UrKinematics ur;
    for (const double q5 : {0.0, kPi}) {
      const Joints q{0.4, -1.0, 1.2, -0.7, q5, 0.9};
      const Eigen::Isometry3d pose = ur.flange_pose(q);
      const IkSolutions all = ur.inverse(pose);
      QVERIFY(!all.empty());
      for (const Joints& s : all) {
        QVERIFY(finite(s));
        QVERIFY(position_error(ur.flange_pose(s), pose) < kTol);
        QVERIFY(rotation_error(ur.flange_pose(s), pose) < kTol);
      }
    }
  }

  void solutionsRespectNarrowLimits() {
    JointLimits l = ur5e_limits();
    l.lower[0] = 0.0;  // shoulder pan in [0, π/2] keeps only one shoulder branch here
    l.upper[0] = kPi / 2;
    const UrKinematics narrow(Eigen::Isometry3d::Identity(), kUr5eDh, l);
    const UrKinematics full;
    const Joints q{0.5, -1.2, 1.1, -0.4, 1.3, 0.2};
    const IkSolutions all = full.inverse(full.flange_pose(q));
    const IkSolutions some = narrow.inverse(full.flange_pose(q));
    QVERIFY(!some.empty());
    QVERIFY(some.size() < all.size());
    for (const Joints& s : some) QVERIFY(l.contains(s));
  }

  void nearestIsTheCurrentBranch() {
    const UrKinematics ur;
    const Joints q{0.3, -1.2, 1.1, -0.4, 1.3, 0.2};
    const auto best = ur.nearest_inverse(ur.flange_pose(q), q);
    QVERIFY(best.has_value());
    QVERIFY(same_modulo_2pi(*best, q, 1e-9));
    for (std::size_t i = 0; i < kUrJoints; ++i) QVERIFY(std::abs((*best)[i] - q[i]) < 1e-9);
  }

  void nearestUsesTheRepresentativeNearCurrent() {
    const UrKinematics ur;
    // The arm sits at q1 = -3.0 + 2π: IK reports q1 near -3.0, the choice must not unwind 2π.
    const Joints current{-3.0 + 2 * kPi, -1.2, 1.1, -0.4, 1.3, 0.2};
    const auto best = ur.nearest_inverse(ur.flange_pose(current), current);
    QVERIFY(best.has_value());
    for (std::size_t i = 0; i < kUrJoints; ++i) QVERIFY(std::abs((*best)[i] - current[i]) < 1e-9);
    // A representative outside the limits is never chosen: 0.5 + 2π > 2π, so from 6.0 the
    // answer is 0.5 itself.
    const std::vector<Joints> one{Joints{0.5, 0, 0, 0, 0, 0}};
    const auto wrapped = choose_nearest(one, Joints{6.0, 0, 0, 0, 0, 0}, ur5e_limits());
    QVERIFY(wrapped.has_value());
    QCOMPARE((*wrapped)[0], 0.5);
  }

  void nearestHonoursWeights() {
    const Joints current{};
    const std::vector<Joints> solutions{Joints{0.5, 0, 0, 0, 0, 0}, Joints{0, 0, 0, 0, 0, 0.3}};
    const auto unit = choose_nearest(solutions, current, ur5e_limits());
    QVERIFY(unit.has_value());
    QCOMPARE((*unit)[5], 0.3);  // 0.09 < 0.25
    const auto heavy_wrist = choose_nearest(solutions, current, ur5e_limits(), Joints{1, 1, 1, 1, 1, 10});
    QVERIFY(heavy_wrist.has_value());
    QCOMPARE((*heavy_wrist)[0], 0.5);  // 0.25 < 0.9
  }

  void nearestSkipsInvalidSolutions() {
    const UrKinematics ur;
    const Joints q{0.3, -1.2, 1.1, -0.4, 1.3, 0.2};
    const Eigen::Isometry3d pose = ur.flange_pose(q);
    int calls = 0;
    // Reject the current branch (as a collision check would): the next nearest comes back.
    const auto other = ur.nearest_inverse(pose, q, kUnitWeights, [&](const Joints& s) {
      ++calls;
      return !same_modulo_2pi(s, q, 1e-6);
    });
    QVERIFY(other.has_value());
    QVERIFY(!same_modulo_2pi(*other, q, 1e-6));
    QCOMPARE(calls, 2);
    QVERIFY(position_error(ur.flange_pose(*other), pose) < kTol);
    // It is the nearest of the rest.
    auto distance = [&](const Joints& s) {
      double d = 0;
      for (std::size_t i = 0; i < kUrJoints; ++i) d += (s[i] - q[i]) * (s[i] - q[i]);
      return d;
    };
    for (const Joints& s : ur.inverse(pose)) {
      if (same_modulo_2pi(s, q, 1e-6)) continue;
      const auto moved = choose_nearest(std::vector<Joints>{s}, q, ur.limits());
      QVERIFY(distance(*other) <= distance(*moved) + 1e-12);
    }
    // Nothing valid: no answer rather than an invalid one.
    QVERIFY(!ur.nearest_inverse(pose, q, kUnitWeights, [](const Joints&) { return false; }).has_value());
  }
};

QTEST_APPLESS_MAIN(TestRobotKinematics)
#include "tst_robot_kinematics.moc"
