// The orchestrator end to end on the simulated cell: the paper's three demonstrations,
// closed-loop execution that notices a moved block and replans from what it sees,
// cancellation that leaves a consistent session, approval gating, and the replanning
// benchmark's fault accounting.

#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <map>

#include "bench/replan_benchmark.h"
#include "llm/fault.h"
#include "pddl/writer.h"
#include "pipeline/pipeline.h"
#include "planner/planner_registry.h"
#include "session/session_file.h"
#include "support/pipeline_test_helpers.h"
#include "world/atoms.h"
#include "world/problem.h"

using namespace nesy;
using pipeline::Execute;
using pipeline::Pipeline;

namespace {

std::vector<std::string> stages_of(const session::Session& s) {
  std::vector<std::string> out;
  for (const session::Attempt& a : s.attempts) out.push_back(std::string(nesy::session::to_string(a.stage)));
  return out;
}

std::vector<std::string> plan_text(const Pipeline& p) {
  std::vector<std::string> out;
  for (const pddl::PlanStep& step : p.current_plan()->steps) out.push_back(pddl::to_pddl(step));
  return out;
}

// Every placement of the scene's first task holds in `w`.
bool reaches(const world::World& w, const world::Task& task) {
  return world::diff_atoms(world::goal_atoms(task.goal), world::to_atoms(w)).missing.empty();
}

// The optimal plan length for the scene's task, from the planner on the problem a perfect
// formulation gives (A* with the admissible LM-cut heuristic).
std::size_t optimal_length(const world::Scene& scene) {
  const world::Task& task = scene.tasks.front();
  const pddl::Problem problem = world::make_problem(scene.world, task.goal);
  pddl::Diagnostics diags;
  const auto domain =
      pddl::parse_domain(test::read_file(test::resource_path("domains/blocksworld.pddl")), "domain", diags);
  planner::SearchLimits limits;
  limits.time_seconds = 60;
  const planner::SearchResult r = planner::run_planner("astar", *domain, problem, {{"heuristic", "lmcut"}}, limits);
  return r.plan.size();
}

// Cancels the pipeline when a chosen stage starts, or after the n-th primitive executes.
class Canceller final : public pipeline::Observer {
 public:
  Pipeline* pipeline = nullptr;
  std::optional<session::Stage> at_stage;
  int after_primitives = -1;
  void stage_started(session::Stage stage, int) override {
    if (at_stage == stage) pipeline->cancel();
  }
  void log(const session::LogEntry& e) override {
    if (e.kind == "primitive" && e.text.rfind("place_object", 0) == 0 && --after_primitives == 0) pipeline->cancel();
  }
};

session::Session reloaded(const session::Session& s) {
  const std::string path = (std::filesystem::temp_directory_path() / "tst_pipeline.nesy").string();
  const std::string error = session::save_session(s, path);
  if (!error.empty()) throw std::runtime_error(error);
  const session::SessionLoad load = session::load_session(path);
  std::filesystem::remove(path);
  if (!load.ok()) throw std::runtime_error(load.error);
  return *load.session;
}

}  // namespace

class TestPipeline : public QObject {
  Q_OBJECT

 private slots:
  void paperDemonstrations_data() {
    QTest::addColumn<QString>("scene");
    QTest::addColumn<QString>("goal");
    QTest::newRow("pick and place") << "pickplace" << test::kClosestIntoBasket;
    QTest::newRow("stacking") << "stack" << test::kStackRedGreenBlue;
    QTest::newRow("rearrangement") << "rearrange" << test::kAlphabetical;
  }

