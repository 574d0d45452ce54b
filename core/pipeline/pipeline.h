#pragma once

// The orchestrator (docs/pipeline.md): the ten stages over the components, each
// runnable alone (the GUI's buttons) or all in order with the replanning policy (the CLI,
// the benchmark). Every stage run is one session::Attempt; observers hear of each; the
// session stays consistent whenever it stops, cancellation included.
//
// Replanning policy (docs/pipeline.md):
//  - a failure of check or plan (problem.*, planner.limit) re-runs formulate as fix-problem,
//    with the diagnostics or the planner's explanation as feedback;
//  - a failure of check-code or dry-run (code.*, motion.*) re-runs translate as
//    fix-program, with the exception text;
//  - a reply with no artifact in it (llm.format) is re-asked in the same loop;
//  - each loop has max_replans re-prompts; the same artifact twice in a row ends the loop
//    early as llm.stuck; llm.transport and cancellation end the run;
//  - after the program loop is exhausted, the deterministic translator is tried when
//    fallback_translator is set;
//  - while executing, a cell that stops agreeing with the plan (exec.fault) gets a new
//    problem whose :init is what the camera sees, planned, translated and dry-run again.
//
// The members are defined over files by seam: pipeline.cpp (attempts, the stages that ask
// nobody, describe, run), pipeline_llm_loop.cpp, pipeline_execution.cpp, pipeline_edits.cpp,
// pipeline_approval.cpp, pipeline_resume.cpp. Which stages an operator's action runs, and
// when it may, is operator_actions.h's.

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exec/dispatch_observation.h"
#include "exec/execution_trace.h"
#include "llm/chat.h"
#include "llm/extract.h"
#include "llm/prompt_template.h"
#include "pddl/ast.h"
#include "pddl/source_text.h"
#include "pipeline/attempt_ref.h"
#include "pipeline/observer.h"
#include "pipeline/pipeline_settings.h"
#include "pipeline/scene_perception.h"
#include "pipeline/watched_execution.h"
#include "planner/deorder.h"
#include "robot/robot_model.h"
#include "session/session.h"
#include "session/stage.h"
#include "world/issue.h"
#include "world/scene_file.h"

namespace nesy::pipeline {

inline constexpr const char* kStuck = "llm.stuck";
inline constexpr const char* kCancelledCode = "cancelled";
inline constexpr const char* kNotApproved = "approve.missing";
// A stage refused because the camera's last look was before a dispatch moved the cell:
// what it would read (the perception, the description, the problem's :init) is history.
inline constexpr const char* kStaleLook = "pipeline.stale-look";

struct PipelineInput {
  world::Scene scene;  // the cell and its blocks as they really are; the tasks catalogue
  std::string goal;    // what the operator typed
  std::shared_ptr<llm::Backend> llm;
  std::shared_ptr<const robot::RobotModel> robot;  // loaded once, shared between runs
  session::Settings recorded;                      // how it was configured, for the session file
  PipelineSettings settings;
  Observer* observer = nullptr;
};

enum class Execute { None, Simulated };

class Pipeline {
 public:
  // Throws std::runtime_error when a file NeSyPlan ships (the domain) cannot be read.
  explicit Pipeline(PipelineInput input);

  // Stages, each one attempt; true when it succeeded. Inputs a stage lacks are a failure
  // naming them ("plan: no checked problem; run formulate and check first").
  bool perceive();
  bool describe();
  bool formulate();
  bool check();
  bool plan();
  bool translate();
  bool check_code();
  bool dry_run();
  bool approve(const std::string& by);
  bool dispatch();

  // All stages in order with the replanning policy; the session's outcome after it.
  // With Execute::None it stops after the dry-run; with Simulated it approves as `by` and
  // executes on the simulated cell, closed loop.
  std::string run(Execute execute, const std::string& approved_by = "cli --execute sim");

  // After a stage threw (a bug, a broken installation): every attempt still open is
  // finished as pipeline.internal with `why`, so the session stays consistent. run() does
  // this itself; callers of single stages that catch call it.
  void fail_open_attempts(const std::string& why);

  // Thread-safe; the running stage stops at its next check and records itself cancelled.
  void cancel() { cancel_.store(true); }
  [[nodiscard]] bool cancelled() const { return cancel_.load(); }
  // Before the next job after a Stop; never while a stage runs (a Stop during run() must
  // stay set until the stage that sees it has recorded itself cancelled).
  void clear_cancel() { cancel_.store(false); }

