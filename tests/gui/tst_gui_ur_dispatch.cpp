// The operator window dispatching to two UR controllers (issue 10), each a simulated
// controller on 127.0.0.1 (tests/support/fake_ur_controller.h), under -platform offscreen.
// The pipeline is built from the window's settings as nesyplan-operator builds it
// (OperatorSettings from an isolated QSettings, then build_pipeline_parts): the "ur"
// executor with both controllers' script and RTDE ports. The stacking demo is run through
// the action bar up to the dry run, approved and dispatched: the confirmation names both
// arms, both controllers receive their programs, the goal is reached. A protective stop on
// one arm mid-run halts both, and the window hands the operator a new dry run from the
// observed state, which — approved — reaches the goal. The operator's STOP during a
// dispatch halts both arms and says the cell must be perceived again.
#include <QAction>
#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "exec/dispatch_steps.h"
#include "exec/urscript.h"
#include "gui/gui_fixture.h"
#include "pipeline/pipeline_parts.h"
#include "session/attempt_queries.h"
#include "support/fake_ur_controller.h"
#include "support/pipeline_test_helpers.h"
#include "widgets/action_bar.h"
#include "widgets/action_registry.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/main_window.h"
#include "widgets/operator_controller.h"
#include "widgets/operator_settings.h"
#include "widgets/operator_status_bar.h"
#include "widgets/pipeline_controller.h"
#include "widgets/progress_panel.h"
#include "widgets/session_document.h"

using nesy::test::FakeUrController;
using nesy::test::FakeUrSettings;
using nesy::test::Fault;
using nesy::test::FaultKind;
using nesy::widgets::ActionId;
using nesy::widgets::AttemptsDock;
using nesy::widgets::OperatorSettings;
using nesy::widgets::PipelineController;
using nesy::widgets::SessionDocument;
namespace exec = nesy::exec;
namespace pipeline = nesy::pipeline;
namespace session = nesy::session;

namespace {

const char* const kGoal = nesy::test::kStackOnTheRight;
// A hang guard, not an expectation: each stage (a whole dispatch included) takes seconds.
constexpr int kStageTimeoutMs = 60000;
// The controllers' clocks run this much faster than the wall clock: the demo's programs,
// some three minutes at the default 25 % speed scaling, play in a few seconds.
constexpr double kTimeScale = 20;
const std::vector<std::string> kArms = {"left", "right"};

// Where each arm starts: its park pose, the first waypoint of a simulated dry run of the
// demo (the controller's default pose, a UR5e's usual home, puts the tool outside the
// cell's workspace box, which the dispatch's gate refuses).
using StartPoses = std::map<std::string, nesy::test::Joints6>;

StartPoses parkPoses(QString& error) {
  pipeline::Pipeline p(nesy::test::pipeline_input("stack", kGoal, nesy::test::simulated_llm(false)));
  if (!(p.perceive() && p.describe() && p.formulate() && p.check() && p.plan() && p.translate() && p.check_code() &&
        p.dry_run())) {
    error = QString::fromStdString(p.session().attempts.back().failure_message);
    return {};
  }
  StartPoses poses;
  for (const exec::StartPose& start : exec::start_poses(*p.dry_run_trace()))
    std::copy(start.q.begin(), start.q.end(), poses[start.arm].begin());
  return poses;
}

// One simulated controller per arm, at `start` (the pipeline reads it before the dry run
// and plans from there).
struct Arms {
  explicit Arms(const StartPoses& start) {
    for (const std::string& arm : kArms) {
      FakeUrSettings settings;
      settings.time_scale = kTimeScale;
      if (const auto it = start.find(arm); it != start.end()) settings.initial_q = it->second;
      fakes[arm] = std::make_unique<FakeUrController>(settings);
    }
  }
  [[nodiscard]] FakeUrController& of(const std::string& arm) const { return *fakes.at(arm); }
  // The address as the settings dialog takes it: host:script_port:rtde_port.
  [[nodiscard]] std::string address(const std::string& arm) const {
    return "127.0.0.1:" + std::to_string(of(arm).script_port()) + ":" + std::to_string(of(arm).rtde_port());
  }
  [[nodiscard]] std::size_t scripts() const {
    std::size_t n = 0;
    for (const auto& [arm, fake] : fakes) n += fake->scripts().size();
    return n;
  }
  void clearFaults() const {
    for (const auto& [arm, fake] : fakes) fake->clear_faults();
  }
  std::map<std::string, std::unique_ptr<FakeUrController>> fakes;
};

// The pipeline for a scene from the window's settings, as nesyplan-operator's factory builds
// it. One change: the driver's allowances are meant for delays on the wall clock (a script's
// way over the socket, the test machine's load), and a controller clock kTimeScale times
// faster would shrink them by that much; they are scaled back to their default wall time.
SessionDocument::ControllerFactory settingsFactory(QSettings& settings) {
  return [&settings](const nesy::world::Scene& scene, QString& error) -> std::unique_ptr<PipelineController> {
    OperatorSettings configured;
    configured.load(settings);
    pipeline::BuiltParts built = pipeline::build_pipeline_parts(configured.parts);
    if (!built.ok()) {
      error = QString::fromStdString(built.error.located());
      return nullptr;
    }
    built.input.scene = scene;
    if (auto& cell = built.input.settings.ur_cell) {
      exec::UrDispatchSettings& d = cell->dispatch;
      d.timeout_margin *= kTimeScale;
      d.unobserved_run_allowance *= kTimeScale;
    }
    return std::make_unique<PipelineController>(std::move(built.input));
  };
}

// One operator station: settings choosing the UR executor with both fakes' addresses (and
// the simulated LLM without faults), the window, its session document; every confirmation
// the window asks for is answered yes and kept.
struct Station : nesy::test::GuiStation {
  Station(const QString& dir, const Arms& arms) : GuiStation(dir, settingsFactory) {
    stageTimeoutMs = kStageTimeoutMs;
    OperatorSettings chosen;
    chosen.parts.sim_faults = "none";
    chosen.parts.executor = "ur";
    chosen.parts.left_controller = arms.address("left");
    chosen.parts.right_controller = arms.address("right");
    chosen.save(settings);
    settings.sync();
  }

