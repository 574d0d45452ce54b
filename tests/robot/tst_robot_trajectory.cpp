// core/robot time parameterisation: single segments against the trapezoid and triangle times
// worked out by hand, synchronisation of the joints, stops at corners and none on straight
// runs, scaling, bad input, and seeded random paths of 2–20 waypoints. Every trajectory is
// sampled at 1 ms: limits (by numerical differentiation), waypoints at their times, positions
// on the straight segments, continuity of position and velocity, rest at both ends.

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "robot/trajectory.h"
#include "world/seeded_random.h"

using namespace nesy::robot;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStep = 1e-3;  // sampling and differentiation step, s
constexpr double kOnSegment = 1e-9;

// Relative slack on a limit for rounding in the limit's own arithmetic, plus an absolute one
// for the rounding of finite differences (positions ~10 rad, step 1 ms: ~1e-8 for the second
// difference).
bool within(double value, double limit, double absolute) {
  return std::abs(value) <= limit * (1 + 1e-9) + absolute;
}

double distance_to_segment(const Joints& q, const Joints& a, const Joints& b) {
  double ab2 = 0, aq_ab = 0;
  for (std::size_t j = 0; j < kUrJoints; ++j) {
    ab2 += (b[j] - a[j]) * (b[j] - a[j]);
    aq_ab += (q[j] - a[j]) * (b[j] - a[j]);
  }
  const double lambda = ab2 > 0 ? std::clamp(aq_ab / ab2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (std::size_t j = 0; j < kUrJoints; ++j) {
    const double p = a[j] + lambda * (b[j] - a[j]);
    d2 += (q[j] - p) * (q[j] - p);
  }
  return std::sqrt(d2);
}

bool is_zero(const Joints& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0; });
}

// Everything the trajectory promises, checked at every millisecond. QVERIFY2 returns from a
// void function only, so failures are collected into a message instead.
QString violations(const Trajectory& traj, const std::vector<Joints>& path, const JointDynamicsLimits& limits,
                   double velocity_scale = 1.0, double acceleration_scale = 1.0) {
  const double duration = traj.duration();
  const auto& wt = traj.waypoint_times();
  if (wt.size() != path.size()) return "waypoint_times has the wrong size";
  if (wt.front() != 0 || wt.back() != duration) return "first/last waypoint not at 0/duration";
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0 && wt[i] < wt[i - 1]) return QString("waypoint %1 reached before its predecessor").arg(i);
    if (traj.sample(wt[i]).position != path[i]) return QString("waypoint %1 not hit exactly at its time").arg(i);
    const bool is_knot = std::any_of(traj.knots().begin(), traj.knots().end(), [&](const TrajectoryPoint& k) {
      return k.time == wt[i] && k.position == path[i];
    });
    if (!is_knot) return QString("waypoint %1 is not a knot").arg(i);
  }
  const auto& knots = traj.knots();
  if (knots.front().time != 0 || knots.back().time != duration) return "knots do not span [0, duration]";
  for (std::size_t i = 1; i < knots.size(); ++i)
    if (knots[i].time < knots[i - 1].time) return QString("knot %1 out of order").arg(i);
  if (!is_zero(traj.sample(0).velocity) || !is_zero(traj.sample(duration).velocity)) return "not at rest at the ends";

  // Between two knots the motion is the constant-acceleration polynomial of the left knot.
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double tau = 0.5 * (knots[i + 1].time - knots[i].time);
    const TrajectoryPoint mid = traj.sample(knots[i].time + tau);
    for (std::size_t j = 0; j < kUrJoints; ++j) {
      const double q = knots[i].position[j] + knots[i].velocity[j] * tau + 0.5 * knots[i].acceleration[j] * tau * tau;
      if (std::abs(mid.position[j] - q) > 1e-9) return QString("knot interval %1 is not its polynomial").arg(i);
    }
  }

  Joints vmax, amax;
  for (std::size_t j = 0; j < kUrJoints; ++j) {
    vmax[j] = limits.max_velocity[j] * velocity_scale;
    amax[j] = limits.max_acceleration[j] * acceleration_scale;
  }
  const auto steps = static_cast<long>(std::ceil(duration / kStep));
  TrajectoryPoint prev = traj.sample(-kStep), cur = traj.sample(0);
  for (long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * kStep;
    const TrajectoryPoint next = traj.sample(t + kStep);
    for (std::size_t j = 0; j < kUrJoints; ++j) {
      const double v_num = (next.position[j] - cur.position[j]) / kStep;
      const double a_num = (next.position[j] - 2 * cur.position[j] + prev.position[j]) / (kStep * kStep);
      if (!within(v_num, vmax[j], 1e-9)) return QString("joint %1 velocity %2 at t=%3").arg(j).arg(v_num).arg(t);
      if (!within(a_num, amax[j], 1e-6)) return QString("joint %1 acceleration %2 at t=%3").arg(j).arg(a_num).arg(t);
      if (!within(cur.velocity[j], vmax[j], 0) || !within(cur.acceleration[j], amax[j], 0))
        return QString("joint %1 reports beyond its limits at t=%2").arg(j).arg(t);
      // Continuity: a velocity jump or a reported velocity that is not the derivative shows here.
      if (!within(next.velocity[j] - cur.velocity[j], amax[j] * kStep, 1e-9))
        return QString("joint %1 velocity jumps at t=%2").arg(j).arg(t);
      const double v_central = (next.position[j] - prev.position[j]) / (2 * kStep);
      if (t >= kStep && t + kStep <= duration && !within(v_central - cur.velocity[j], amax[j] * kStep, 1e-8))
        return QString("joint %1 reported velocity is not the derivative at t=%2").arg(j).arg(t);
    }
    // On the straight segment between the waypoints that bracket t.
    const auto after = std::upper_bound(wt.begin(), wt.end(), std::min(t, duration));
    const auto i = static_cast<std::size_t>(after - wt.begin()) - 1;
    const double off = i + 1 < path.size() ? distance_to_segment(cur.position, path[i], path[i + 1])
                                           : distance_to_segment(cur.position, path[i], path[i]);
    if (off > kOnSegment) return QString("%1 off segment %2 at t=%3").arg(off).arg(i).arg(t);
    prev = cur;
    cur = next;
  }
  return {};
}

