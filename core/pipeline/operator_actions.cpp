#include "pipeline/operator_actions.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace nesy::pipeline {
namespace {

// Each stage's own button; Replan has none (it repeats a loop's LLM stage).
constexpr std::array<std::pair<Action, Stage>, 10> kOwnStage{{{Action::Perceive, Stage::Perceive},
                                                              {Action::Describe, Stage::Describe},
                                                              {Action::Formulate, Stage::Formulate},
                                                              {Action::Check, Stage::Check},
                                                              {Action::Plan, Stage::Plan},
                                                              {Action::Translate, Stage::Translate},
                                                              {Action::CheckCode, Stage::CheckCode},
                                                              {Action::DryRun, Stage::DryRun},
                                                              {Action::Approve, Stage::Approve},
                                                              {Action::Dispatch, Stage::Dispatch}}};

bool blank(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

bool run_stage(Pipeline& p, Stage stage, const std::string& approver) {
  switch (stage) {
    case Stage::Perceive:
      return p.perceive();
    case Stage::Describe:
      return p.describe();
    case Stage::Formulate:
      return p.formulate();
    case Stage::Check:
      return p.check();
    case Stage::Plan:
      return p.plan();
    case Stage::Translate:
      return p.translate();
    case Stage::CheckCode:
      return p.check_code();
    case Stage::DryRun:
      return p.dry_run();
    case Stage::Approve:
      return p.approve(approver);
    case Stage::Dispatch:
      return p.dispatch();
  }
  return false;
}

}  // namespace

Action action_of(Stage stage) {
  for (const auto& [action, own] : kOwnStage)
    if (own == stage) return action;
  return Action::Perceive;
}

std::vector<Stage> stages_of(const Pipeline& p, Action action) {
  const session::Session& s = p.session();
  switch (action) {
    case Action::Perceive:
      return {Stage::Perceive};
    case Action::Describe:
      return {Stage::Perceive, Stage::Describe};
    case Action::Formulate:
      return {Stage::Formulate, Stage::Check};
    case Action::Check:
      return {Stage::Check};
    case Action::Plan:
      if (stale(s, Stage::Check)) return {Stage::Check, Stage::Plan};
      return {Stage::Plan};
    case Action::Translate:
      return {Stage::Translate, Stage::CheckCode};
    case Action::CheckCode:
      return {Stage::CheckCode};
    case Action::DryRun:
      if (stale(s, Stage::CheckCode)) return {Stage::CheckCode, Stage::DryRun};
      return {Stage::DryRun};
    case Action::Approve:
      return {Stage::Approve};
    case Action::Dispatch:
      return {Stage::Dispatch};
    case Action::Replan:
      if (const std::optional<Stage> loop = p.replan_stage())
        return *loop == Stage::Formulate ? std::vector<Stage>{Stage::Formulate, Stage::Check}
                                         : std::vector<Stage>{Stage::Translate, Stage::CheckCode};
      return {};
  }
  return {};
}

Stage reported_stage(const Pipeline& p, Action action) {
  if (action == Action::Replan) return p.replan_stage().value_or(Stage::Formulate);
  for (const auto& [a, own] : kOwnStage)
    if (a == action) return own;
  return Stage::Perceive;
}

bool can_run(const Pipeline& p, Action action, const UnappliedEdits& edits) {
  // After a dispatch moved the cell nothing is planned from the old look until the camera
  // looks again (Pipeline::can_run refuses the stages that read it; an edit does not revive it).
  const bool fresh = !p.look_stale();
  switch (action) {
    case Action::Formulate:
      return !blank(edits.goal) && fresh && (p.can_run(Stage::Formulate) || edits.description);
    case Action::Plan:
      // An edited problem, or one applied but not checked yet (an edit, an undo, a revert), is
      // checked first; one that failed its check waits for a fix.
      return p.can_run(Stage::Plan) || (fresh && (edits.problem || stale(p.session(), Stage::Check)));
    case Action::DryRun:
      return p.can_run(Stage::DryRun) ||
             (fresh && p.current_plan().has_value() && (edits.program || stale(p.session(), Stage::CheckCode)));
    case Action::Replan:
      return p.replan_stage().has_value();
    default:
      return p.can_run(reported_stage(p, action));
  }
}

bool run(Pipeline& p, Action action, const std::string& approver) {
  const std::vector<Stage> stages = stages_of(p, action);
  if (stages.empty()) return false;
  for (Stage stage : stages)
    if (!run_stage(p, stage, approver)) return false;
  return true;
}

Action next_for_goal(const Pipeline& p, const UnappliedEdits& edits) {
  const bool described = !p.look_stale() && (!p.session().description.empty() || edits.description);
  return described ? Action::Formulate : Action::Describe;
}

bool stale(const session::Session& s, Stage checker) {
  const bool problem = checker == Stage::Check;
  if ((problem ? s.problem : s.program).empty()) return false;
  const Stage made_by = problem ? Stage::Formulate : Stage::Translate;
  for (auto it = s.attempts.rbegin(); it != s.attempts.rend(); ++it) {
    if (it->stage == checker) return false;
    if (it->stage == made_by || (problem && it->stage == Stage::Perceive)) return true;
  }
  return false;
}

}  // namespace nesy::pipeline
