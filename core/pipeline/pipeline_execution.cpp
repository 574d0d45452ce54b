// Pipeline's execution (pipeline.h): the dry run with motions, the dispatch to the simulated
// cell or to the UR controllers, and replanning from the state the cell was observed in.
#include "pipeline/pipeline.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "exec/dispatch_steps.h"
#include "exec/workspace_box.h"
#include "pddl/writer.h"
#include "pipeline/pipeline_parts.h"
#include "pipeline/run_summary.h"
#include "script/effect_check.h"
#include "script/error.h"
#include "script/program.h"
#include "world/atoms.h"
#include "world/problem.h"

namespace nesy::pipeline {
namespace {

// The sandbox's budgets for a run that plans motions as it goes: the wall-clock bound is
// for runaway programs, not for the motion planner's honest work.
script::Budgets execution_budgets() {
  script::Budgets b;
  b.max_seconds = 600;
  return b;
}

}  // namespace

bool Pipeline::dry_run() {
  if (look_stale_) return stale(Stage::DryRun);
  if (!program_checked_ || !plan_ || !problem_)
    return missing(Stage::DryRun, "no checked program; run check-code first");
  const AttemptRef a = begin(Stage::DryRun, std::max(0, program_loop_.round));
  trace_.reset();
  trace_dispatched_ = false;
  dry_run_world_.reset();
  // The effect first, symbolically: fast, and it names the block that ends up wrong.
  const script::EffectCheck effect = script::check_effect(session_.program, world_, *domain_, *plan_);
  if (!effect.ok()) {
    std::string code = script::kEffectMismatchCode, message, feedback;
    if (effect.error) {
      code = effect.error->failure_code();
      message = effect.error->headline();
      feedback = script::format_error(*effect.error, session_.program);
    } else if (!effect.plan_error.empty()) {
      message = feedback = "the plan does not apply to the scene: " + effect.plan_error;
    } else {
      message = effect.mismatches.front();
      feedback = effect.mismatch_text();
    }
    a->diagnostics.push_back({"error", code, effect.error ? effect.error->line() : 0, 0, 0, 0, message, ""});
    a->artifact = feedback;
    program_loop_.feedback = feedback;
    return finish(a, code, message);
  }
  // Then with motions: every primitive planned with OMPL and checked with FCL.
  std::string error;
  std::vector<std::vector<pddl::Atom>> predicted = predicted_states(*domain_, problem_->init, *plan_, error);
  if (!error.empty()) return finish(a, "pipeline.input", "the plan does not apply to the problem: " + error);
  read_arm_positions();
  exec::SimulatedExecutor executor(world_, *in_.robot, in_.settings.executor, arm_joints_);
  std::string steps;
  const double total = static_cast<double>(plan_->steps.size());
  WatchedExecution watch(executor, std::move(predicted), in_.settings.camera, false, &cancel_, {},
                         [this, &steps, total](const std::string&, int step, const std::string& text) {
                           steps += text + "\n";
                           progress(Stage::DryRun, total > 0 ? std::min(1.0, step / total) : -1.0, text);
                         });
  const script::RunResult run = script::run_robot_program(session_.program, watch, world_.cell, execution_budgets());
  if (!run.ok()) {
    const std::string code = run.error->failure_code();
    const std::string feedback = script::format_error(*run.error, session_.program);
    a->diagnostics.push_back({"error", code, run.error->line(), 0, run.error->line(), 0, run.error->headline(), ""});
    a->artifact = steps + feedback;
    program_loop_.feedback = feedback;
    return finish(a, cancel_.load() ? kCancelledCode : code, run.error->headline());
  }
  trace_ = executor.trace();
  dry_run_world_ = executor.world();
  a->artifact = steps + dry_run_summary(*trace_);
  return finish(a);
}

bool Pipeline::dispatch() {
  if (!dispatch_approved()) {
    const AttemptRef a = begin(Stage::Dispatch);
    return finish(a, kNotApproved, "nothing is dispatched without an approved dry-run of exactly these artifacts");
  }
  return in_.settings.ur_cell ? execute_on_ur() : execute();
}

bool Pipeline::execute_on_ur() {
  const PipelineSettings::UrCell& cell = *in_.settings.ur_cell;
  const AttemptRef a = begin(Stage::Dispatch);  // replanning after a fault records attempts while it is open
  std::string target = "target: UR controllers";
  for (const auto& [arm, endpoint] : cell.arms)
    target += fmt::format(" {}={}:{} (RTDE {})", arm, endpoint.host, endpoint.script_port, endpoint.rtde_port);
  a->artifact = target + "\n";
  log("dispatch", target);
  // Every arm of the cell must be reachable: a fault on one halts both.
  if (const auto missing = arms_without_controller(cell, world_.cell); !missing.empty())
    return finish(a, exec::kDispatchFaultCode,
                  fmt::format("no controller address for the {} arm{} (Settings → Execution, or the scene file's "
                              "arms[].controller): nothing was sent",
                              fmt::join(missing, " and "), missing.size() > 1 ? "s" : ""));
  const exec::ExecutionTrace& trace = *trace_;  // the approved dry run: dispatch_approved() checked its hash
  const std::vector<exec::DispatchStep> order = exec::dispatch_steps(trace);
  const std::size_t steps = order.size();
  std::size_t done = 0;
  exec::UrDispatchSettings settings = cell.dispatch;
  if (!settings.workspace)
    settings.workspace = exec::workspace_check(*in_.robot, world_.cell, exec::cell_workspace(world_.cell));
  exec::UrDispatcher dispatcher(cell.arms, settings);
  const exec::DispatchResult result =
      dispatcher.dispatch(trace, &cancel_, [this, steps, &done](const exec::DispatchLogEntry& entry) {
        using Kind = exec::DispatchLogEntry::Kind;
        // Every script whole (what the arm was told); the rest one line each.
        const bool script = entry.kind == Kind::Sent || entry.kind == Kind::Stop;
        log(exec::to_string(entry.kind),
            script ? fmt::format("[{:8.3f}] {}{}\n{}", entry.seconds, entry.delivered ? "" : "(not delivered) ",
                                 entry.kind == Kind::Sent ? "sent" : "stop", entry.text)
                   : exec::format_log_entry(entry),
            entry.arm);
        if (entry.kind == Kind::Confirmed)
          progress(Stage::Dispatch, static_cast<double>(++done) / static_cast<double>(steps), entry.text);
      });
  // Where the cell stands now: the blocks as far as the confirmed gripper events moved
  // them, the arms where RTDE last saw them.
  last_dispatch_ = result;
  const exec::DispatchObservation seen = exec::observe_dispatch(world_, trace, result);
  // Refused at the gate or never connected: nothing was sent, the session was not executed.
  // (A program delivered; a halt's stopj alone moved nothing.)
  const bool sent = std::any_of(result.log.begin(), result.log.end(), [](const exec::DispatchLogEntry& e) {
    return e.kind == exec::DispatchLogEntry::Kind::Sent && e.delivered;
  });
  if (result.ok || sent) {
    // The approval is spent: its trajectories start where the arms no longer stand (a plan
    // that starts and ends at the park poses would otherwise replay on moved blocks).
    for (session::Approval& ap : session_.approvals) ap.valid = false;
    trace_dispatched_ = true;
    // After a success the camera must look before anything is planned; after a fault
    // after_partial_dispatch looks itself (or says to).
    if (result.ok) look_stale_ = true;
    world_ = seen.world;
    for (const auto& [arm, q] : seen.joints) arm_joints_[arm] = q;
    session_.final_world = world_;
  }
  // A dispatch that sent nothing changed nothing, the goal's state included.
  if (result.ok || sent) session_.goal_reached = result.ok && goal_satisfied(world_);
  a->artifact += fmt::format("{} of {} steps confirmed\n", result.steps_confirmed, steps);
  if (result.ok) return finish(a);
  for (const auto& [arm, q] : seen.joints)
    log("state", fmt::format("{} arm last seen at [{:.4f}]", arm, fmt::join(q, ", ")), arm);
  if (!sent) return finish(a, result.code, result.message);
  return after_partial_dispatch(a, result, seen);
}

void Pipeline::read_arm_positions() {
  if (!in_.settings.ur_cell) return;
  const exec::UrDispatcher reader(in_.settings.ur_cell->arms, in_.settings.ur_cell->dispatch);
  for (const auto& [arm, reading] : reader.read_arms()) {
    if (world_.cell.arm(arm) == nullptr) continue;  // an endpoint for an arm this cell lacks
    if (reading.state) {
      arm_joints_[arm] = reading.state->actual_q;
      log("state",
          fmt::format("the {} arm stands at [{:.4f}] (read from its controller)", arm,
                      fmt::join(reading.state->actual_q, ", ")),
          arm);
    } else {
      const auto known = arm_joints_.find(arm);
      log("state",
          fmt::format("the {} arm's position could not be read ({}); the dry run starts from {}", arm, reading.error,
                      known != arm_joints_.end()
                          ? fmt::format("where it was last seen, [{:.4f}]", fmt::join(known->second, ", "))
                          : std::string("its park pose")),
          arm);
    }
  }
}

bool Pipeline::after_partial_dispatch(AttemptRef attempt, const exec::DispatchResult& result,
                                      const exec::DispatchObservation& seen) {
  const bool cancelled = result.fault == exec::DispatchFault::Cancelled;
  const std::string code = cancelled ? std::string(kCancelledCode) : result.code;
  attempt->artifact += fmt::format("stopped after {} of {} primitives\n", seen.primitives_done, trace_->steps.size());
  // The approved trajectories start where the arms no longer are, and the problem's :init
  // is no longer the cell: neither may be used again.
  if (cancelled || !seen.certain()) {
    invalidate_after(Stage::Perceive);
    look_stale_ = true;
    const std::string why =
        cancelled ? std::string("the operator stopped the arms")
                  : fmt::format("where the blocks are is not known ({})", fmt::join(seen.uncertain, "; "));
    log("fault", why + "; perceive the cell again to plan from where it is");
    return finish(attempt, code,
                  cancelled
                      ? std::string("the arms stopped part-way: perceive the cell again to plan from where it is")
                      : fmt::format("{}; {}: perceive the cell again to plan from where it is", result.message, why));
  }
  // The old plan, trajectories and approval describe a start the cell has left, whatever
  // becomes of the replan (the checked problem stays: its goal is the replan's). The camera
  // looks at the cell as the arms left it; the pipeline replans from what it sees and what
  // the grippers hold, and the new dry run (from the arms' joints) waits for the operator's
  // approval.
  invalidate_after(Stage::Check);
  if (!perceive()) return finish(attempt, code, result.message + "; the camera could not look at the cell again");
  Deviation deviation;
  deviation.step = static_cast<int>(seen.primitives_done);
  deviation.disagreements = {result.message};
  deviation.seen = *perception_;
  log("replan", fmt::format("the dispatch stopped after step {}: replanning from the observed state", deviation.step));
  const bool replanned = replan_from(
      deviation, world_, fmt::format("the dispatch stopped after step {}: {}", deviation.step, result.message));
  const session::Attempt& last = session_.attempts.back();
  const std::string next = replanned || last.failure == kNotApproved
                               ? std::string("a new dry run from the observed state waits for approval")
                               : fmt::format("replanning from the observed state failed: {}", last.failure_message);
  return finish(attempt, code, fmt::format("{}; {}", result.message, next));
}

bool Pipeline::execute() {
  const AttemptRef attempt = begin(Stage::Dispatch);  // replanning records attempts while it is open
  attempt->artifact = "target: simulated cell (no real arm moves)\n";
  exec::SimulatedExecutor executor(world_, *in_.robot, in_.settings.executor, arm_joints_);
  int steps_before = 0;
  std::string failure, message;
  for (int replans = 0;; ++replans) {
    std::string error;
    auto predicted = predicted_states(*domain_, problem_->init, *plan_, error);
    if (!error.empty()) {
      failure = "pipeline.input";
      message = "the plan does not apply to the problem: " + error;
      break;
    }
    WatchedExecution::Disturbance disturbance;
    if (disturbance_)
      disturbance = [this, steps_before](int step, world::World& w) { return disturbance_(steps_before + step, w); };
    WatchedExecution watch(executor, std::move(predicted), in_.settings.camera, in_.settings.closed_loop, &cancel_,
                           disturbance, [this](const std::string& kind, int, const std::string& text) {
                             log(kind, text);
                             if (kind == "primitive") progress(Stage::Dispatch, -1, text);
                           });
    const script::RunResult run = script::run_robot_program(session_.program, watch, world_.cell, execution_budgets());
    steps_before += watch.steps_done();
    if (run.ok()) break;
    failure = cancel_.load() ? std::string(kCancelledCode) : run.error->failure_code();
    message = run.error->headline();
    if (!watch.deviation() || cancel_.load()) break;
    if (replans >= in_.settings.max_execution_replans) {
      message = "the cell keeps disagreeing with the plan; replan limit reached: " + message;
      break;
    }
    attempt->artifact += fmt::format("step {}: {}\n", steps_before, message);
    const Deviation deviation = *watch.deviation();
    if (!replan_from(deviation, executor.world(),
                     fmt::format("the cell differs from the plan after step {}: {}", deviation.step,
                                 fmt::join(deviation.disagreements, "; ")))) {
      world_ = executor.world();
      session_.final_world = world_;
      session_.goal_reached = goal_satisfied(world_);
      // The replan looked at the cell again (or said why it could not); what it left — a
      // new dry run waiting for the operator, or nothing — is current, not spent.
      const session::Attempt& failed = session_.attempts.back();
      const std::string code = failed.failure, why = failed.failure_message;
      return finish(attempt, code, "replanning from the observed state failed: " + why);
    }
    failure.clear();
    message.clear();
  }
  world_ = executor.world();
  session_.final_world = world_;
  session_.goal_reached = goal_satisfied(world_);
  // Stopped before any arm moved: nothing happened, and the approval still holds.
  if (!executor.trace().segments.empty()) {
    for (const world::Arm& arm : world_.cell.arms) arm_joints_[arm.id] = executor.joints(arm.id);
    after_moving_dispatch();
  }
  attempt->artifact += dry_run_summary(executor.trace());
  return finish(attempt, failure, message);
}

bool Pipeline::replan_from(const Deviation& deviation, const world::World& actual, const std::string& feedback) {
  // What the camera sees, plus what the grippers hold (the robot knows that without looking).
  std::vector<pddl::Atom> atoms = deviation.seen.atoms.plain();
  bool holding = false;
  for (const world::Arm& arm : actual.cell.arms)
    if (const world::Block* b = actual.held_by(arm.id)) {
      atoms.push_back(world::make_atom("holding", {b->id}));
      holding = true;
    }
  if (!holding) atoms.push_back(world::make_atom("arm-empty", {}));
  world::AtomsToWorld observed = world::from_atoms(actual, atoms);
  if (!observed.ok()) {
    std::string why;
    for (const world::Issue& i : observed.issues) why += i.message + "; ";
    log("fault", "cannot replan: what the camera sees is not a consistent state: " + why);
    const AttemptRef a = begin(Stage::Formulate, 0);
    return finish(a, "problem.semantic.perception-mismatch", "the observed state is inconsistent: " + why);
  }
  // The domain's `holding` names no arm; the executor knows which gripper holds what.
  for (world::Block& b : observed.world->blocks)
    if (b.on.kind == world::Support::Kind::Held)
      for (const world::Arm& arm : actual.cell.arms)
        if (const world::Block* held = actual.held_by(arm.id); held && held->id == b.id) b.on.id = arm.id;
  log("replan", fmt::format("replanning from the observed state after step {}", deviation.step));

  // The new problem: :init as seen now, the goal unchanged. Written by the pipeline, not
  // the LLM: the observation is already structured, and the LLM's goal was checked.
  pddl::Problem problem = world::make_problem(*observed.world, {}, {"replan", "blocksworld"});
  problem.goal = problem_->goal;
  problem_loop_ = {};
  problem_loop_.round = 0;
  const AttemptRef a = begin(Stage::Formulate, 0);
  a->feedback = feedback;
  a->backend = "pipeline (observed state)";
  a->artifact = pddl::write_problem(problem);
  session_.problem = a->artifact;
  world_ = *observed.world;
  perception_ = deviation.seen;
  session_.edited_detections.reset();
  invalidate_after(Stage::Formulate);
  finish(a);
  if (!check() || !plan() || !run_program_loop()) return false;
  // Nothing moves on a program nobody approved: run(Simulated) was told who approves (the
  // CLI's --execute sim, the benchmark); a dispatch from the GUI stops here for the operator.
  if (replan_approver_.empty()) {
    const AttemptRef wait = begin(Stage::Approve);
    return finish(wait, kNotApproved, "the replanned program waits for the operator's approval");
  }
  return approve(replan_approver_ + " (replan)");
}

void Pipeline::after_moving_dispatch() {
  // The trace stays for what was done (the 3D view, the session), but it is spent; the
  // problem and plan stay readable, but no stage may build on them until the camera looks.
  for (session::Approval& ap : session_.approvals) ap.valid = false;
  trace_dispatched_ = true;
  look_stale_ = true;
}

}  // namespace nesy::pipeline
