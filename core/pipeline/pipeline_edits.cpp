// Pipeline's operator edits and reverts (pipeline.h): each replaces an artifact, is recorded as
// an attempt of its stage edited by the operator, and invalidates what was made from it.
#include "pipeline/pipeline.h"

#include <fmt/format.h>

#include "llm/sim_goal_reader.h"
#include "llm/simulated_backend.h"  // match_task: the scene catalogue's task for a goal
#include "world/section_move.h"

namespace nesy::pipeline {

void Pipeline::invalidate_after(Stage stage) {
  // Each product goes when a stage before the one that makes it produced something new.
  const auto before = [stage](Stage maker) { return static_cast<int>(stage) < static_cast<int>(maker); };
  if (before(Stage::Check)) problem_.reset();
  if (before(Stage::Plan)) {
    plan_.reset();
    schedule_.reset();
  }
  if (before(Stage::CheckCode)) program_checked_ = false;
  if (before(Stage::DryRun)) {
    trace_.reset();
    dry_run_world_.reset();
  }
  if (before(Stage::Approve))
    for (session::Approval& ap : session_.approvals) ap.valid = false;
}

void Pipeline::record_edit(Stage stage, const std::string& text) {
  const AttemptRef a = begin(stage, 0);
  a->artifact = text;
  a->backend = "operator";
  a->edited_by_operator = true;
  finish(a);
}

void Pipeline::set_description(std::string text) {
  session_.description = std::move(text);
  problem_loop_ = {};  // a new description is a new question, not a fix of the old answer
  record_edit(Stage::Describe, session_.description);
  invalidate_after(Stage::Describe);
}

void Pipeline::read_operator_goal() {
  // The catalogue's task when the goal is one of its phrasings; else the goal language's
  // reading, taken against the cell as it is when the goal is given ("the block closest to
  // the basket" names a block now, not after the arms have moved it).
  operator_goal_.reset();
  if (const world::Task* task = llm::match_task(in_.scene.tasks, session_.goal))
    operator_goal_ = OperatorGoal{task->goal, "task '" + task->id + "'"};
  else if (llm::GoalReading r = llm::read_goal(world_, session_.goal); r.ok())
    operator_goal_ = OperatorGoal{*r.goal, "the goal as read"};
}

void Pipeline::set_goal(std::string goal) {
  session_.goal = std::move(goal);
  read_operator_goal();
  problem_loop_ = {};
  invalidate_after(Stage::Describe);
}

void Pipeline::set_problem(std::string pddl) {
  session_.problem = std::move(pddl);
  problem_loop_.last_fault.clear();  // the operator's text carries no simulated fault
  problem_loop_.unusable = false;
  record_edit(Stage::Formulate, session_.problem);
  invalidate_after(Stage::Formulate);
}

void Pipeline::set_program(std::string program) {
  session_.program = std::move(program);
  program_loop_.last_fault.clear();
  program_loop_.unusable = false;
  record_edit(Stage::Translate, session_.program);
  invalidate_after(Stage::Translate);
}

bool Pipeline::set_detections(std::vector<perception::Detection> detections) {
  if (!perception_) return false;
  perception_->detections = std::move(detections);
  perception_->atoms = perception::perceive_atoms(perception_->detections, world_.cell, &world_);
  session_.edited_detections = detection_records(perception_->detections);  // a reopened session keeps them
  record_edit(Stage::Perceive, perception_->summary());
  invalidate_after(Stage::Perceive);
  return true;
}

world::Issues Pipeline::set_section_position(const std::string& section, double x, double y) {
  world::Issues issues = world::check_section_move(world_.cell, section, x, y);
  if (!issues.empty()) return issues;
  const world::TableSection& before = *world_.cell.section(section);
  std::string change = fmt::format("moved {} ({}) from ({:.3f}, {:.3f}) to ({:.3f}, {:.3f})\n", before.id, before.label,
                                   before.pose.position.x, before.pose.position.y, x, y);
  world_.cell = world::with_section_moved(std::move(world_.cell), section, x, y);
  in_.scene.world.cell = world_.cell;
  session_.scene.world.cell = world_.cell;
  if (session_.final_world) session_.final_world->cell = world_.cell;  // a reopen starts from it
  if (perception_) {
    perception_->atoms = perception::perceive_atoms(perception_->detections, world_.cell, &world_);
    change += perception_->summary();
  }
  record_edit(Stage::Perceive, change);
  invalidate_after(Stage::Perceive);
  return issues;
}

bool Pipeline::revert_to(int number) {
  if (number < 1 || number > static_cast<int>(session_.attempts.size())) return false;
  // Copied: the edit appends an attempt, which a reference into the session would not survive.
  const session::Attempt a = session_.attempts[static_cast<std::size_t>(number - 1)];
  if (a.artifact.empty()) return false;
  switch (a.stage) {
    case Stage::Describe:
      set_description(a.artifact);
      return true;
    case Stage::Formulate:
      set_problem(a.artifact);
      return true;
    case Stage::Translate:
      set_program(a.artifact);
      return true;
    default:
      return false;
  }
}

}  // namespace nesy::pipeline
