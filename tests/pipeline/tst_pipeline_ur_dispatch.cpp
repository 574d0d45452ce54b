// Dispatch through the pipeline to two UR controllers (issue 10's bar), each a simulated
// controller on 127.0.0.1 (tests/support/fake_ur_controller.h): the stacking demo's approved
// dry run goes out segment by segment, confirmed, in order, and the arms end where the plan
// ends; every fault at every segment of the demo halts both arms within 100 ms of becoming
// observable, sends nothing further, leaves a complete log and a saveable session, and hands
// the pipeline the observed state, from which it replans and — approved — reaches the goal;
// nothing goes out without an approved dry run or after the trajectories changed.

#include <QtTest>
#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "exec/dispatch_steps.h"
#include "exec/urscript.h"
#include "exec/workspace_box.h"
#include "robot/joint_math.h"
#include "session/session_file.h"
#include "support/fake_ur_controller.h"
#include "support/pipeline_test_helpers.h"

using namespace nesy;
using nesy::test::FakeUrController;
using nesy::test::FakeUrSettings;
using nesy::test::Fault;
using nesy::test::FaultKind;
using Clock = std::chrono::steady_clock;

Q_DECLARE_METATYPE(nesy::test::FaultKind)

namespace {

// The fault matrix runs the 46-s demo some two hundred times: the controllers' clocks run
// this much faster than the wall clock (the driver's allowances are on the controller's
// clock; its polling, RTDE's rate and the halt latency stay wall-clock).
constexpr double kTimeScale = 40;
// A slowed arm's speed: even the shortest segment (~0.1 s) overruns its allowance.
constexpr double kSlowFactor = 0.01;

// A controller per arm, each starting where the dry run's first segment of its arm starts.
struct Cell {
  explicit Cell(const exec::ExecutionTrace& trace, double time_scale = 1) : scale(time_scale) {
    for (const exec::StartPose& start : exec::start_poses(trace)) {
      FakeUrSettings settings;
      std::copy(start.q.begin(), start.q.end(), settings.initial_q.begin());
      settings.time_scale = time_scale;
      controllers[start.arm] = std::make_unique<FakeUrController>(settings);
    }
  }
  [[nodiscard]] pipeline::PipelineSettings::UrCell ur_cell() const {
    pipeline::PipelineSettings::UrCell cell;
    for (const auto& [arm, fake] : controllers)
      cell.arms[arm] = exec::UrEndpoint{"127.0.0.1", fake->script_port(), fake->rtde_port()};
    cell.dispatch.script.speed_scaling = 1.0;  // the test's time; the default is 0.25
    // The margins are for the script's way over the socket and the controller's reading it:
    // wall time, which a fast controller clock multiplies. A step may take 1.5× its expected
    // time plus 0.15 s of wall time (kSlowFactor overruns that on every segment), and a
    // program too short for RTDE to see it play counts as run 0.05 s of wall time after its
    // expected end (which must come before the step's allowance runs out).
    cell.dispatch.timeout_factor = 1.5;
    cell.dispatch.timeout_margin = 0.15 * scale;
    cell.dispatch.unobserved_run_allowance = 0.05 * scale;
    return cell;
  }
  [[nodiscard]] std::size_t scripts() const {
    std::size_t n = 0;
    for (const auto& [arm, fake] : controllers) n += fake->scripts().size();
    return n;
  }
  [[nodiscard]] FakeUrController& of(const std::string& arm) const { return *controllers.at(arm); }
  void clear_faults() const {
    for (const auto& [arm, fake] : controllers) fake->clear_faults();
  }
  double scale = 1;
  std::map<std::string, std::unique_ptr<FakeUrController>> controllers;
};

// Arms a fault on one controller once the dispatch has confirmed `after` steps (the fake
// then fires it at the first movej of that arm's next program: the segment under test).
class FaultAfterConfirmations : public pipeline::Observer {
 public:
  FaultAfterConfirmations(FakeUrController& target, Fault fault, std::size_t after)
      : target_(target), fault_(fault), after_(after) {
    if (after_ == 0) target_.inject(fault_);
  }
  void log(const session::LogEntry& entry) override {
    if (entry.kind == "confirmed" && ++confirmed_ == after_) target_.inject(fault_);
  }