  // Whether `stage` has its inputs now (the operator window enables its actions from
  // this): a stage run without them records a pipeline.input or pipeline.stale-look failure.
  [[nodiscard]] bool can_run(Stage stage) const;
  // A dispatch moved the cell after the camera's last look: the perception, the description
  // and everything made from them describe a cell that is gone. Perceive clears it.
  [[nodiscard]] bool look_stale() const { return look_stale_; }
  // The current dry run was dispatched: its trajectories start where the arms no longer
  // stand, so it can be neither approved nor dispatched again.
  [[nodiscard]] bool trace_dispatched() const { return trace_dispatched_; }
  [[nodiscard]] bool problem_checked() const { return problem_.has_value(); }
  [[nodiscard]] bool program_checked() const { return program_checked_; }
  // A valid approval of exactly what is there now: what dispatch() requires.
  [[nodiscard]] bool dispatch_approved() const;
  // The stage the policy re-runs after the last failure (formulate after check or plan,
  // translate after check-code or dry-run), or nullopt: nothing failed, the failure is not
  // the model's to fix, or the loop has used its max_replans.
  [[nodiscard]] std::optional<Stage> replan_stage() const;

  // Operator edits: the artifact is replaced and recorded as an attempt of its stage with
  // edited_by_operator set (backend "operator"); later stages' results and any approval
  // are invalidated. A fix request after an edit quotes the edited text.
  void set_description(std::string text);
  // A new goal: the problem loop starts again (its conversation was about the old goal).
  void set_goal(std::string goal);
  void set_problem(std::string pddl);
  void set_program(std::string program);

  // Operator edits of perception (the camera dock's rename and delete of a box): the
  // detections are replaced, the atoms derived from them again, and the change recorded as
  // a perceive attempt edited by the operator; the problem must be checked again. False
  // when nothing has been perceived yet.
  bool set_detections(std::vector<perception::Detection> detections);
  // An operator moving a table section on the table (a recalibration): refused with the
  // reasons of world::check_section_move, else the cell changes everywhere it is kept (the
  // world, the scene and the session's scene, so a save carries it), the perceived atoms
  // are derived again from the same detections against the moved section, and the change
  // is recorded as a perceive attempt edited by the operator. Everything after perception
  // is invalidated: the problem must be checked and the program dry-run again.
  [[nodiscard]] world::Issues set_section_position(const std::string& section, double x, double y);
  // The feedback the next fix request of a loop (Stage::Formulate or Stage::Translate) will
  // send; the operator may rewrite it before Replan. "" when that loop has nothing pending.
  [[nodiscard]] std::string pending_feedback(Stage loop) const;
  void set_pending_feedback(Stage loop, std::string feedback);
  // The artifact of attempt `number` (a description, problem or program) becomes the
  // current one, as an operator edit. False when that attempt left none of those.
  bool revert_to(int number);
  // Reopening a saved session: it replaces this one, and what the stages had derived from
  // its artifacts is derived again without recording attempts (perception, the checked
  // problem, the plan, the program's static check) along with the loops' conversations.
  // Dry-run trajectories are not saved, so a reopened session's approvals are history:
  // dispatching needs a new dry-run and approval. Throws what the stages throw.
  void resume(session::Session saved);
  // Tests: change the cell between primitives while executing.
  void set_disturbance(WatchedExecution::Disturbance disturbance) { disturbance_ = std::move(disturbance); }

  [[nodiscard]] const session::Session& session() const { return session_; }
  [[nodiscard]] const world::World& world() const { return world_; }  // the cell now
  [[nodiscard]] const PipelineSettings& settings() const { return in_.settings; }
  [[nodiscard]] const std::optional<pddl::Plan>& current_plan() const { return plan_; }
  [[nodiscard]] const std::optional<planner::TwoArmSchedule>& schedule() const { return schedule_; }
  [[nodiscard]] const std::optional<exec::ExecutionTrace>& dry_run_trace() const { return trace_; }
  [[nodiscard]] const std::optional<ScenePerception>& perception() const { return perception_; }
  // The last dispatch to the UR controllers: its steps' timings, the fault and when it was
  // observed and halted (nullopt before one).
  [[nodiscard]] const std::optional<exec::DispatchResult>& last_dispatch() const { return last_dispatch_; }
  // Where the real arms were last seen, by arm (empty before a dispatch to them).
  [[nodiscard]] const std::map<std::string, robot::Joints>& arm_joints() const { return arm_joints_; }

 private:
  struct Loop {  // one LLM loop's conversation and counters
    std::string first_prompt;
    std::string last_reply;
    std::string last_fault;
    bool unusable = false;  // the last reply held no artifact
    std::string unusable_reason;
    std::string feedback;  // pending: what the next attempt is told
    int round = -1;        // attempts made in this loop - 1
  };
  struct LoopTurn {  // what differs between the problem loop and the program loop
    Stage stage;
    const char* first_purpose;  // the first prompt's template: "formulate", "translate"
    const char* fix_purpose;    // "fix-problem", "fix-program"
    llm::Artifact artifact;
    const char* artifact_name;  // "problem file", "program"
    const char* fence;          // "pddl", "python"
    std::string* target;        // the session's artifact the answer replaces
    const pddl::Plan* plan;     // translate: the plan (for the simulator's context)
    llm::TemplateValues first;  // the first prompt's values (round 0)
    llm::TemplateValues fix;    // the fix prompt's values (later rounds)
  };