  // The window on the stack scene, the confirmations answered through the wiring's hook.
  void start() {
    QVERIFY(document.start(nesy::test::shipped_scene("stack")));
    nesy::test::show_and_settle(window);
    document.wiring()->setConfirmation([this](session::Stage stage, const QString& text) {
      asked[stage].push_back(text);
      return true;
    });
  }

  // Goal, Describe, Formulate, Plan, Translate, Dry-run, each clean.
  void runToDryRun() {
    QLineEdit* goal = window.goalDock()->lineEdit();
    goal->setText(QString::fromLatin1(kGoal));
    // Enter goes on with the goal: Describe, nothing being described yet.
    QTest::keyClick(goal, Qt::Key_Return);
    QTRY_VERIFY_WITH_TIMEOUT(!controller().isBusy(), 300000);
    QCOMPARE(session().attempts.back().stage, nesy::session::Stage::Describe);
    for (const ActionId id : {ActionId::Formulate, ActionId::Plan, ActionId::Translate, ActionId::DryRun}) {
      click(id);
      if (QTest::currentTestFailed()) return;
      QVERIFY2(session().attempts.back().failure.empty(), session().attempts.back().failure_message.c_str());
    }
    QVERIFY(pipeline().dry_run_trace().has_value());
  }

  // start(), runToDryRun(), approve(): the dispatch waits for its button.
  void startToApproved() {
    start();
    if (QTest::currentTestFailed()) return;
    runToDryRun();
    if (QTest::currentTestFailed()) return;
    approve();
  }

  void approve() {
    const std::size_t before = asked[session::Stage::Approve].size();
    click(ActionId::Approve);
    QCOMPARE(asked[session::Stage::Approve].size(), before + 1);
    QCOMPARE(session().attempts.back().stage, nesy::session::Stage::Approve);
    QVERIFY(session().attempts.back().failure.empty());
    QVERIFY(pipeline().dispatch_approved());
    QVERIFY(action(ActionId::Dispatch)->isEnabled());
  }