 private:
  FakeUrController& target_;
  Fault fault_;
  std::size_t after_;
  std::size_t confirmed_ = 0;
};

// The stacking demo up to a dry run (approved when asked), dispatching to `cell` (or the
// simulated cell when null).
std::unique_ptr<pipeline::Pipeline> demo_on(const Cell* cell, bool approve, pipeline::Observer* observer = nullptr) {
  pipeline::PipelineInput input = test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false));
  if (cell != nullptr) input.settings.ur_cell = cell->ur_cell();
  input.observer = observer;
  // A quarter of the D455's pixels: what the camera sees matters here only as far as the
  // perception cross-check, and the fault matrix looks some four hundred times.
  input.settings.camera.width = 640;
  input.settings.camera.height = 360;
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

const session::Attempt& last_dispatch_attempt(const session::Session& s) {
  const auto it = std::find_if(s.attempts.rbegin(), s.attempts.rend(),
                               [](const session::Attempt& a) { return a.stage == nesy::session::Stage::Dispatch; });
  if (it == s.attempts.rend()) throw std::logic_error("no dispatch attempt");
  return *it;
}

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Every attempt's stage, failure and message: what a failed check prints.
std::string attempts_text(const session::Session& s) {
  std::string out;
  for (const session::Attempt& a : s.attempts)
    out += "\n  " + std::string(nesy::session::to_string(a.stage)) + (a.backend.empty() ? "" : " [" + a.backend + "]") +
           ": " + (a.failure.empty() ? std::string("ok") : a.failure + " " + a.failure_message);
  return out + "\nproblem:\n" + s.problem + "\nprogram:\n" + s.program;
}

bool is_stop(const std::string& script) {
  return script.rfind("stopj(", 0) == 0;
}

// The dry run's first motion of each arm starts where the arm was last seen.
bool starts_where_seen(const exec::ExecutionTrace& trace, const std::map<std::string, robot::Joints>& seen,
                       std::string& why) {
  for (const exec::StartPose& start : exec::start_poses(trace)) {
    const auto it = seen.find(start.arm);
    if (it == seen.end()) continue;
    const double off = robot::max_abs_difference(start.q, it->second);
    if (off > 1e-6) {
      why = start.arm + " arm's first segment starts " + std::to_string(off) + " rad away from where it stands";
      return false;
    }
  }
  return true;
}

}  // namespace

