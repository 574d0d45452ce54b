// exec::executed_timeline: which arm did each plan step, and when, read from a dry run's
// trace — here traces built by hand, so each rule is pinned: the arm whose gripper completes
// the step (closing for a pick, opening for a place), the one that puts a handed-over block
// down, the last segment's arm when no gripper event falls in the step, steps that only look
// (detect, grasp pose) left out, and a trace that stopped early giving only what it reached.
#include <QtTest>

#include "exec/plan_timeline.h"
#include "pddl/parse.h"

namespace exec = nesy::exec;

namespace {

nesy::pddl::Plan plan(const char* text) {
  nesy::pddl::Diagnostics diags;
  std::optional<nesy::pddl::Plan> p = nesy::pddl::parse_plan(text, "plan", diags);
  if (!p) qFatal("the test's plan does not parse");
  return *p;
}

// A primitive of the trace: `segments` motions of `arm` from `start`, one second each.
void primitive(exec::ExecutionTrace& trace, const std::string& name, double start, double end, std::size_t segments = 0,
               const std::string& arm = "left") {
  exec::PrimitiveStep step;
  step.primitive = name;
  step.first_segment = trace.segments.size();
  for (std::size_t i = 0; i < segments; ++i) {
    exec::TimedSegment s;
    s.arm = arm;
    s.start = start + static_cast<double>(i);
    trace.segments.push_back(s);
  }
  step.end_segment = trace.segments.size();
  step.end_time = end;
  trace.steps.push_back(step);
}

void gripper(exec::ExecutionTrace& trace, const std::string& arm, double time, bool closed) {
  trace.gripper.push_back({arm, time, closed, "red"});
}

}  // namespace

class TestPlanTimeline : public QObject {
  Q_OBJECT

 private slots:
  void eachStepOnTheArmWhoseGripperCompletesIt() {
    exec::ExecutionTrace t;
    primitive(t, "detect_object", 0, 0);
    primitive(t, "get_grasp_pose", 0, 0);
    primitive(t, "pick_up_object", 0, 4, 2, "right");
    gripper(t, "right", 2, true);
    primitive(t, "place_object", 4, 9, 3, "right");
    gripper(t, "right", 7, false);
    const auto steps = exec::executed_timeline(plan("(unstack red green)\n(putdown red t6)\n"), t);
    QCOMPARE(steps.size(), std::size_t{2});
    QCOMPARE(steps[0].plan_step, std::size_t{0});
    QCOMPARE(steps[0].trace_step, 2);  // the looks before it are not plan steps
    QCOMPARE(steps[0].arm, std::string("right"));
    QCOMPARE(steps[0].start, 0.0);
    QCOMPARE(steps[0].end, 4.0);
    QCOMPARE(steps[1].arm, std::string("right"));
    QCOMPARE(steps[1].start, 4.0);  // where the one before ended
    QCOMPARE(steps[1].end, 9.0);
  }

  void aHandOverIsTheArmThatPutsTheBlockDown() {
    exec::ExecutionTrace t;
    primitive(t, "pick_up_object", 0, 3, 1, "left");
    gripper(t, "left", 1, true);
    // The place: the left arm hands over (the right closes, the left opens), then the right
    // arm puts it down.
    primitive(t, "place_object", 3, 10, 4, "right");
    gripper(t, "right", 4, true);
    gripper(t, "left", 5, false);
    gripper(t, "right", 9, false);
    const auto steps = exec::executed_timeline(plan("(pickup red t1)\n(putdown red t6)\n"), t);
    QCOMPARE(steps.size(), std::size_t{2});
    QCOMPARE(steps[0].arm, std::string("left"));
    QCOMPARE(steps[1].arm, std::string("right"));
  }

  void withoutAGripperEventTheLastSegmentsArm() {
    exec::ExecutionTrace t;
    primitive(t, "pick_up_object", 0, 2, 2, "left");
    t.segments.back().arm = "right";
    const auto steps = exec::executed_timeline(plan("(pickup red t1)\n"), t);
    QCOMPARE(steps.size(), std::size_t{1});
    QCOMPARE(steps[0].arm, std::string("right"));
  }

  void aFailedOrMissingStepIsNotShown() {
    exec::ExecutionTrace t;
    primitive(t, "pick_up_object", 0, 2, 1, "left");
    gripper(t, "left", 1, true);
    primitive(t, "place_object", 2, 3, 1, "left");
    t.steps.back().failure_code = "motion.ik";
    const auto steps = exec::executed_timeline(plan("(pickup red t1)\n(putdown red t6)\n(pickup green t2)\n"), t);
    QCOMPARE(steps.size(), std::size_t{1});  // the failed place and the step never reached
    QCOMPARE(steps[0].plan_step, std::size_t{0});
  }

  void planAndTraceStepsMapBothWays() {
    // A move between the pick and the place: trace steps 0 (pick), 1 (move), 2 (place).
    exec::ExecutionTrace t;
    primitive(t, "pick_up_object", 0, 2, 1, "left");
    primitive(t, "move_to", 2, 3, 1, "left");
    primitive(t, "place_object", 3, 4, 1, "left");
    const auto steps = exec::executed_timeline(plan("(pickup red t1)\n(putdown red t6)\n(pickup green t2)\n"), t);
    QCOMPARE(exec::trace_step_of(steps, 0), 0);
    QCOMPARE(exec::trace_step_of(steps, 1), 2);
    QCOMPARE(exec::trace_step_of(steps, 2), -1);  // not reached
    QCOMPARE(exec::trace_step_of(steps, -1), -1);
    QCOMPARE(exec::plan_step_at(steps, -1), -1);
    QCOMPARE(exec::plan_step_at(steps, 0), 0);
    QCOMPARE(exec::plan_step_at(steps, 1), 0);  // the move after the pick: still step 0's
    QCOMPARE(exec::plan_step_at(steps, 2), 1);
    QCOMPARE(exec::plan_step_at(steps, 9), 1);
  }
};

QTEST_MAIN(TestPlanTimeline)
#include "tst_plan_timeline.moc"