// A single-joint-limited straight move of path length L at peak speed v and acceleration a.
double trapezoid_time(double L, double v, double a) {
  return L >= v * v / a ? L / v + v / a : 2 * std::sqrt(L / a);
}

Joints joints(double q0, double q1, double q2, double q3, double q4, double q5) {
  return {q0, q1, q2, q3, q4, q5};
}

}  // namespace

class TestRobotTrajectory : public QObject {
  Q_OBJECT

 private slots:
  void ur5eDefaults() {
    const auto l = ur5e_dynamics_limits();
    for (std::size_t j = 0; j < kUrJoints; ++j) QCOMPARE(l.max_velocity[j], kPi);
    QCOMPARE(l.max_acceleration, joints(4, 4, 4, 6, 6, 6));
  }

  void singlePointIsZeroDuration() {
    const std::vector<Joints> path{joints(0.1, -1, 2, 0, 0.5, -3)};
    const auto traj = time_parameterise(path, ur5e_dynamics_limits());
    QCOMPARE(traj.duration(), 0.0);
    QCOMPARE(traj.knots().size(), std::size_t{1});
    for (double t : {-1.0, 0.0, 1.0}) {
      const auto p = traj.sample(t);
      QCOMPARE(p.position, path[0]);
      QVERIFY(is_zero(p.velocity) && is_zero(p.acceleration));
    }
    // Only duplicates: still one point.
    const std::vector<Joints> same(3, path[0]);
    const auto dup = time_parameterise(same, ur5e_dynamics_limits());
    QCOMPARE(dup.duration(), 0.0);
    QCOMPARE(dup.waypoint_times(), std::vector<double>(3, 0.0));
  }

