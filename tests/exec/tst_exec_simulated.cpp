// core/exec simulated executor: the paper's scenes executed from their translated plans with
// real motions end in the goal, with a timed trajectory per arm that connects and a world
// after every primitive; a block carried across the table is handed over through the
// middle column; motion failures reach the program with their motion.* code and name the
// arm; symbolic mistakes stay code.primitive and change nothing; the motion benchmark's
// own bookkeeping (planned, 1 mm re-check, goal) on a few problems.

#include <QtTest>
#include <cmath>
#include <set>

#include "../script/script_test_helpers.h"
#include "bench/motion_benchmark.h"
#include "exec/cell_view.h"
#include "exec/simulated_executor.h"
#include "pddl/writer.h"
#include "perception/camera_geometry.h"
#include "perception/sim_camera.h"
#include "robot/robot_model.h"
#include "script/program.h"
#include "script/translator.h"
#include "support/robot_test_helpers.h"
#include "world/atoms.h"
#include "world/scene_file.h"

using namespace nesy;

namespace {

const robot::RobotModel& model() {
  return test::shipped_robot_model();
}
constexpr auto block = test::colour_block;

std::set<std::string> atom_strings(const world::World& w) {
  std::set<std::string> out;
  for (const pddl::Atom& a : world::to_atoms(w)) out.insert(pddl::to_pddl(a));
  return out;
}

// The trace's basic promises: one clock, segments of one arm connect end to start, every
// trajectory ends on its motion's last waypoint, the last step's world is the executor's.
void check_trace(const exec::SimulatedExecutor& ex, const world::World& initial) {
  const exec::ExecutionTrace& t = ex.trace();
  QVERIFY(!t.segments.empty());
  double clock = 0;
  std::map<std::string, robot::Joints> at;
  for (const world::Arm& a : initial.cell.arms) at[a.id] = ex.initial_joints(a.id);
  for (const exec::TimedSegment& s : t.segments) {
    QVERIFY(s.start >= clock - 1e-12);
    clock = s.end();
    const robot::Joints& first = s.motion.waypoints.front();
    for (std::size_t j = 0; j < robot::kUrJoints; ++j) {
      QVERIFY2(std::abs(first[j] - at[s.arm][j]) < 1e-9,
               qPrintable(QString("%1 %2 (%3) joint %4: %5 vs %6")
                              .arg(s.arm.c_str(), robot::to_string(s.motion.kind), s.motion.label.c_str())
                              .arg(j)
                              .arg(first[j])
                              .arg(at[s.arm][j])));
    }
    const robot::TrajectoryPoint end = s.trajectory.sample(s.trajectory.duration());
    QCOMPARE(end.position, s.motion.waypoints.back());
    at[s.arm] = s.motion.waypoints.back();
  }
  for (const auto& [arm, q] : at) {
    QCOMPARE(t.joints_at(arm, t.duration() + 1, ex.initial_joints(arm)), q);
    QCOMPARE(ex.joints(arm), q);
  }
  QVERIFY(!t.steps.empty());
  QCOMPARE(t.steps.back().world_after, ex.world());
}

}  // namespace

class TestExecSimulated : public QObject {
  Q_OBJECT

