#pragma once

// Exhaustive breadth-first enumeration of a task's reachable states, one bit per fact:
// the ground truth that heuristics and the state encoding are checked against (tiny
// spaces: simplicity over speed).

#include <absl/container/flat_hash_map.h>

#include <utility>
#include <vector>

#include "planner/state_registry.h"
#include "planner/task.h"

namespace nesy::test {

struct StateSpace {
  std::vector<std::vector<planner::Word>> states;  // states[0] is the initial state
  // edges[i]: (successor index, operator cost) for every applicable operator.
  std::vector<std::vector<std::pair<std::size_t, planner::Cost>>> edges;
  bool complete = true;  // false when `cap` stopped the enumeration
};

inline bool applicable(const planner::Operator& op, const std::vector<planner::Word>& s) {
  for (planner::FactId f : op.pre) {
    if (!planner::StateRegistry::test(s, f)) return false;
  }
  for (planner::FactId f : op.neg_pre) {
    if (planner::StateRegistry::test(s, f)) return false;
  }
  return true;
}

inline StateSpace enumerate_states(const planner::Task& t, std::size_t cap = 1000000) {
  using planner::StateRegistry;
  StateSpace space;
  std::vector<planner::Word> init(std::max<std::size_t>(1, (t.fact_count() + 63) / 64), 0);
  for (planner::FactId f : t.init) StateRegistry::set(init, f);
  absl::flat_hash_map<std::vector<planner::Word>, std::size_t> index{{init, 0}};
  space.states.push_back(init);
  space.edges.emplace_back();
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    for (const planner::Operator& op : t.operators) {
      if (!applicable(op, space.states[i])) continue;
      std::vector<planner::Word> next = space.states[i];
      for (planner::FactId f : op.del) StateRegistry::clear(next, f);
      for (planner::FactId f : op.add) StateRegistry::set(next, f);
      const auto [it, inserted] = index.emplace(next, space.states.size());
      if (inserted) {
        if (space.states.size() >= cap) {
          space.complete = false;
          return space;
        }
        space.states.push_back(std::move(next));
        space.edges.emplace_back();
      }
      space.edges[i].emplace_back(it->second, t.unit_cost ? 1 : op.cost);
    }
  }
  return space;
}

}  // namespace nesy::test