  void trapezoidOnOneJoint() {
    // 3 rad at π rad/s, 4 rad/s²: the ramps cover π²/4 ≈ 2.47 rad < 3, so it cruises.
    const std::vector<Joints> path{Joints{}, joints(3, 0, 0, 0, 0, 0)};
    const auto traj = time_parameterise(path, ur5e_dynamics_limits());
    QVERIFY(std::abs(traj.duration() - (3 / kPi + kPi / 4)) < 1e-12);
    QVERIFY(std::abs(traj.sample(traj.duration() / 2).velocity[0] - kPi) < 1e-12);
    QVERIFY(std::abs(traj.sample(0.1).acceleration[0] - 4) < 1e-12);
    const QString v = violations(traj, path, ur5e_dynamics_limits());
    QVERIFY2(v.isEmpty(), qPrintable(v));
  }

  void triangleOnOneJoint() {
    // 1 rad at 4 rad/s² never reaches π rad/s: 2·√(1/4) = 1 s, peak 2 rad/s at the middle.
    const std::vector<Joints> path{Joints{}, joints(0, 0, -1, 0, 0, 0)};
    const auto traj = time_parameterise(path, ur5e_dynamics_limits());
    QVERIFY(std::abs(traj.duration() - 1.0) < 1e-12);
    QVERIFY(std::abs(traj.sample(0.5).velocity[2] + 2) < 1e-12);
    const QString v = violations(traj, path, ur5e_dynamics_limits());
    QVERIFY2(v.isEmpty(), qPrintable(v));
  }

  void slowestJointSetsTheDurationOthersScale() {
    // Shoulder 2 rad, wrist 3 -1 rad: the shoulder (more distance, lower acceleration) limits;
    // 2 rad < π²/4 so a triangle of 2·√(2/4) = √2 s, the wrist at half the shoulder's speed.
    {
      const std::vector<Joints> path{Joints{}, joints(2, 0, 0, -1, 0, 0)};
      const auto traj = time_parameterise(path, ur5e_dynamics_limits());
      QVERIFY(std::abs(traj.duration() - std::sqrt(2.0)) < 1e-12);
      const auto mid = traj.sample(traj.duration() / 2);
      QVERIFY(std::abs(mid.velocity[3] + 0.5 * mid.velocity[0]) < 1e-12);
      QVERIFY(std::abs(mid.velocity[0] - 4 * std::sqrt(2.0) / 2) < 1e-12);
    }
    // Base 1 rad, wrist 3 2 rad: the wrist limits (6 rad/s² over 2 rad beats 4 over 1), and
    // 2 rad > π²/6 so a trapezoid of 2/π + π/6.
    {
      const std::vector<Joints> path{Joints{}, joints(1, 0, 0, 0, 0, 2)};
      const auto traj = time_parameterise(path, ur5e_dynamics_limits());
      QVERIFY(std::abs(traj.duration() - trapezoid_time(2, kPi, 6)) < 1e-12);
      QVERIFY(std::abs(traj.duration() - (2 / kPi + kPi / 6)) < 1e-12);
    }
    // Velocity limited by one joint and acceleration by another: each sets its part.
    {
      JointDynamicsLimits l = ur5e_dynamics_limits();
      l.max_velocity = joints(1, 10, 10, 10, 10, 10);
      l.max_acceleration = joints(10, 1, 10, 10, 10, 10);
      const std::vector<Joints> path{Joints{}, joints(4, 4, 0, 0, 0, 0)};
      const auto traj = time_parameterise(path, l);
      QVERIFY(std::abs(traj.duration() - trapezoid_time(4, 1, 1)) < 1e-12);  // 4/1 + 1/1 = 5 s
      const QString v = violations(traj, path, l);
      QVERIFY2(v.isEmpty(), qPrintable(v));
    }
  }

  void jointsAreSynchronised() {
    const Joints a = joints(0.3, -1.2, 2.0, -0.4, 1.0, 0.0);
    const Joints b = joints(-1.7, -0.2, 0.5, 2.6, 1.1, -3.0);
    const std::vector<Joints> path{a, b};
    const auto traj = time_parameterise(path, ur5e_dynamics_limits());
    for (double t = 0; t <= traj.duration(); t += kStep) {
      const auto p = traj.sample(t);
      const double f0 = (p.position[0] - a[0]) / (b[0] - a[0]);
      for (std::size_t j = 1; j < kUrJoints; ++j)
        QVERIFY(std::abs((p.position[j] - a[j]) / (b[j] - a[j]) - f0) < 1e-12);
    }
    QCOMPARE(traj.sample(traj.duration()).position, b);
  }

