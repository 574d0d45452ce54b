#pragma once

// What the operator wants, as structure: each named block standing on a named thing. A
// scene or a generated scenario carries it beside the phrasings an operator would type,
// so the simulated LLM can answer from it and benchmarks can score against it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pddl/ast.h"
#include "world/issue.h"
#include "world/world.h"

namespace nesy::world {

// The paper's three benchmark domains.
enum class TaskKind { PickPlace, Stack, Rearrange };
[[nodiscard]] std::string_view to_string(TaskKind kind);  // "pickplace", "stack", "rearrange"
[[nodiscard]] std::optional<TaskKind> parse_task_kind(std::string_view name);

struct GoalPlacement {
  std::string block;
  Support on;  // Table (section or basket) or Block
  friend bool operator==(const GoalPlacement&, const GoalPlacement&) = default;
};

struct StructuredGoal {
  std::vector<GoalPlacement> placements;  // a stack lists its blocks bottom to top
  friend bool operator==(const StructuredGoal&, const StructuredGoal&) = default;
};

struct Task {
  std::string id;
  TaskKind kind = TaskKind::Stack;
  std::vector<std::string> phrasings;  // as an operator types them; the first is the canonical one
  StructuredGoal goal;
  friend bool operator==(const Task&, const Task&) = default;
};

// (on-table x t) / (on x y), in the goal's order.
[[nodiscard]] std::vector<pddl::Atom> goal_atoms(const StructuredGoal& goal);
// The goal as a PDDL condition: one atom, or their conjunction.
[[nodiscard]] pddl::Condition goal_condition(const StructuredGoal& goal);

// Names that are not in the world, a block placed twice, two blocks on one thing, a block
// on itself or in a cycle: goals no plan can reach because they are contradictory.
[[nodiscard]] Issues check_goal(const World& world, const StructuredGoal& goal);

}  // namespace nesy::world