  void paperDemonstrations() {
    QFETCH(QString, scene);
    QFETCH(QString, goal);
    Pipeline p(test::pipeline_input(scene.toStdString(), goal.toStdString(), test::simulated_llm(false)));
    QCOMPARE(p.run(Execute::Simulated), std::string("success"));
    const session::Session& s = p.session();
    const std::vector<std::string> expected{"perceive",  "describe",   "formulate", "check",   "plan",
                                            "translate", "check-code", "dry-run",   "approve", "dispatch"};
    QCOMPARE(stages_of(s), expected);
    for (const session::Attempt& a : s.attempts)
      QVERIFY2(a.failure.empty(), (std::string(nesy::session::to_string(a.stage)) + ": " + a.failure).c_str());
    QVERIFY(s.goal_reached);
    QVERIFY(reaches(p.world(), s.scene.tasks.front()));
    QVERIFY(s.final_world && *s.final_world == p.world());
    // Optimal: as long as A* with LM-cut finds on a perfect formulation.
    QCOMPARE(p.current_plan()->steps.size(), optimal_length(s.scene));
    // Executed for real on the simulated cell: every step logged, the camera agreeing.
    const auto count = [&s](const char* kind) {
      return std::count_if(s.log.begin(), s.log.end(), [kind](const session::LogEntry& e) { return e.kind == kind; });
    };
    QCOMPARE(static_cast<std::size_t>(count("perception")), p.current_plan()->steps.size());
    QCOMPARE(count("fault"), 0);
    QCOMPARE(s.approvals.size(), std::size_t{1});
    // Spent by the dispatch it authorised: the dry run cannot be approved or sent again, and
    // nothing is planned until the camera looks at the changed cell.
    QVERIFY(!s.approvals.front().valid);
    QVERIFY(!p.dispatch_approved());
    QVERIFY(p.trace_dispatched());
    QVERIFY(p.look_stale());
    QVERIFY(!p.can_run(session::Stage::Approve) && !p.can_run(session::Stage::Plan));
    QVERIFY(!p.dispatch());
    QCOMPARE(p.session().attempts.back().failure, std::string(pipeline::kNotApproved));
    QVERIFY(!p.plan());
    QCOMPARE(p.session().attempts.back().failure, std::string(pipeline::kStaleLook));
    QVERIFY(p.perceive() && !p.look_stale() && p.can_run(session::Stage::Formulate));
    QVERIFY(!s.frame_png.empty());
    for (const session::Attempt& a : s.attempts)
      if (a.stage == nesy::session::Stage::Describe || a.stage == nesy::session::Stage::Formulate ||
          a.stage == nesy::session::Stage::Translate)
        QVERIFY(a.simulated);
  }

  void stackingPlanIsThePapersEightSteps() {
    Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    QCOMPARE(p.run(Execute::None), std::string("success"));
    const std::vector<std::string> fig5{"(unstack blue red)", "(putdown blue t1)", "(unstack red green)",
                                        "(putdown red t6)",   "(pickup green t2)", "(stack green red)",
                                        "(pickup blue t1)",   "(stack blue green)"};
    QCOMPARE(plan_text(p), fig5);
    // Without execution the run stops after the dry-run, and nothing moved.
    QCOMPARE(p.session().attempts.back().stage, nesy::session::Stage::DryRun);
    QCOMPARE(p.world(), p.session().scene.world);
    QVERIFY(p.session().goal_reached);  // in the dry-run's world
    QVERIFY(p.schedule().has_value());
  }

  void closedLoopNoticesAMovedBlockAndReplans() {
    Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    // After the second step (blue put down on t1), someone moves blue to t3.
    bool moved = false;
    p.set_disturbance([&moved](int step, world::World& w) {
      if (step != 2) return false;
      world::Block* blue = w.block("blue");
      if (blue == nullptr || blue->on != world::Support::table("t1")) return false;
      blue->on = world::Support::table("t3");
      moved = true;
      return true;
    });
    QCOMPARE(p.run(Execute::Simulated), std::string("success"));
    QVERIFY(moved);
    const session::Session& s = p.session();
    QVERIFY(s.goal_reached);
    QVERIFY(reaches(p.world(), s.scene.tasks.front()));
    // It noticed, from the camera, what changed…
    const auto fault = std::find_if(s.log.begin(), s.log.end(), [](const auto& e) { return e.kind == "fault"; });
    QVERIFY(fault != s.log.end());
    QVERIFY2(fault->text.find("after step 2") != std::string::npos, fault->text.c_str());
    QVERIFY2(fault->text.find("(on-table blue t1)") != std::string::npos, fault->text.c_str());
    QVERIFY2(fault->text.find("(on-table blue t3)") != std::string::npos, fault->text.c_str());
    // …formulated a problem whose :init is what it saw, and planned from there.
    const auto replan = std::find_if(s.attempts.begin(), s.attempts.end(), [](const session::Attempt& a) {
      return a.stage == nesy::session::Stage::Formulate && a.backend == "pipeline (observed state)";
    });
    QVERIFY(replan != s.attempts.end());
    QVERIFY2(replan->artifact.find("(on-table blue t3)") != std::string::npos, replan->artifact.c_str());
    QVERIFY(replan->artifact.find("(on-table blue t1)") == std::string::npos);
    QVERIFY(replan->artifact.find("(on-table red t6)") != std::string::npos);  // step 4 was not done yet…
    QVERIFY(replan->artifact.find("(on red green)") != std::string::npos);     // …red still on green
    // The new plan picks blue up from t3, and the replan was dry-run and approved again.
    const std::vector<std::string> steps = plan_text(p);
    QVERIFY(std::find(steps.begin(), steps.end(), "(pickup blue t3)") != steps.end());
    QCOMPARE(s.approvals.size(), std::size_t{2});
    QVERIFY(s.approvals.back().by.find("(replan)") != std::string::npos);
    QCOMPARE(s.outcome, std::string("success"));
  }