  std::map<session::Stage, QStringList> asked;
};

std::size_t countLog(const session::Session& s, const std::string& kind) {
  return static_cast<std::size_t>(
      std::count_if(s.log.begin(), s.log.end(), [&kind](const session::LogEntry& e) { return e.kind == kind; }));
}

bool isStop(const std::string& script) {
  return script.rfind("stopj(", 0) == 0;
}

// After the first stop an arm was sent, only stops; and it was sent one. Empty when so.
std::string onlyStopsAfterTheFirst(const FakeUrController& fake) {
  const auto scripts = fake.scripts();
  const auto first =
      std::find_if(scripts.begin(), scripts.end(), [](const nesy::test::ReceivedScript& s) { return isStop(s.text); });
  if (first == scripts.end()) return "no stopj";
  for (auto it = first; it != scripts.end(); ++it)
    if (!isStop(it->text)) return "a program after the stop: " + it->text.substr(0, it->text.find('\n'));
  return {};
}

// Each arm stands where the trace's last segment of that arm ends.
void armsEndWhereTheTraceEnds(const Arms& arms, const exec::ExecutionTrace& trace) {
  for (const std::string& arm : kArms) {
    const exec::TimedSegment* last = nullptr;
    for (const exec::TimedSegment& seg : trace.segments)
      if (seg.arm == arm) last = &seg;
    if (last == nullptr) continue;
    const auto q = arms.of(arm).state().actual_q;
    for (std::size_t j = 0; j < 6; ++j) QVERIFY2(std::abs(q[j] - last->motion.waypoints.back()[j]) < 0.01, arm.c_str());
  }
}

}  // namespace