  void stopsAtCornersAndReversals() {
    // A right angle, a reversal, and a bend of 1e-6 rad: anything not straight is a corner.
    const Joints a{}, b = joints(1, 0, 0, 0, 0, 0), c = joints(1, 1, 0, 0, 0, 0), e = joints(2, 1e-6, 0, 0, 0, 0);
    for (const auto& path :
         {std::vector<Joints>{a, b, c}, std::vector<Joints>{a, b, a}, std::vector<Joints>{a, b, e}}) {
      const auto traj = time_parameterise(path, ur5e_dynamics_limits());
      QVERIFY(is_zero(traj.sample(traj.waypoint_times()[1]).velocity));
      QVERIFY(std::abs(traj.duration() - 2 * trapezoid_time(1, kPi, 4)) < 1e-12);
      const QString v = violations(traj, path, ur5e_dynamics_limits());
      QVERIFY2(v.isEmpty(), qPrintable(v));
    }
  }

  void doesNotStopOnStraightRuns() {
    // A planner's interpolated states: collinear, unevenly spaced. Timed as one segment a→d.
    const Joints a = joints(0.5, -1, 0.2, 0, 1, 0), d = joints(-2.5, 1, 1.4, 0.6, -2, 3);
    std::vector<Joints> path{a};
    for (double f : {0.1, 0.45, 0.5, 0.9}) {
      Joints q;
      for (std::size_t j = 0; j < kUrJoints; ++j) q[j] = a[j] + f * (d[j] - a[j]);
      path.push_back(q);
    }
    path.push_back(d);
    const auto traj = time_parameterise(path, ur5e_dynamics_limits());
    const auto direct = time_parameterise(std::vector<Joints>{a, d}, ur5e_dynamics_limits());
    QVERIFY(std::abs(traj.duration() - direct.duration()) < 1e-9);
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
      QVERIFY(std::abs(traj.sample(traj.waypoint_times()[i]).velocity[0]) > 0.1);
    const QString v = violations(traj, path, ur5e_dynamics_limits());
    QVERIFY2(v.isEmpty(), qPrintable(v));
  }

  void duplicatesAreSkipped() {
    const Joints a{}, b = joints(1, 0.5, 0, 0, 0, 0), c = joints(0, 1, 0, 0, 0, 0);
    const std::vector<Joints> path{a, a, b, b, b, c, c};
    const auto traj = time_parameterise(path, ur5e_dynamics_limits());
    const auto plain = time_parameterise(std::vector<Joints>{a, b, c}, ur5e_dynamics_limits());
    QCOMPARE(traj.duration(), plain.duration());
    QCOMPARE(traj.knots().size(), plain.knots().size());
    const auto& wt = traj.waypoint_times();
    QCOMPARE(wt[0], wt[1]);
    QVERIFY(wt[2] == wt[3] && wt[3] == wt[4]);
    QCOMPARE(wt[5], wt[6]);
    const QString v = violations(traj, path, ur5e_dynamics_limits());
    QVERIFY2(v.isEmpty(), qPrintable(v));
  }

