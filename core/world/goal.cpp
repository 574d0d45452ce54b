#include "world/goal.h"

#include <map>
#include <set>

#include "world/atoms.h"

namespace nesy::world {

std::string_view to_string(TaskKind kind) {
  switch (kind) {
    case TaskKind::PickPlace:
      return "pickplace";
    case TaskKind::Stack:
      return "stack";
    case TaskKind::Rearrange:
      return "rearrange";
  }
  return "?";
}

std::optional<TaskKind> parse_task_kind(std::string_view name) {
  for (TaskKind k : {TaskKind::PickPlace, TaskKind::Stack, TaskKind::Rearrange}) {
    if (to_string(k) == name) return k;
  }
  return std::nullopt;
}

std::vector<pddl::Atom> goal_atoms(const StructuredGoal& goal) {
  std::vector<pddl::Atom> atoms;
  for (const GoalPlacement& p : goal.placements) {
    atoms.push_back(make_atom(p.on.kind == Support::Kind::Table ? "on-table" : "on", {p.block, p.on.id}));
  }
  return atoms;
}

pddl::Condition goal_condition(const StructuredGoal& goal) {
  std::vector<pddl::Condition> conjuncts;
  for (pddl::Atom& a : goal_atoms(goal)) {
    pddl::Condition c;
    c.kind = pddl::Condition::Kind::Atom;
    c.atom = std::move(a);
    conjuncts.push_back(std::move(c));
  }
  if (conjuncts.size() == 1) return std::move(conjuncts.front());
  pddl::Condition all;
  all.kind = pddl::Condition::Kind::And;
  all.children = std::move(conjuncts);
  return all;
}

Issues check_goal(const World& world, const StructuredGoal& goal) {
  Issues issues;
  std::set<std::string, std::less<>> placed, occupied;
  std::map<std::string, std::string, std::less<>> below;
  for (const GoalPlacement& p : goal.placements) {
    if (world.block(p.block) == nullptr) {
      issues.push_back(
          {"world.unknown-object", "the goal places '" + p.block + "', which is not a block of the scene"});
      continue;
    }
    const bool known = p.on.kind == Support::Kind::Table   ? world.cell.is_table_object(p.on.id)
                       : p.on.kind == Support::Kind::Block ? world.block(p.on.id) != nullptr
                                                           : false;
    if (!known) {
      issues.push_back({"world.unknown-object", "the goal puts '" + p.block + "' on '" + p.on.id +
                                                    "', which is not a block, a table section or the basket"});
      continue;
    }
    if (!placed.insert(p.block).second)
      issues.push_back({"world.two-places", "the goal places '" + p.block + "' twice"});
    if (p.on.id == p.block) issues.push_back({"world.cycle", "the goal puts '" + p.block + "' on itself"});
    if (!occupied.insert(p.on.id).second) {
      issues.push_back({p.on.kind == Support::Kind::Table ? "world.two-bases" : "world.two-on-block",
                        "the goal puts two blocks directly on '" + p.on.id + "'"});
    }
    if (p.on.kind == Support::Kind::Block && p.on.id != p.block) below[p.block] = p.on.id;
  }
  for (const auto& [start, unused] : below) {
    std::string at = start;
    for (std::size_t steps = 0; steps <= below.size(); ++steps) {
      const auto next = below.find(at);
      if (next == below.end()) break;
      at = next->second;
      if (at == start) {
        issues.push_back({"world.cycle", "the goal stacks '" + start + "' on itself through other blocks"});
        break;
      }
    }
  }
  return issues;
}

}  // namespace nesy::world