 private slots:
  void paperScenesReachTheirGoals_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("pickplace") << "pickplace";
    QTest::newRow("stack") << "stack";
    QTest::newRow("rearrange") << "rearrange";
  }
  void paperScenesReachTheirGoals() {
    QFETCH(QString, name);
    const std::string n = name.toStdString();
    const world::World w = test::scene_world(n);
    const pddl::Plan plan =
        test::plan_from_text(test::read_file(test::resource_path("domains/examples/" + n + ".plan")));
    const script::Translation t = script::translate_plan(w, plan);
    QVERIFY2(t.ok(), t.error.c_str());
    exec::SimulatedExecutor ex(w, model());
    const script::RunResult r = script::run_robot_program(t.program, ex, w.cell);
    QVERIFY2(r.ok(), r.error ? r.error->headline().c_str() : "");
    // The same program on the symbolic tracker: the plan's predicted final state.
    script::SymbolicBackend symbolic(w);
    QVERIFY(script::run_robot_program(t.program, symbolic, w.cell).ok());
    QCOMPARE(atom_strings(ex.world()), atom_strings(symbolic.world()));
    check_trace(ex, w);
    // The gripper closed once per pick and opened once per place, in that order per arm.
    std::size_t picks = 0;
    for (const pddl::PlanStep& s : plan.steps) picks += (s.action == "pickup" || s.action == "unstack") ? 1 : 0;
    std::size_t closes = 0;
    std::map<std::string, bool> closed;
    for (const exec::GripperEvent& g : ex.trace().gripper) {
      QVERIFY(closed[g.arm] != g.closed);
      closed[g.arm] = g.closed;
      closes += g.closed ? 1 : 0;
    }
    QVERIFY(closes >= picks);  // hand-overs add a close each
    for (const exec::PrimitiveStep& s : ex.trace().steps) QVERIFY(!s.failure_code);
    // Each step knows the program line that called it: that line calls that primitive.
    const QStringList lines = QString::fromStdString(t.program).split(QLatin1Char('\n'));
    for (const exec::PrimitiveStep& s : ex.trace().steps) {
      QVERIFY(s.line >= 1 && s.line <= lines.size());
      QVERIFY2(lines.at(s.line - 1).contains(QString::fromStdString("rw." + s.primitive)),
               qPrintable(lines.at(s.line - 1)));
    }
  }

  void blockCarriedAcrossIsHandedOver() {
    // t1 is the left arm's only; the basket the right arm's only.
    const world::World w = test::default_cell_with({block("red", world::Support::table("t1"))});
    exec::SimulatedExecutor ex(w, model());
    const script::RunResult r = script::run_robot_program(
        "bbox = rw.detect_object('red block')\n"
        "grasp = rw.get_grasp_pose('red block', bbox)\n"
        "rw.pick_up_object(grasp)\n"
        "rw.place_object(basket.copy())\n",
        ex, w.cell);
    QVERIFY2(r.ok(), r.error ? r.error->headline().c_str() : "");
    QCOMPARE(ex.world().block("red")->on, world::Support::table("basket"));
    const exec::PrimitiveStep& place = ex.trace().steps.back();
    QCOMPARE(place.primitive, std::string("place_object"));
    bool handed = false;
    for (const std::string& line : place.log)
      handed = handed || line.starts_with("hand-over: the left arm puts 'red' on t");
    QVERIFY2(handed, place.log.empty() ? "no log" : place.log.front().c_str());
    std::set<std::string> arms;
    for (std::size_t k = place.first_segment; k < place.end_segment; ++k) arms.insert(ex.trace().segments[k].arm);
    QCOMPARE(arms, (std::set<std::string>{"left", "right"}));
    check_trace(ex, w);
  }

  void motionFailuresCarryTheirCode() {
    const world::World w = test::scene_world("stack");  // blue on red on green at t2
    // The right arm asked to take a block from t1, which only the left arm reaches.
    world::World far = w;
    far.blocks = {block("red", world::Support::table("t1"))};
    exec::SimulatedExecutor ex(far, model());
    const script::RunResult r = script::run_robot_program(
        "bbox = rw.detect_object('red block')\n"
        "grasp = rw.get_grasp_pose('red block', bbox)\n"
        "rw.pick_up_object(grasp, arm='right')\n",
        ex, far.cell);
    QVERIFY(!r.ok());
    QVERIFY2(r.error->failure_code().starts_with("motion."), r.error->failure_code().c_str());
    QVERIFY2(r.error->message().find("right arm") != std::string::npos, r.error->message().c_str());
    QCOMPARE(r.error->line(), 3);
    QCOMPARE(ex.world(), far);  // nothing moved in the world
    QCOMPARE(ex.trace().steps.back().failure_code, r.error->failure_code());
  }

  void symbolicMistakesStayPrimitiveErrors() {
    const world::World w = test::scene_world("stack");
    exec::SimulatedExecutor ex(w, model());
    // Nothing stands on t5; and a pose 2 cm into the table under the top block.
    script::RunResult r = script::run_robot_program("rw.pick_up_object(t5.copy())\n", ex, w.cell);
    QVERIFY(!r.ok());
    QCOMPARE(r.error->failure_code(), std::string("code.primitive"));
    QVERIFY2(r.error->message().find("t5 is empty") != std::string::npos, r.error->message().c_str());
    r = script::run_robot_program(
        "bbox = rw.detect_object('blue block')\n"
        "rw.pick_up_object(rw.get_grasp_pose('blue block', bbox))\n"
        "p = t1.copy()\n"
        "p[2] -= 0.02\n"
        "rw.place_object(p)\n",
        ex, w.cell);
    QVERIFY(!r.ok());
    QCOMPARE(r.error->failure_code(), std::string("code.primitive"));
    QVERIFY2(r.error->message().find("too low") != std::string::npos, r.error->message().c_str());
    QVERIFY(ex.world().block("blue")->on.kind == world::Support::Kind::Held);  // still in the gripper
  }

  void armsAppearInTheCameraView() {
    // The camera shows the arms where the executor has them: parked outside the view, then
    // the gripper above t2 after taking the top block there.
    const world::World w = test::scene_world("stack");  // blue on red on green at t2
    exec::SimulatedExecutor ex(w, model());
    perception::SimulatedCamera camera;
    const auto shape_pixels = [&] {
      const perception::RenderedFrame f = camera.render(ex.world(), exec::robot_render_request(ex.collision_world()));
      const perception::CameraGeometry g(f.frame.intrinsics, f.frame.camera_pose);
      world::Vec3 above = w.cell.place_pose("t2")->position;
      above.z += 0.25;
      const auto p = g.pixel_of(above);
      if (!p) qFatal("t2 is out of the camera's view");
      const cv::Rect window(p->x - 20, p->y - 20, 41, 41);
      return cv::countNonZero(f.instances(window) == perception::kShapeInstance);
    };
    QCOMPARE(shape_pixels(), 0);
    const script::RunResult r = script::run_robot_program(
        "bbox = rw.detect_object('blue block')\n"
        "rw.pick_up_object(rw.get_grasp_pose('blue block', bbox))\n",
        ex, w.cell);
    QVERIFY2(r.ok(), r.error ? r.error->headline().c_str() : "");
    QVERIFY(shape_pixels() > 800);  // the gripper and wrist fill the window over t2
    const perception::RenderRequest request = exec::robot_render_request(ex.collision_world());
    QCOMPARE(request.held.size(), std::size_t{1});
    QVERIFY(request.held.contains("blue"));
    QVERIFY(request.shapes.size() > 20);
  }

  void benchmarkBookkeeping() {
    exec::MotionBenchmarkOptions o;
    o.kind = world::TaskKind::Rearrange;
    o.problems = 2;
    o.seed = 11;
    const exec::MotionBenchmarkResult r = exec::run_motion_benchmark(model(), test::blocksworld(), o);
    QCOMPARE(r.problems.size(), std::size_t{2});
    std::size_t steps = 0;
    for (const exec::MotionBenchmarkProblem& p : r.problems) steps += p.plan_steps;
    QCOMPARE(r.segments, steps);
    QCOMPARE(r.planned, r.segments);
    QCOMPARE(r.planning_ms.size(), r.planned);
    QVERIFY(r.failures.empty());
    QCOMPARE(r.verified, r.motions);
    QCOMPARE(r.verification_failures, std::size_t{0});
    QCOMPARE(r.goals_reached, std::size_t{2});
    QCOMPARE(r.final_states_exact, std::size_t{2});
    QVERIFY(r.median_ms > 0 && r.median_ms <= r.p95_ms && r.p95_ms <= r.max_ms);
    QVERIFY(r.mean_tcp_path_m > 0.1);
  }
};

QTEST_GUILESS_MAIN(TestExecSimulated)
#include "tst_exec_simulated.moc"