  void scalingSlowsDown() {
    const auto l = ur5e_dynamics_limits();
    // 10 rad of base, velocity halved: 10/(π/2) + (π/2)/4, at most twice the full-speed time.
    const std::vector<Joints> path{Joints{}, joints(10, 0, 0, 0, 0, 0)};
    const auto full = time_parameterise(path, l);
    const auto half = time_parameterise(path, l, 0.5);
    QVERIFY(std::abs(half.duration() - trapezoid_time(10, kPi / 2, 4)) < 1e-12);
    QVERIFY(half.duration() >= full.duration() && half.duration() <= 2 * full.duration());
    QVERIFY(std::abs(half.sample(half.duration() / 2).velocity[0] - kPi / 2) < 1e-12);
    // A triangle with a quarter of the acceleration takes exactly twice as long.
    const std::vector<Joints> short_path{Joints{}, joints(0.5, 0, 0, 0, 0, 0)};
    const auto quarter = time_parameterise(short_path, l, 1.0, 0.25);
    QVERIFY(std::abs(quarter.duration() - 2 * time_parameterise(short_path, l).duration()) < 1e-12);
    const QString v = violations(half, path, l, 0.5) + violations(quarter, short_path, l, 1.0, 0.25);
    QVERIFY2(v.isEmpty(), qPrintable(v));
  }

  void badInputThrows() {
    const auto l = ur5e_dynamics_limits();
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const std::vector<Joints> ok{Joints{}, joints(1, 0, 0, 0, 0, 0)};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, time_parameterise(std::vector<Joints>{}, l));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             time_parameterise(std::vector<Joints>{Joints{}, joints(0, nan, 0, 0, 0, 0)}, l));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             time_parameterise(std::vector<Joints>{joints(inf, 0, 0, 0, 0, 0)}, l));
    for (double bad : {0.0, -1.0, nan, inf}) {
      JointDynamicsLimits v = l, a = l;
      v.max_velocity[4] = bad;
      a.max_acceleration[1] = bad;
      QVERIFY_THROWS_EXCEPTION(std::invalid_argument, time_parameterise(ok, v));
      QVERIFY_THROWS_EXCEPTION(std::invalid_argument, time_parameterise(ok, a));
    }
    for (double bad : {0.0, -0.5, 1.5, nan}) {
      QVERIFY_THROWS_EXCEPTION(std::invalid_argument, time_parameterise(ok, l, bad));
      QVERIFY_THROWS_EXCEPTION(std::invalid_argument, time_parameterise(ok, l, 1.0, bad));
    }
  }

  void randomPaths() {
    const auto l = ur5e_dynamics_limits();
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      nesy::world::SeededRandom rng(seed);
      const int n = rng.between(2, 20);
      std::vector<Joints> path;
      for (int i = 0; i < n; ++i) {
        Joints q;
        if (!path.empty() && rng.chance(0.1)) {
          q = path.back();  // a duplicate
        } else if (path.size() >= 2 && rng.chance(0.25)) {
          // Straight on, a random way beyond the last point: a collinear run.
          const Joints& p = path[path.size() - 2];
          const Joints& r = path.back();
          // Sometimes bent by up to 1e-5 rad, which is a corner and must stop.
          const double f = 0.1 + rng.real();
          const double bend = rng.chance(0.5) ? 1e-5 : 0.0;
          for (std::size_t j = 0; j < kUrJoints; ++j) q[j] = r[j] + f * (r[j] - p[j]) + bend * (2 * rng.real() - 1);
        } else {
          // Anywhere within ±π, sometimes only a small step away.
          const double reach = rng.chance(0.3) ? 0.05 : kPi;
          for (std::size_t j = 0; j < kUrJoints; ++j)
            q[j] = path.empty() || reach == kPi ? (2 * rng.real() - 1) * kPi
                                                : path.back()[j] + (2 * rng.real() - 1) * reach;
        }
        path.push_back(q);
      }
      const double vs = rng.chance(0.5) ? 1.0 : 0.3 + 0.7 * rng.real();
      const double as = rng.chance(0.5) ? 1.0 : 0.3 + 0.7 * rng.real();
      const auto traj = time_parameterise(path, l, vs, as);
      const QString v = violations(traj, path, l, vs, as);
      QVERIFY2(v.isEmpty(), qPrintable(QString("seed %1: %2").arg(seed).arg(v)));
      // Scaling never speeds up: full limits are at least as fast.
      QVERIFY(time_parameterise(path, l).duration() <= traj.duration() * (1 + 1e-12));
    }
  }
};

QTEST_APPLESS_MAIN(TestRobotTrajectory)
#include "tst_robot_trajectory.moc"