  // Every stage run is an attempt begun here and finished once; the handle stays valid while
  // stages nested in it record theirs.
  AttemptRef begin(Stage stage, int round = 0);
  bool finish(AttemptRef attempt, const std::string& failure = {}, const std::string& message = {});
  bool missing(Stage stage, const std::string& what);
  // The refusal of a stage that would read the camera's last look after a dispatch moved
  // the cell (look_stale()).
  bool stale(Stage stage);
  // After a dispatch that moved an arm: its approval is spent, its dry run is history, and
  // the camera must look again before anything is planned from the cell.
  void after_moving_dispatch();
  void log(const std::string& kind, const std::string& text, const std::string& arm = {});
  void progress(Stage stage, double fraction, const std::string& text);
  // `max_tokens` 0: the settings' limit.
  std::optional<llm::Response> ask(AttemptRef attempt, std::vector<llm::Message> messages, const std::string& purpose,
                                   const pddl::Plan* plan, int max_tokens = 0);
  bool take_turn(Loop& loop, const LoopTurn& turn);
  bool take_answer(Loop& loop, const LoopTurn& turn, AttemptRef attempt, const llm::Response& reply);
  bool run_problem_loop();
  bool run_program_loop();
  bool use_program(const std::string& program, bool from_fallback);
  bool execute();
  // Dispatch to the UR controllers of settings.ur_cell: the approved trace's segments, as
  // planned, with the driver's safety gate and fault halts; the session log gets every
  // script, state summary and fault.
  bool execute_on_ur();
  // The closed loop's replan, and a dispatch fault's: the observed state (what the camera
  // sees in `deviation`, with what the grippers of `actual` hold) becomes a new problem with
  // the same goal (feedback: why), then check, plan, the program loop, and the approval.
  bool replan_from(const Deviation& deviation, const world::World& actual, const std::string& feedback);
  // With a UR cell: each arm's joints from its controller into arm_joints_ (the dry run
  // starts where the arms stand); an arm that cannot be read keeps what was known. Logged.
  void read_arm_positions();
  // After a dispatch that stopped part-way: the world and the arms as observed, and what
  // planning goes on from there (docs/dispatch.md "After a fault"). `attempt`: the dispatch's,
  // still open.
  bool after_partial_dispatch(AttemptRef attempt, const exec::DispatchResult& result,
                              const exec::DispatchObservation& seen);
  void invalidate_after(Stage stage);
  // operator_goal_ for session_.goal against the cell now.
  void read_operator_goal();
  void rebuild_loops();
  void derive_after_load();
  void record_edit(Stage stage, const std::string& text);
  std::string approval_hash() const;
  std::string end(const std::string& outcome, const std::string& failure);
  std::string run_stages(Execute execute, const std::string& approved_by);
  [[nodiscard]] bool goal_satisfied(const world::World& world) const;
  [[nodiscard]] double now() const;

  PipelineInput in_;
  session::Session session_;
  std::chrono::steady_clock::time_point started_;
  std::atomic<bool> cancel_{false};
  WatchedExecution::Disturbance disturbance_;
  std::vector<std::size_t> open_attempts_;  // begun, not yet finished (indices; nested in dispatch)
  std::string replan_approver_;             // who approves closed-loop replans; "" = the operator must

  pddl::SourceText domain_source_;
  std::optional<pddl::Domain> domain_;
  world::World world_;  // the cell as it is (moves when dispatched)
  // Where the real arms stand, by arm, after a dispatch (the rest at their park poses): the
  // dry run starts there, so the arms' first segments start where they are.
  std::map<std::string, robot::Joints> arm_joints_;
  std::optional<exec::DispatchResult> last_dispatch_;
  std::optional<ScenePerception> perception_;
  std::optional<pddl::Problem> problem_;  // checked
  std::optional<pddl::Plan> plan_;
  std::optional<planner::TwoArmSchedule> schedule_;
  bool program_checked_ = false;
  // What the operator asked for, as structure, when the pipeline can tell: the goal check
  // compares the problem's :goal with it, and "goal reached" is judged by it.
  struct OperatorGoal {
    world::StructuredGoal goal;
    std::string source;  // "task 'stack-rgb'", "the goal as read"
  };
  std::optional<OperatorGoal> operator_goal_;
  bool look_stale_ = false;                    // see look_stale()
  bool trace_dispatched_ = false;              // see trace_dispatched()
  std::optional<exec::ExecutionTrace> trace_;  // the dry-run's
  std::optional<world::World> dry_run_world_;
  Loop problem_loop_, program_loop_;
};

}  // namespace nesy::pipeline