class TestPipelineUrDispatch : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    test::shared_robot_model();
    // The dry run is deterministic: this one gives the trace the controllers start from and
    // the order its steps go out in.
    probe_ = demo_on(nullptr, false);
    QVERIFY(probe_ != nullptr);
    order_ = exec::dispatch_steps(*probe_->dry_run_trace());
  }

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
    // The approval is spent: the same trajectories never go out twice.
    QVERIFY(!p->dispatch_approved());
    QVERIFY(!p->dispatch());
    QCOMPARE(s.attempts.back().failure, std::string(pipeline::kNotApproved));
    QCOMPARE(cell.scripts(), order.size());
  }

  // A protective stop on the first arm's second motion, while it carries a block: both
  // arms halt, nothing more is sent, the failure is the driver's, the log has every script
  // and the stop, the session saves and reads back equal. The pipeline takes the cell as
  // observed — the block in the gripper, the arms where they stopped — and replans; once the
  // stop is cleared and the new dry run approved, the dispatch goes on to the goal.
  void aProtectiveStopHandsOnTheObservedState() {
    const exec::ExecutionTrace& probe = *probe_->dry_run_trace();
    Cell cell(probe, kTimeScale);
    // The first segment after the first grasp: the block is held while it moves.
    const std::size_t grasp = static_cast<std::size_t>(
        std::find_if(order_.begin(), order_.end(),
                     [](const exec::DispatchStep& d) { return d.kind == exec::DispatchStep::Kind::Gripper; }) -
        order_.begin());
    QVERIFY(grasp + 1 < order_.size());
    QVERIFY(order_[grasp + 1].kind == exec::DispatchStep::Kind::Segment);
    const std::string arm = order_[grasp + 1].arm;
    FaultAfterConfirmations observer(cell.of(arm), {FaultKind::ProtectiveStop, 1, 0.05, 0.5, {}}, grasp + 1);
    const auto p = demo_on(&cell, true, &observer);
    QVERIFY(p != nullptr);
    QVERIFY(!p->dispatch());
    const session::Session& s = p->session();
    const session::Attempt& dispatch = last_dispatch_attempt(s);
    QCOMPARE(dispatch.failure, std::string("exec.fault"));
    QVERIFY2(dispatch.failure_message.find("PROTECTIVE_STOP") != std::string::npos, dispatch.failure_message.c_str());
    QVERIFY2(dispatch.failure_message.find("waits for approval") != std::string::npos,
             dispatch.failure_message.c_str());
    QVERIFY(!s.goal_reached);
    QVERIFY(s.final_world.has_value());
    const std::size_t received = cell.scripts();
    QCOMPARE(count_log(s, "sent") + count_log(s, "stop"), received);
    QCOMPARE(count_log(s, "sent"), grasp + 2);
    QVERIFY(count_log(s, "stop") >= 1);
    QVERIFY(count_log(s, "fault") >= 1);

    // The observed state: the grasped block is held by that arm; the arms where they stand.
    const world::World& now = p->world();
    const exec::GripperEvent& grasped = probe.gripper[order_[grasp].index];
    QVERIFY(grasped.closed);
    const world::Block* held = now.held_by(grasped.arm);
    QVERIFY(held != nullptr);
    QCOMPARE(held->id, grasped.block);
    for (const auto& [id, fake] : cell.controllers) {
      QVERIFY2(p->arm_joints().count(id) == 1, id.c_str());
      const auto q = fake->state().actual_q;
      robot::Joints actual;
      std::copy(q.begin(), q.end(), actual.begin());
      QVERIFY2(robot::max_abs_difference(actual, p->arm_joints().at(id)) < 1e-6, id.c_str());
    }
    // Replanned from it: a problem written from the observation, checked, planned, a new
    // program dry-run from the arms' joints, waiting for the operator.
    const auto observed = std::find_if(s.attempts.begin(), s.attempts.end(), [](const session::Attempt& a) {
      return a.stage == nesy::session::Stage::Formulate && a.backend == "pipeline (observed state)";
    });
    QVERIFY(observed != s.attempts.end());
    QVERIFY2(observed->feedback.find("the dispatch stopped after step") != std::string::npos,
             observed->feedback.c_str());
    QVERIFY(s.problem.find("(holding " + grasped.block + ")") != std::string::npos);
    QCOMPARE(s.attempts.back().failure, std::string(pipeline::kNotApproved));
    QVERIFY(p->dry_run_trace().has_value());
    QVERIFY(!p->dispatch_approved());
    std::string why;
    QVERIFY2(starts_where_seen(*p->dry_run_trace(), p->arm_joints(), why), why.c_str());

    // Saved mid-recovery and read back: equal.
    const session::SessionLoad load = session::parse_session(session::write_session(s), "halted.nesy");
    QVERIFY2(load.ok(), load.error.c_str());
    QVERIFY(*load.session == s);

    // The operator clears the stop at the pendant, approves the new dry run, dispatches.
    cell.clear_faults();
    QVERIFY(p->approve("operator"));
    QVERIFY2(p->dispatch(), last_dispatch_attempt(p->session()).failure_message.c_str());
    QVERIFY(p->session().goal_reached);
    for (const auto& [id, fake] : cell.controllers) {
      const exec::TimedSegment* last = nullptr;
      for (const exec::TimedSegment& seg : p->dry_run_trace()->segments)
        if (seg.arm == id) last = &seg;
      if (last == nullptr) continue;
      const auto q = fake->state().actual_q;
      for (std::size_t j = 0; j < 6; ++j) QVERIFY(std::abs(q[j] - last->motion.waypoints.back()[j]) < 0.01);
    }
  }

  // The bar's second item: each fault at each segment of the demo. Both arms halt within
  // 100 ms of the fault becoming observable (measured at the controllers: when each got its
  // stopj), nothing further goes out, the log has every script, confirmation, stop and the
  // fault, the session saves and reads back equal, and the pipeline holds the observed
  // state (and a new dry run from it, when the blocks' places are known).
  void everyFaultAtEverySegment_data() {
    QTest::addColumn<FaultKind>("kind");
    QTest::addColumn<int>("segment");
    const std::pair<FaultKind, const char*> kinds[] = {{FaultKind::ProtectiveStop, "protective-stop"},
                                                       {FaultKind::EmergencyStop, "emergency-stop"},
                                                       {FaultKind::Disconnect, "disconnect"},
                                                       {FaultKind::SlowMotion, "slow-motion"},
                                                       {FaultKind::WrongFinalPosition, "wrong-final-position"},
                                                       {FaultKind::RefuseConnections, "refuse-connections"}};
    // NESY_FAULT_MATRIX_STRIDE=n runs every n-th segment (and the last) of each fault: the
    // sanitizer build sets 3 (CMakePresets.json), where a run costs several times a release
    // one; the release suite runs every segment. The rows run say so.
    const std::size_t segments = probe_->dry_run_trace()->segments.size();
    const std::size_t stride = std::max(1, qEnvironmentVariableIntValue("NESY_FAULT_MATRIX_STRIDE"));
    qInfo("fault matrix: of %zu segments, every %zu-th and the last, for each of %zu faults", segments, stride,
          std::size(kinds));
    for (const auto& [kind, name] : kinds)
      for (std::size_t k = 0; k < segments; ++k)
        if (k % stride == 0 || k + 1 == segments)
          QTest::newRow(QString("%1@%2").arg(name).arg(k).toUtf8().constData()) << kind << static_cast<int>(k);
  }
  void everyFaultAtEverySegment() {
    QFETCH(FaultKind, kind);
    QFETCH(int, segment);
    Cell cell(*probe_->dry_run_trace(), kTimeScale);
    std::size_t fault_step = 0;
    while (!(order_[fault_step].kind == exec::DispatchStep::Kind::Segment &&
             order_[fault_step].index == static_cast<std::size_t>(segment)))
      ++fault_step;
    const std::string arm = order_[fault_step].arm;
    FakeUrController& faulty = cell.of(arm);
    Fault fault;
    fault.kind = kind;
    fault.at_movej = 1;  // the first movej of the arm's next program: this segment's
    const bool mid_motion =
        kind == FaultKind::ProtectiveStop || kind == FaultKind::EmergencyStop || kind == FaultKind::Disconnect;
    fault.after_seconds = mid_motion ? 0.05 : 0.0;  // controller seconds into the motion
    fault.speed_factor = kSlowFactor;
    fault.offset = {0.05, 0, 0, 0, 0, 0};
    FaultAfterConfirmations observer(faulty, fault, fault_step);
    const auto p = demo_on(&cell, true, &observer);
    QVERIFY(p != nullptr);
    const bool ok = p->dispatch();
    const session::Session& s = p->session();
    QVERIFY(p->last_dispatch().has_value());
    const exec::DispatchResult& r = *p->last_dispatch();

    if (kind == FaultKind::RefuseConnections) {  // open links keep working
      QVERIFY2(ok, r.message.c_str());
      QVERIFY(faulty.state().refusing);
      QVERIFY(s.goal_reached);
      return;
    }
    QVERIFY(!ok);
    const exec::DispatchFault expected = kind == FaultKind::ProtectiveStop  ? exec::DispatchFault::ProtectiveStop
                                         : kind == FaultKind::EmergencyStop ? exec::DispatchFault::EmergencyStop
                                         : kind == FaultKind::Disconnect    ? exec::DispatchFault::Connection
                                         : kind == FaultKind::SlowMotion    ? exec::DispatchFault::Timeout
                                                                            : exec::DispatchFault::PositionMismatch;
    QVERIFY2(r.fault == expected, r.message.c_str());
    QCOMPARE(r.failed_step, static_cast<int>(fault_step));
    QCOMPARE(r.failed_segment, segment);
    QCOMPARE(r.steps_confirmed, fault_step);
    QCOMPARE(last_dispatch_attempt(s).failure, std::string(exec::kDispatchFaultCode));

    // Nothing further: each arm got the programs of the steps up to the faulty one, in
    // order, then only stops.
    std::map<std::string, std::size_t> stops;
    for (const auto& [id, fake] : cell.controllers) {
      std::vector<std::string> expected_names;
      for (std::size_t i = 0; i <= fault_step; ++i)
        if (order_[i].arm == id) expected_names.push_back("def " + exec::program_name(id, i) + "():");
      const auto scripts = fake->scripts();
      std::size_t programs = 0;
      for (const auto& script : scripts) {
        if (is_stop(script.text)) {
          ++stops[id];
          continue;
        }
        QVERIFY2(stops[id] == 0, ("a program after a stop on the " + id + " arm").c_str());
        QVERIFY(programs < expected_names.size());
        QVERIFY2(script.text.rfind(expected_names[programs], 0) == 0, script.text.c_str());
        ++programs;
      }
      QCOMPARE(programs, expected_names.size());
    }

    // Both arms halted within 100 ms of the fault being observable.
    Clock::time_point observable;
    if (mid_motion) {
      const auto fired = faulty.fired_faults();
      QCOMPARE(fired.size(), std::size_t{1});
      observable = fired.front().fired;
    } else if (kind == FaultKind::WrongFinalPosition) {
      const std::string name = exec::program_name(arm, fault_step);
      const auto programs = faulty.programs();
      const auto it = std::find_if(programs.begin(), programs.end(), [&](const auto& pr) { return pr.name == name; });
      QVERIFY(it != programs.end());
      observable = it->ended;
    } else {  // a timeout is observable when the allowance has run out on the arm's clock
      QVERIFY(r.fault_observed.has_value());
      observable = *r.fault_observed;
    }
    for (const auto& [id, fake] : cell.controllers) {
      if (kind == FaultKind::Disconnect && id == arm) continue;  // its link is gone: nothing can reach it
      const auto scripts = fake->scripts();
      const auto stop = std::find_if(scripts.begin(), scripts.end(), [](const auto& sc) { return is_stop(sc.text); });
      QVERIFY2(stop != scripts.end(), ("no stop reached the " + id + " arm").c_str());
      const double latency = seconds(stop->received - observable);
      QVERIFY2(latency >= -0.005 && latency <= 0.1,
               qPrintable(QString("the %1 arm's stop came %2 ms after the fault").arg(id.c_str()).arg(latency * 1e3)));
    }

    // The log is complete: every program and stop the arms received, every confirmation,
    // the fault.
    std::size_t received = 0, stopped = 0;
    for (const auto& [id, fake] : cell.controllers) received += fake->scripts().size();
    for (const auto& [id, n] : stops) stopped += n;
    QCOMPARE(count_log(s, "sent"), fault_step + 1);
    QCOMPARE(count_log(s, "sent") + stopped, received);
    QVERIFY(count_log(s, "stop") >= stopped);
    QCOMPARE(count_log(s, "confirmed"), fault_step);
    QVERIFY(count_log(s, "fault") >= 1);
    const session::SessionLoad load = session::parse_session(session::write_session(s), "fault.nesy");
    QVERIFY2(load.ok(), load.error.c_str());
    QVERIFY(*load.session == s);

    // The observed state is the pipeline's: the arms where RTDE last showed them, and a
    // new dry run from there when the blocks' places are known.
    for (const auto& [id, fake] : cell.controllers) QVERIFY2(p->arm_joints().count(id) == 1, id.c_str());
    if (kind != FaultKind::Disconnect) {  // a cut link's arm goes on moving unseen
      const auto q = faulty.state().actual_q;
      robot::Joints actual;
      std::copy(q.begin(), q.end(), actual.begin());
      QVERIFY(robot::max_abs_difference(actual, p->arm_joints().at(arm)) < 1e-6);
    }
    // Then one of three: a new dry run from there waits for approval; the blocks' places
    // are not known and the cell must be perceived again; or the replan was made and failed
    // where it should, at the dry run's motions (an arm stopped against a block cannot start
    // a motion from there), said in the dispatch's message.
    const std::string& message = last_dispatch_attempt(s).failure_message;
    const auto observed = std::find_if(s.attempts.begin(), s.attempts.end(), [](const session::Attempt& a) {
      return a.stage == nesy::session::Stage::Formulate && a.backend == "pipeline (observed state)";
    });
    if (message.find("waits for approval") != std::string::npos) {
      QVERIFY(observed != s.attempts.end());
      QVERIFY(p->dry_run_trace().has_value());
      std::string why;
      QVERIFY2(starts_where_seen(*p->dry_run_trace(), p->arm_joints(), why), why.c_str());
    } else if (message.find("perceive the cell again") != std::string::npos) {
      QVERIFY(!p->dry_run_trace().has_value());
    } else {
      const bool motion_failure = std::any_of(observed, s.attempts.end(), [](const session::Attempt& a) {
        return a.stage == nesy::session::Stage::DryRun && a.failure.rfind("motion.", 0) == 0;
      });
      if (observed == s.attempts.end() || !motion_failure) qInfo("%s", attempts_text(s).c_str());
      QVERIFY(observed != s.attempts.end());
      QVERIFY2(message.find("replanning from the observed state failed") != std::string::npos, message.c_str());
      QVERIFY2(motion_failure, message.c_str());
    }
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

 private:
  std::unique_ptr<pipeline::Pipeline> probe_;
  std::vector<exec::DispatchStep> order_;
};

QTEST_GUILESS_MAIN(TestPipelineUrDispatch)
#include "tst_pipeline_ur_dispatch.moc"