  void progressIsReportedForLongStages() {
    struct Progress final : pipeline::Observer {
      std::map<session::Stage, std::vector<double>> fractions;
      std::vector<session::Stage> order;
      void stage_started(session::Stage stage, int) override { order.push_back(stage); }
      void progress(session::Stage stage, double fraction, const std::string& text) override {
        QVERIFY(!text.empty());
        QCOMPARE(stage, order.back());  // always about the stage that is running
        fractions[stage].push_back(fraction);
      }
    } observer;
    pipeline::PipelineInput in = test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false));
    in.observer = &observer;
    Pipeline p(std::move(in));
    QCOMPARE(p.run(Execute::Simulated), std::string("success"));
    for (session::Stage s : {session::Stage::Describe, session::Stage::Formulate, session::Stage::Plan,
                             session::Stage::Translate, session::Stage::DryRun, session::Stage::Dispatch})
      QVERIFY2(!observer.fractions[s].empty(), std::string(session::to_string(s)).c_str());
    // The dry-run's fractions climb to 1 with the plan's steps.
    const std::vector<double>& dry = observer.fractions[session::Stage::DryRun];
    QVERIFY(std::is_sorted(dry.begin(), dry.end()));
    QCOMPARE(dry.back(), 1.0);
  }

  void aReplanFromTheGuiWaitsForTheOperator() {
    // Dispatched stage by stage (the GUI's way): the replanned program is dry-run, but
    // nothing moves on it until the operator approves it.
    Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    p.set_disturbance([](int step, world::World& w) {
      if (step != 2) return false;
      w.block("blue")->on = world::Support::table("t3");
      return true;
    });
    QVERIFY(p.perceive() && p.describe() && p.formulate() && p.check() && p.plan() && p.translate() && p.check_code() &&
            p.dry_run() && p.approve("operator"));
    QVERIFY(!p.dispatch());
    const session::Session& s = p.session();
    const auto approval = std::find_if(s.attempts.rbegin(), s.attempts.rend(), [](const session::Attempt& a) {
      return a.stage == nesy::session::Stage::Approve;
    });
    QCOMPARE(approval->failure, std::string(pipeline::kNotApproved));
    const auto dispatch = std::find_if(s.attempts.begin(), s.attempts.end(), [](const session::Attempt& a) {
      return a.stage == nesy::session::Stage::Dispatch;
    });
    QCOMPARE(dispatch->failure, std::string(pipeline::kNotApproved));
    QCOMPARE(s.approvals.size(), std::size_t{1});  // only the operator's first one
    // The new plan is there, dry-run, waiting; the cell stands where the disturbance left it.
    QVERIFY(p.dry_run_trace().has_value());
    QVERIFY(!p.dispatch_approved());
    QVERIFY(p.world().block("blue")->on == world::Support::table("t3"));
    QVERIFY(p.approve("operator") && p.dispatch());
    QVERIFY(p.session().goal_reached);
  }

  void undisturbedCellIsNeverReplanned() {
    Pipeline p(test::pipeline_input("rearrange", test::kAlphabetical, test::simulated_llm(false)));
    QCOMPARE(p.run(Execute::Simulated), std::string("success"));
    const session::Session& s = p.session();
    QVERIFY(std::none_of(s.log.begin(), s.log.end(), [](const auto& e) { return e.kind == "replan"; }));
  }

  void cancellingAtPlanLeavesAConsistentSession() {
    Canceller c;
    pipeline::PipelineInput in = test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false));
    in.observer = &c;
    Pipeline p(std::move(in));
    c.pipeline = &p;
    c.at_stage = session::Stage::Plan;
    QCOMPARE(p.run(Execute::Simulated), std::string("cancelled"));
    const session::Session& s = p.session();
    QCOMPARE(s.outcome, std::string("cancelled"));
    QCOMPARE(s.attempts.back().stage, nesy::session::Stage::Plan);
    QVERIFY(s.attempts.back().cancelled);
    QVERIFY(!p.current_plan());
    QCOMPARE(p.world(), s.scene.world);  // nothing moved
    QCOMPARE(reloaded(s), s);
  }

  void cancellingDuringExecutionStopsAfterThePrimitive() {
    Canceller c;
    pipeline::PipelineInput in = test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false));
    in.observer = &c;
    Pipeline p(std::move(in));
    c.pipeline = &p;
    c.after_primitives = 2;  // after the second place
    QCOMPARE(p.run(Execute::Simulated), std::string("cancelled"));
    const session::Session& s = p.session();
    QCOMPARE(s.attempts.back().stage, nesy::session::Stage::Dispatch);
    QVERIFY(s.attempts.back().cancelled);
    // Two picks and two places done: red is on t6, and no further primitive ran.
    const auto primitives = std::count_if(s.log.begin(), s.log.end(), [](const auto& e) {
      return e.kind == "primitive" && e.text.find("hand-over") == std::string::npos;
    });
    QCOMPARE(primitives, 4);
    QVERIFY(p.world().block("red")->on == world::Support::table("t6"));
    QVERIFY(!s.goal_reached);
    QVERIFY(s.final_world && *s.final_world == p.world());
    QCOMPARE(reloaded(s), s);
  }

  void stagesAloneNameWhatIsMissing() {
    Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    QVERIFY(!p.plan());
    QCOMPARE(p.session().attempts.back().failure, std::string("pipeline.input"));
    QVERIFY(p.session().attempts.back().failure_message.find("run formulate and check first") != std::string::npos);
    QVERIFY(!p.formulate());  // no description yet
    QVERIFY(!p.dispatch());
    QCOMPARE(p.session().attempts.back().failure, std::string(pipeline::kNotApproved));
    // In order, by hand, as the GUI's buttons run them.
    QVERIFY(p.perceive() && p.describe() && p.formulate() && p.check() && p.plan() && p.translate() && p.check_code() &&
            p.dry_run());
    QVERIFY(!p.dispatch());  // dry-run alone is not an approval
    QCOMPARE(p.world(), p.session().scene.world);
    QVERIFY(p.approve("operator"));
    p.set_description(p.session().description + "\n");  // an edit upstream…
    QVERIFY(!p.session().approvals.back().valid);       // …invalidates the approval
    QVERIFY(!p.dispatch());
    QCOMPARE(p.world(), p.session().scene.world);
  }

  void whatTheGuiEnablesFrom() {
    Pipeline p(test::pipeline_input("stack", test::kStackRedGreenBlue, test::simulated_llm(false)));
    QVERIFY(!p.problem_checked() && !p.program_checked() && !p.dispatch_approved());
    QVERIFY(!p.replan_stage());
    QVERIFY(p.perceive() && p.describe());
    p.set_problem("(define (problem broken)");
    QVERIFY(!p.check());
    QCOMPARE(p.replan_stage(), std::optional(session::Stage::Formulate));
    const bool formulated = p.formulate() && p.check();
    QVERIFY2(formulated, (std::string(nesy::session::to_string(p.session().attempts.back().stage)) + ": " +
                          p.session().attempts.back().failure + " " + p.session().attempts.back().failure_message)
                             .c_str());
    QVERIFY(p.problem_checked());
    QVERIFY(!p.replan_stage());  // nothing failed last
    QVERIFY(p.plan() && p.translate() && p.check_code());
    QVERIFY(p.program_checked());
    QVERIFY(p.dry_run() && p.approve("operator"));
    QVERIFY(p.dispatch_approved());
    // A new goal starts the problem loop again and drops what depended on the old one.
    p.set_goal("stack red at the bottom, green in the middle, blue on top, on the right side");
    QVERIFY(!p.problem_checked() && !p.dispatch_approved() && !p.current_plan());
    QCOMPARE(p.session().goal,
             std::string("stack red at the bottom, green in the middle, blue on top, on the right side"));
    // After a Stop the session goes on once the flag is cleared.
    p.cancel();
    QVERIFY(!p.formulate());
    QVERIFY(p.session().attempts.back().cancelled);
    p.clear_cancel();
    QVERIFY(p.formulate() && p.check());
  }

  void replannedRunSurvivesSaveAndLoad() {
    // Seed 1 with the paper's rates: the first problem has a wrong initial relation.
    Pipeline p(test::pipeline_input("stack",
                                    "stack red at the bottom, green in the middle, blue on top, on the right side",
                                    test::simulated_llm(true, 1)));
    QCOMPARE(p.run(Execute::Simulated), std::string("success"));
    const session::Session& s = p.session();
    QVERIFY(std::any_of(s.attempts.begin(), s.attempts.end(), [](const auto& a) { return a.round > 0; }));
    QCOMPARE(reloaded(s), s);
  }

  void benchmarkAccountingAtDefaultRates() {
    pipeline::ReplanBenchOptions o;
    o.domain = world::TaskKind::Stack;
    o.problems = 10;
    o.robot = test::shared_robot_model();
    o.settings.camera.width = 640;
    o.settings.camera.height = 360;
    o.settings.closed_loop = false;
    o.make_llm = [](std::uint64_t seed) { return test::simulated_llm(true, seed); };
    const pipeline::ReplanBenchResult r = pipeline::run_replan_benchmark(o);
    QCOMPARE(r.without_replanning.size(), std::size_t{10});
    QCOMPARE(r.with_replanning.size(), std::size_t{10});
    for (const pipeline::BenchRun& run : r.without_replanning) {
      QCOMPARE(run.outcome == "success", run.first_answers_clean);  // one answer each: clean or caught
      QCOMPARE(run.faults_escaped, 0);
      QCOMPARE(run.replans, 0);
    }
    for (const pipeline::BenchRun& run : r.with_replanning) {
      QCOMPARE(run.outcome == "success", run.repaired_within_limit);
      QCOMPARE(run.outcome == "success", run.goal_reached);
      QCOMPARE(run.faults_escaped, 0);
    }
  }

  void benchmarkCatchesAndClassifiesEachKind_data() {
    QTest::addColumn<QString>("kind");
    for (std::size_t k = 0; k < llm::kFaultKindCount; ++k)
      QTest::newRow(std::string(llm::to_string(static_cast<llm::FaultKind>(k))).c_str())
          << QString::fromStdString(std::string(llm::to_string(static_cast<llm::FaultKind>(k))));
  }

  void benchmarkCatchesAndClassifiesEachKind() {
    // Every first answer of the kind's stage carries it: nothing may reach execution, and
    // each caught fault must carry the code its kind should get.
    QFETCH(QString, kind);
    const llm::FaultKind k = *llm::parse_fault_kind(kind.toStdString());
    pipeline::ReplanBenchOptions o;
    o.domain = world::TaskKind::Stack;
    o.problems = 3;
    o.seed = 40;
    o.robot = test::shared_robot_model();
    o.settings.camera.width = 640;
    o.settings.camera.height = 360;
    o.settings.closed_loop = false;
    o.make_llm = [k](std::uint64_t seed) {
      llm::SimulatedConfig c;
      c.seed = seed;
      c.rates = llm::FaultRates();
      c.rates.set(k, 1.0);
      return std::shared_ptr<llm::Backend>(std::make_shared<llm::SimulatedBackend>(c));
    };
    const pipeline::ReplanBenchResult r = pipeline::run_replan_benchmark(o);
    int injected = 0, caught = 0, escaped = 0, right = 0;
    for (const auto* runs : {&r.without_replanning, &r.with_replanning})
      for (const pipeline::BenchRun& run : *runs) {
        injected += run.faults_injected;
        caught += run.faults_caught;
        escaped += run.faults_escaped;
        right += run.classified_correctly;
      }
    QVERIFY(injected >= 6);  // at least every first answer of both modes
    QCOMPARE(escaped, 0);
    QCOMPARE(caught, injected);
    QCOMPARE(right, caught);
    QCOMPARE(r.confusion.size(), std::size_t{1});
    QCOMPARE(r.confusion.begin()->second.size(), std::size_t{1});
    QCOMPARE(r.confusion.begin()->second.begin()->first, std::string(llm::expected_failure(k)));
    // Without replanning each run fails with that code.
    for (const pipeline::BenchRun& run : r.without_replanning)
      QCOMPARE(run.failure, std::string(llm::expected_failure(k)));
  }
};

QTEST_GUILESS_MAIN(TestPipeline)
#include "tst_pipeline.moc"
