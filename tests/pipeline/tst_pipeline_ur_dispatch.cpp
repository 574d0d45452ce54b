// Dispatch through the pipeline to two UR controllers (issue 10's bar), each a simulated
// controller on 127.0.0.1 (tests/support/fake_ur_controller.h): the stacking demo's approved
// dry run goes out segment by segment, confirmed, in order, and the arms end where the plan
// ends; a protective stop mid-run halts, leaves a complete log and a saveable session;
// nothing goes out without an approved dry run or after the trajectories changed.

#include <QtTest>
#include <algorithm>
#include <memory>
#include <string>

#include "exec/dispatch_steps.h"
#include "exec/workspace_box.h"
#include "session/session_file.h"
#include "support/fake_ur_controller.h"
#include "support/pipeline_test_helpers.h"

using namespace nesy;
using nesy::test::FakeUrController;
using nesy::test::FakeUrSettings;

namespace {

// A controller per arm, each starting where the dry run's first segment of its arm starts.
struct Cell {
  explicit Cell(const exec::ExecutionTrace& trace) {
    for (const exec::StartPose& start : exec::start_poses(trace)) {
      FakeUrSettings settings;
      std::copy(start.q.begin(), start.q.end(), settings.initial_q.begin());
      controllers[start.arm] = std::make_unique<FakeUrController>(settings);
    }
  }
  [[nodiscard]] pipeline::PipelineSettings::UrCell ur_cell() const {
    pipeline::PipelineSettings::UrCell cell;
    for (const auto& [arm, fake] : controllers)
      cell.arms[arm] = exec::UrEndpoint{"127.0.0.1", fake->script_port(), fake->rtde_port()};
    cell.dispatch.script.speed_scaling = 1.0;  // the test's time; the default is 0.25
    return cell;
  }
  [[nodiscard]] std::size_t scripts() const {
    std::size_t n = 0;
    for (const auto& [arm, fake] : controllers) n += fake->scripts().size();
    return n;
  }
  std::map<std::string, std::unique_ptr<FakeUrController>> controllers;
};

// The stacking demo up to a dry run (approved when asked), dispatching to `cell` (or the
// simulated cell when null).
std::unique_ptr<pipeline::Pipeline> demo_on(const Cell* cell, bool approve) {
  pipeline::PipelineInput input = test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false));
  if (cell != nullptr) input.settings.ur_cell = cell->ur_cell();
  auto p = std::make_unique<pipeline::Pipeline>(std::move(input));
  if (!(p->perceive() && p->describe() && p->formulate() && p->check() && p->plan() && p->translate() &&
        p->check_code() && p->dry_run()))
    return nullptr;
  if (approve && !p->approve("operator")) return nullptr;
  return p;
}

std::size_t count_log(const session::Session& s, const std::string& kind) {
  return static_cast<std::size_t>(
      std::count_if(s.log.begin(), s.log.end(), [&](const session::LogEntry& e) { return e.kind == kind; }));
}

}  // namespace

