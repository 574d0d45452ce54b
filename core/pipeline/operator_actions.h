#pragma once

// The operator's actions (docs/operator-window.md): the window's stage buttons and Replan,
// as core decides them — which stages an action runs and in what order, whether it may run
// now, and which checked artifact is stale. The window shows and forwards: it maps a button
// to an Action, applies the operator's typed edits (its undo stack's commands), then calls
// run(). Nothing here knows Qt, so the CLI and any other front end decide the same way.

#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "session/session.h"

namespace nesy::pipeline {

enum class Action {
  Perceive,
  Describe,
  Formulate,
  Check,
  Plan,
  Translate,
  CheckCode,
  DryRun,
  Approve,
  Dispatch,
  Replan
};

// What the operator typed and has not applied yet. A front end applies it (as edits of the
// pipeline) when the action starts, so an action that would run on it may start.
struct UnappliedEdits {
  std::string goal;  // the goal as typed now (Formulate needs one)
  bool description = false;
  bool problem = false;
  bool program = false;
};

// The action of a stage's own button.
[[nodiscard]] Action action_of(Stage stage);

// The stages `action` runs now, in order; run() stops at the first that fails.
//  Describe: perceive, describe. Formulate: formulate, check. Translate: translate, check-code.
//  Plan: check first when the problem changed after its last check (stale). DryRun: check-code
//  first likewise. Approve: approve. Replan: the failed loop's LLM stage and its check (empty
//  when nothing is to be replanned). The others: their own stage.
[[nodiscard]] std::vector<Stage> stages_of(const Pipeline& pipeline, Action action);

// The stage an action reports itself as ("Formulate done."): its button's, and for Replan the
// LLM stage of the loop it repeats (Formulate when there is none).
[[nodiscard]] Stage reported_stage(const Pipeline& pipeline, Action action);

// Whether `action` may start now. A stage whose inputs are missing cannot; after a dispatch
// moved the cell (look_stale) nothing that plans from the old look can; an edit the operator
// has typed counts as applied (Formulate on an edited description, Plan on an edited problem,
// DryRun on an edited program with a plan). Replan: when replan_stage() names a loop.
[[nodiscard]] bool can_run(const Pipeline& pipeline, Action action, const UnappliedEdits& edits = {});

// Runs stages_of(action) in order; true when every one succeeded (false when none ran).
// Approve approves as `approver`.
bool run(Pipeline& pipeline, Action action, const std::string& approver = "operator");

// What Enter in the goal field goes on with: Describe while the cell has no current
// description (none yet, or a dispatch moved the cell since the camera looked), else Formulate.
[[nodiscard]] Action next_for_goal(const Pipeline& pipeline, const UnappliedEdits& edits);

// The artifact a check reads changed after that check last ran: `checker` is Stage::Check
// (the problem: a formulate attempt, answered or edited, or a new perception it is
// cross-checked against) or Stage::CheckCode (the program: a translate attempt). False when
// the artifact is empty.
[[nodiscard]] bool stale(const session::Session& session, Stage checker);

}  // namespace nesy::pipeline