class TestGuiUrDispatch : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nesy::test::init_gui_suite();
    QString error;
    park_ = parkPoses(error);
    QVERIFY2(park_.size() == kArms.size(), qPrintable(error));
  }

  // The demo through the window to the goal: the settings reach the pipeline, the dry run
  // starts where the controllers say the arms are, Dispatch asks naming both controllers,
  // every step goes out and is confirmed, and the window says so.
  void stackingDemoDispatchedFromTheWindow() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Arms arms(park_);
    Station s(dir.path(), arms);
    s.start();
    if (QTest::currentTestFailed()) return;

    // The settings' executor and addresses, as the pipeline got them.
    const auto& cell = s.pipeline().settings().ur_cell;
    QVERIFY(cell.has_value());
    QCOMPARE(cell->arms.size(), std::size_t{2});
    for (const std::string& arm : kArms) {
      QVERIFY2(cell->arms.count(arm) == 1, arm.c_str());
      QCOMPARE(cell->arms.at(arm).host, std::string("127.0.0.1"));
      QCOMPARE(cell->arms.at(arm).script_port, arms.of(arm).script_port());
      QCOMPARE(cell->arms.at(arm).rtde_port, arms.of(arm).rtde_port());
    }

    s.runToDryRun();
    if (QTest::currentTestFailed()) return;
    // The dry run read both controllers and starts each arm where its controller has it.
    const exec::ExecutionTrace& trace = *s.pipeline().dry_run_trace();
    for (const exec::StartPose& start : exec::start_poses(trace)) {
      const auto q = arms.of(start.arm).state().actual_q;
      for (std::size_t j = 0; j < 6; ++j) QVERIFY2(std::abs(q[j] - start.q[j]) < 1e-6, start.arm.c_str());
    }
    QVERIFY(std::any_of(s.session().log.begin(), s.session().log.end(), [](const session::LogEntry& e) {
      return e.kind == "state" && e.text.find("read from its controller") != std::string::npos;
    }));
    QCOMPARE(arms.scripts(), std::size_t{0});  // nothing moves before the operator's go
    QVERIFY(!s.action(ActionId::Dispatch)->isEnabled());

    s.approve();
    if (QTest::currentTestFailed()) return;
    QSignalSpy logged(&s.controller(), &PipelineController::logEntry);
    s.click(ActionId::Dispatch);

    // Asked once, naming both arms at their host, script port and RTDE port.
    QCOMPARE(s.asked[session::Stage::Dispatch].size(), 1);
    const QString question = s.asked[session::Stage::Dispatch].front();
    for (const std::string& arm : kArms) {
      const QString where = QStringLiteral("%1 arm at 127.0.0.1:%2 (RTDE %3)")
                                .arg(QString::fromStdString(arm))
                                .arg(arms.of(arm).script_port())
                                .arg(arms.of(arm).rtde_port());
      QVERIFY2(question.contains(where), qPrintable(question + " lacks " + where));
    }
    QVERIFY2(!question.contains(QStringLiteral("simulated")), qPrintable(question));

    // Both controllers ran their programs, every one to its end; the arms end where the
    // plan ends; every step was sent and confirmed.
    const session::Session& done = s.session();
    QCOMPARE(done.attempts.back().stage, nesy::session::Stage::Dispatch);
    QVERIFY2(done.attempts.back().failure.empty(), done.attempts.back().failure_message.c_str());
    QVERIFY(done.goal_reached);
    QVERIFY(done.final_world.has_value());
    const std::size_t steps = exec::dispatch_steps(trace).size();
    for (const std::string& arm : kArms) {
      QVERIFY2(!arms.of(arm).scripts().empty(), arm.c_str());
      for (const auto& program : arms.of(arm).programs())
        QVERIFY2(program.outcome == nesy::test::ProgramOutcome::Finished, program.name.c_str());
    }
    QCOMPARE(arms.scripts(), steps);
    QCOMPARE(countLog(done, "sent"), steps);
    QCOMPARE(countLog(done, "confirmed"), steps);
    armsEndWhereTheTraceEnds(arms, trace);
    // The log reached the window while the dispatch ran, each script whole.
    int sentLive = 0;
    for (const QList<QVariant>& args : logged) {
      const auto entry = args.at(0).value<session::LogEntry>();
      if (entry.kind != "sent") continue;
      ++sentLive;
      QVERIFY2(entry.text.find("def nesy_") != std::string::npos, entry.text.c_str());
    }
    QCOMPARE(static_cast<std::size_t>(sentLive), steps);

    // The window: idle, the attempt listed as ok, the status says it is done.
    QVERIFY(!s.controller().isBusy());
    QVERIFY(!s.window.operatorStatusBar()->progressPanel()->isVisible());
    QTreeWidgetItem* row = nesy::test::attempt_row(s.window.attemptsDock(), done.attempts.back().number);
    QVERIFY(row != nullptr);
    QCOMPARE(row->text(AttemptsDock::StageColumn), QStringLiteral("dispatch"));
    QCOMPARE(row->text(AttemptsDock::OutcomeColumn), QStringLiteral("ok"));
    QCOMPARE(s.status(), QStringLiteral("Dispatch done: the goal is reached."));

    // The approval is spent: the trajectories start where the arms no longer are, so
    // Dispatch is not offered again, and a dispatch asked for anyway sends nothing.
    QVERIFY(!s.action(ActionId::Dispatch)->isEnabled());
    QVERIFY(!s.pipeline().dispatch_approved());
    QCOMPARE(arms.scripts(), steps);
    QVERIFY(s.session().goal_reached);
  }

  // A protective stop on one arm while it carries its first block: both arms halt, nothing
  // more is sent, the window shows the fault and is idle, and a new dry run from the
  // observed state waits for the operator; cleared at the pendant and approved in the
  // window, the dispatch goes on to the goal.
  void aProtectiveStopWaitsForTheOperator() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Arms arms(park_);
    Station s(dir.path(), arms);
    s.startToApproved();
    if (QTest::currentTestFailed()) return;

    // The target: the segment after the first grasp (the block is in the gripper). The
    // fault is armed while the arm runs the segment before the grasp; the fake fires it at
    // the first movej of that arm's next program with motions — the carrying segment.
    const std::vector<exec::DispatchStep> order = exec::dispatch_steps(*s.pipeline().dry_run_trace());
    const auto& gripper = s.pipeline().dry_run_trace()->gripper;
    std::size_t grasp = 0;
    while (grasp < order.size() &&
           !(order[grasp].kind == exec::DispatchStep::Kind::Gripper && gripper[order[grasp].index].closed))
      ++grasp;
    QVERIFY(grasp < order.size());
    const std::string arm = order[grasp].arm;
    std::size_t before = grasp, carry = grasp + 1;
    while (before > 0 && !(order[before].arm == arm && order[before].kind == exec::DispatchStep::Kind::Segment))
      --before;
    while (carry < order.size() && !(order[carry].arm == arm && order[carry].kind == exec::DispatchStep::Kind::Segment))
      ++carry;
    QVERIFY(order[before].arm == arm && order[before].kind == exec::DispatchStep::Kind::Segment);
    QVERIFY(carry < order.size());
    // Which of the arm's programs the segment before the grasp is.
    const auto program =
        static_cast<std::size_t>(std::count_if(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(before),
                                               [&arm](const exec::DispatchStep& d) { return d.arm == arm; }));
    // How long there is to arm it: that segment and the grasp, on the wall clock.
    const exec::UrScriptSettings& script = s.pipeline().settings().ur_cell->dispatch.script;
    const double window =
        (exec::expected_segment_seconds(s.pipeline().dry_run_trace()->segments[order[before].index].motion, script) +
         script.gripper_settle_seconds) /
        kTimeScale;
    qInfo("%zu steps; a protective stop on the %s arm, armed during step %zu (%.0f ms), fires at step %zu",
          order.size(), arm.c_str(), before, window * 1e3, carry);

    s.press(ActionId::Dispatch);
    if (QTest::currentTestFailed()) return;
    QVERIFY(s.controller().isBusy());
    // The fake runs on its own thread: watched closely, blocking the UI thread a moment.
    FakeUrController& faulty = arms.of(arm);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    bool armed = false;
    while (!armed && std::chrono::steady_clock::now() < deadline) {
      const auto programs = faulty.programs();
      if (programs.size() > program && programs[program].movej_started >= 1) {
        faulty.inject({FaultKind::ProtectiveStop, 1, 0.05, 0.5, {}});
        armed = true;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    QVERIFY2(armed, "the segment before the grasp never started");
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller().isBusy(), kStageTimeoutMs);

    // The stop fired, on that segment; both arms were halted, nothing went out after.
    QCOMPARE(faulty.fired_faults().size(), std::size_t{1});
    QVERIFY(s.pipeline().last_dispatch().has_value());
    const exec::DispatchResult& result = *s.pipeline().last_dispatch();
    QVERIFY2(result.fault == exec::DispatchFault::ProtectiveStop, result.message.c_str());
    QCOMPARE(result.failed_step, static_cast<int>(carry));
    for (const std::string& a : kArms) {
      const std::string why = onlyStopsAfterTheFirst(arms.of(a));
      QVERIFY2(why.empty(), (a + ": " + why).c_str());
    }
    const std::size_t received = arms.scripts();

    // The window shows it: the dispatch attempt failed with the driver's fault, in the
    // session and the attempts dock; the status names the protective stop.
    const session::Session& halted = s.session();
    const session::Attempt* dispatch = session::last_attempt(halted, session::Stage::Dispatch);
    QVERIFY(dispatch != nullptr);
    QCOMPARE(dispatch->failure, std::string(exec::kDispatchFaultCode));
    QVERIFY2(dispatch->failure_message.find("PROTECTIVE_STOP") != std::string::npos, dispatch->failure_message.c_str());
    QTreeWidgetItem* row = nesy::test::attempt_row(s.window.attemptsDock(), dispatch->number);
    QVERIFY(row != nullptr);
    QCOMPARE(row->text(AttemptsDock::OutcomeColumn), QString::fromLatin1(exec::kDispatchFaultCode));
    QVERIFY2(row->text(AttemptsDock::DetailColumn).contains(QStringLiteral("PROTECTIVE_STOP")),
             qPrintable(row->text(AttemptsDock::DetailColumn)));
    // The status names the fault, and what now waits for the operator.
    QVERIFY2(s.status().contains(QStringLiteral("PROTECTIVE_STOP")), qPrintable(s.status()));
    QVERIFY2(s.status().contains(QStringLiteral("new dry run from the observed state waits for approval")),
             qPrintable(s.status()));
    QVERIFY(!halted.goal_reached);
    QVERIFY(countLog(halted, "stop") >= 1);
    QVERIFY(countLog(halted, "fault") >= 1);
    QCOMPARE(countLog(halted, "sent") + countLog(halted, "stop"), received);

    // Idle again, with a new dry run from the observed state waiting for approval.
    QVERIFY(!s.controller().isBusy());
    QVERIFY(!s.window.operatorStatusBar()->progressPanel()->isVisible());
    QCOMPARE(halted.attempts.back().stage, nesy::session::Stage::Approve);
    QCOMPARE(halted.attempts.back().failure, std::string(pipeline::kNotApproved));
    QVERIFY2(dispatch->failure_message.find("waits for approval") != std::string::npos,
             dispatch->failure_message.c_str());
    QVERIFY(s.pipeline().dry_run_trace().has_value());
    QVERIFY(!s.pipeline().dispatch_approved());
    QVERIFY(!s.action(ActionId::Dispatch)->isEnabled());
    QVERIFY(s.action(ActionId::Approve)->isEnabled());
    // The new dry run starts where the controllers have the arms now.
    for (const exec::StartPose& start : exec::start_poses(*s.pipeline().dry_run_trace())) {
      const auto q = arms.of(start.arm).state().actual_q;
      for (std::size_t j = 0; j < 6; ++j) QVERIFY2(std::abs(q[j] - start.q[j]) < 1e-6, start.arm.c_str());
    }

    // The stop cleared at the pendant; approved and dispatched in the window: the goal.
    arms.clearFaults();
    s.approve();
    if (QTest::currentTestFailed()) return;
    s.click(ActionId::Dispatch);
    QCOMPARE(s.asked[session::Stage::Dispatch].size(), 2);
    const session::Session& resumed = s.session();
    QCOMPARE(resumed.attempts.back().stage, nesy::session::Stage::Dispatch);
    QVERIFY2(resumed.attempts.back().failure.empty(), resumed.attempts.back().failure_message.c_str());
    QVERIFY(resumed.goal_reached);
    QVERIFY(arms.scripts() > received);
    armsEndWhereTheTraceEnds(arms, *s.pipeline().dry_run_trace());
    QCOMPARE(s.status(), QStringLiteral("Dispatch done: the goal is reached."));
  }

  // The operator's STOP (Esc) while the arms move: both are halted at once and sent
  // nothing more; the attempt ends cancelled; the window says to perceive the cell again.
  void stopHaltsBothArms() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Arms arms(park_);
    Station s(dir.path(), arms);
    s.startToApproved();
    if (QTest::currentTestFailed()) return;
    const std::size_t steps = exec::dispatch_steps(*s.pipeline().dry_run_trace()).size();

    s.press(ActionId::Dispatch);
    if (QTest::currentTestFailed()) return;
    QTRY_VERIFY_WITH_TIMEOUT(arms.scripts() >= 3, kStageTimeoutMs);
    QVERIFY(s.controller().isBusy());
    s.window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&s.window));
    QSignalSpy stops(s.action(ActionId::Stop), &QAction::triggered);
    QTest::keyClick(&s.window, Qt::Key_Escape);
    QCOMPARE(stops.count(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(!s.controller().isBusy(), kStageTimeoutMs);

    // Both arms got a stop and nothing after it; the run did not go on to its end.
    for (const std::string& arm : kArms) {
      const std::string why = onlyStopsAfterTheFirst(arms.of(arm));
      QVERIFY2(why.empty(), (arm + ": " + why).c_str());
    }
    const session::Session& stopped = s.session();
    QVERIFY(countLog(stopped, "sent") < steps);
    QVERIFY(!stopped.goal_reached);
    QVERIFY(s.pipeline().last_dispatch().has_value());
    QVERIFY(s.pipeline().last_dispatch()->fault == exec::DispatchFault::Cancelled);

    // The attempt ended cancelled, in the session and the dock.
    const session::Attempt& last = stopped.attempts.back();
    QCOMPARE(last.stage, nesy::session::Stage::Dispatch);
    QVERIFY(last.cancelled);
    QCOMPARE(last.failure, std::string(pipeline::kCancelledCode));
    QTreeWidgetItem* row = nesy::test::attempt_row(s.window.attemptsDock(), last.number);
    QVERIFY(row != nullptr);
    QCOMPARE(row->text(AttemptsDock::OutcomeColumn), QStringLiteral("cancelled"));

    // The cell must be looked at again: said, and nothing approved is left to dispatch.
    QVERIFY2(s.status().contains(QStringLiteral("stopped by the operator")), qPrintable(s.status()));
    QVERIFY2(s.status().contains(QStringLiteral("perceive the cell again")), qPrintable(s.status()));
    QVERIFY(std::any_of(stopped.log.begin(), stopped.log.end(), [](const session::LogEntry& e) {
      return e.kind == "fault" && e.text.find("perceive the cell again") != std::string::npos;
    }));
    QVERIFY(!s.pipeline().dry_run_trace().has_value());
    QVERIFY(!s.action(ActionId::Dispatch)->isEnabled());
    QVERIFY(!s.action(ActionId::Approve)->isEnabled());
    QVERIFY(s.action(ActionId::Describe)->isEnabled());
  }

 private:
  StartPoses park_;
};

QTEST_MAIN(TestGuiUrDispatch)
#include "tst_gui_ur_dispatch.moc"