class TestPipelineUrDispatch : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { test::shared_robot_model(); }

  // The bar's first item: every segment sent, confirmed and in order; the arms end at the
  // plan's last waypoints and the world is the goal.
  void stackingDemoReachesItsGoal() {
    // The dry run is deterministic: a first pipeline gives the trace the cell starts from.
    const auto probe = demo_on(nullptr, false);
    QVERIFY(probe != nullptr);
    Cell cell(*probe->dry_run_trace());
    const auto p = demo_on(&cell, true);
    QVERIFY(p != nullptr);
    const exec::ExecutionTrace& trace = *p->dry_run_trace();
    QVERIFY(p->dispatch());
    const session::Session& s = p->session();
    QVERIFY2(s.attempts.back().failure.empty(), s.attempts.back().failure_message.c_str());
    QVERIFY(s.goal_reached);
    QVERIFY(s.final_world.has_value());
    // Every step went out once, to its arm, and was confirmed.
    const std::vector<exec::DispatchStep> order = exec::dispatch_steps(trace);
    QCOMPARE(cell.scripts(), order.size());
    QCOMPARE(count_log(s, "sent"), order.size());
    QCOMPARE(count_log(s, "confirmed"), order.size());
    for (const auto& [arm, fake] : cell.controllers) {
      const auto mine =
          std::count_if(order.begin(), order.end(), [&](const exec::DispatchStep& d) { return d.arm == arm; });
      QCOMPARE(fake->programs().size(), static_cast<std::size_t>(mine));
      for (const auto& program : fake->programs())
        QCOMPARE(static_cast<int>(program.outcome), static_cast<int>(test::ProgramOutcome::Finished));
      // Where the plan leaves the arm.
      const exec::TimedSegment* last = nullptr;
      for (const exec::TimedSegment& seg : trace.segments)
        if (seg.arm == arm) last = &seg;
      QVERIFY(last != nullptr);
      const auto q = fake->state().actual_q;
      for (std::size_t j = 0; j < 6; ++j) QVERIFY(std::abs(q[j] - last->motion.waypoints.back()[j]) < 0.01);
    }
    // The log holds each script whole: the first sent one is a program with movej.
    const auto sent =
        std::find_if(s.log.begin(), s.log.end(), [](const session::LogEntry& e) { return e.kind == "sent"; });
    QVERIFY(sent->text.find("def nesy_") != std::string::npos);
    QVERIFY(sent->text.find("movej(") != std::string::npos);
    QVERIFY(s.attempts.back().artifact.find("UR controllers") != std::string::npos);
  }

  // A protective stop on the left arm's second motion: both arms halt, nothing more is
  // sent, the failure is the driver's, the log has every script and the stop, the world is
  // where the arms got, and the session saves and reads back equal.
  void protectiveStopHaltsAndTheSessionSaves() {
    const auto probe = demo_on(nullptr, false);
    QVERIFY(probe != nullptr);
    Cell cell(*probe->dry_run_trace());
    const auto p = demo_on(&cell, true);
    QVERIFY(p != nullptr);
    const std::string arm = p->dry_run_trace()->segments.front().arm;
    cell.controllers.at(arm)->inject({test::FaultKind::ProtectiveStop, 2, 0.05, 0.5, {}});
    QVERIFY(!p->dispatch());
    const session::Session& s = p->session();
    QCOMPARE(s.attempts.back().stage, std::string("dispatch"));
    QCOMPARE(s.attempts.back().failure, std::string("exec.fault"));
    QVERIFY2(s.attempts.back().failure_message.find("PROTECTIVE_STOP") != std::string::npos,
             s.attempts.back().failure_message.c_str());
    QVERIFY(!s.goal_reached);
    QVERIFY(s.final_world.has_value());
    const std::size_t received = cell.scripts();
    // Sent = what the controllers received; stops are logged too.
    QCOMPARE(count_log(s, "sent") + count_log(s, "stop"), received);
    QVERIFY(count_log(s, "stop") >= 1);
    QVERIFY(count_log(s, "fault") >= 1);
    QVERIFY(received < exec::dispatch_steps(*p->dry_run_trace()).size());
    const session::SessionLoad load = session::parse_session(session::write_session(s), "halted.nesy");
    QVERIFY2(load.ok(), load.error.c_str());
    QVERIFY(*load.session == s);
  }

  // The gate's workspace box: every waypoint of the demo's dry run is inside; an arm
  // stretched out level, turned away from the table, is not.
  void theWorkspaceBoxBoundsTheTool() {
    const auto p = demo_on(nullptr, false);
    QVERIFY(p != nullptr);
    const robot::RobotModel& model = *test::shared_robot_model();
    const exec::WorkspaceCheck check =
        exec::workspace_check(model, p->world().cell, exec::cell_workspace(p->world().cell));
    for (const exec::TimedSegment& seg : p->dry_run_trace()->segments)
      for (const robot::Joints& q : seg.motion.waypoints) {
        const auto why = check(seg.arm, q);
        QVERIFY2(!why, why ? why->c_str() : "");
      }
    int outside = 0;
    for (const double pan : {0.0, 1.5708, 3.1416, -1.5708}) {
      const auto why = check("left", robot::Joints{pan, 0, 0, 0, 0, 0});
      if (why) {
        ++outside;
        QVERIFY2(why->find("outside the workspace box") != std::string::npos, why->c_str());
      }
    }
    QVERIFY(outside >= 1);
    QVERIFY(check("middle", robot::Joints{}).has_value());
  }

  // Nothing is sent without an approved dry run, nor after an edit changed what was
  // approved (Pipeline::approval_hash also covers every trajectory's waypoints).
  void nothingGoesOutUnapproved() {
    const auto probe = demo_on(nullptr, false);
    QVERIFY(probe != nullptr);
    Cell cell(*probe->dry_run_trace());
    const auto p = demo_on(&cell, false);
    QVERIFY(p != nullptr);
    QVERIFY(!p->dispatch());
    QCOMPARE(p->session().attempts.back().failure, std::string(pipeline::kNotApproved));
    QVERIFY(p->approve("operator"));
    QVERIFY(p->dispatch_approved());
    // The same dry run again gives the same trajectories: still approved.
    QVERIFY(p->dry_run());
    QVERIFY(p->dispatch_approved());
    // A section recalibrated by 2 cm withdraws the approval (an edit before the dry run);
    // planned and dry-run again, the new trajectories were never approved.
    const world::TableSection& t1 = *p->world().cell.section("t1");
    QVERIFY(p->set_section_position("t1", t1.pose.position.x - 0.02, t1.pose.position.y).empty());
    QVERIFY(p->check() && p->plan() && p->check_code() && p->dry_run());
    QVERIFY(!p->dispatch_approved());
    QVERIFY(!p->dispatch());
    QCOMPARE(p->session().attempts.back().failure, std::string(pipeline::kNotApproved));
    QCOMPARE(cell.scripts(), std::size_t{0});
    QVERIFY(!p->session().final_world.has_value());  // nothing was executed
  }
};

QTEST_GUILESS_MAIN(TestPipelineUrDispatch)
#include "tst_pipeline_ur_dispatch.moc"
