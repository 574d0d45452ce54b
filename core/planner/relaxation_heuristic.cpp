#include "planner/relaxation_heuristic.h"

#include <algorithm>

namespace nesy::planner {

namespace {
constexpr OperatorId kNoOperator = ~OperatorId{0};
}

RelaxationHeuristic::RelaxationHeuristic(const Task& task, Kind kind)
    : task_(task),
      kind_(kind),
      precondition_of_(task.fact_count()),
      fact_cost_(task.fact_count()),
      supporter_(task.fact_count()),
      unsatisfied_(task.operators.size()),
      op_value_(task.operators.size()),
      marked_(task.operators.size()) {
  for (OperatorId o = 0; o < task.operators.size(); ++o) {
    const Operator& op = task.operators[o];
    for (FactId f : op.pre) precondition_of_[f].push_back(o);
    if (op.pre.empty()) no_precondition_.push_back(o);
  }
}

void RelaxationHeuristic::explore(std::span<const Word> state) {
  std::fill(fact_cost_.begin(), fact_cost_.end(), kInfinity);
  std::fill(supporter_.begin(), supporter_.end(), kNoOperator);
  std::fill(op_value_.begin(), op_value_.end(), 0);
  queue_.clear();
  for (OperatorId o = 0; o < task_.operators.size(); ++o) {
    unsatisfied_[o] = static_cast<std::uint32_t>(task_.operators[o].pre.size());
  }
  for (FactId f = 0; f < task_.fact_count(); ++f) {
    if (StateRegistry::test(state, f)) {
      fact_cost_[f] = 0;
      queue_.push(0, f);
    }
  }
  const auto fire = [&](OperatorId o) {
    const Operator& op = task_.operators[o];
    const Cost value = op_value_[o] + op.cost;
    for (FactId e : op.add) {
      if (value < fact_cost_[e]) {
        fact_cost_[e] = value;
        supporter_[e] = o;
        queue_.push(value, e);
      }
    }
  };
  for (OperatorId o : no_precondition_) fire(o);
  std::size_t goals_left = task_.goal.size();
  while (!queue_.empty() && goals_left > 0) {
    const auto [cost, f] = queue_.pop();
    if (cost > fact_cost_[f]) continue;
    if (interrupted(precondition_of_[f].size() + 1)) return;  // the search stops before using it
    if (std::binary_search(task_.goal.begin(), task_.goal.end(), f)) --goals_left;
    for (OperatorId o : precondition_of_[f]) {
      // Facts leave the queue in order of cost, so for h^max the last precondition
      // to arrive carries the maximum.
      op_value_[o] = kind_ == Kind::Max ? std::max(op_value_[o], cost) : op_value_[o] + cost;
      if (--unsatisfied_[o] == 0) fire(o);
    }
  }
}

Cost RelaxationHeuristic::extract_relaxed_plan(std::span<const Word> state) {
  std::fill(marked_.begin(), marked_.end(), 0);
  preferred_.clear();
  Cost h = 0;
  std::vector<FactId> open(task_.goal.begin(), task_.goal.end());
  std::vector<char> done(task_.fact_count(), 0);
  while (!open.empty()) {
    const FactId f = open.back();
    open.pop_back();
    if (done[f]) continue;
    done[f] = 1;
    const OperatorId o = supporter_[f];
    if (o == kNoOperator || marked_[o]) continue;  // true in the state, or already in the plan
    marked_[o] = 1;
    const Operator& op = task_.operators[o];
    h += task_.unit_cost ? 1 : op.cost;
    bool applicable = true;
    for (FactId p : op.pre) {
      open.push_back(p);
      applicable = applicable && StateRegistry::test(state, p);
    }
    if (applicable) preferred_.push_back(o);
  }
  return h;
}

Cost RelaxationHeuristic::evaluate(std::span<const Word> state) {
  explore(state);
  Cost h = 0;
  for (FactId g : task_.goal) {
    if (fact_cost_[g] == kInfinity) {
      preferred_.clear();
      return kDeadEnd;
    }
    h = kind_ == Kind::Max ? std::max(h, fact_cost_[g]) : h + fact_cost_[g];
  }
  if (kind_ == Kind::FF) return extract_relaxed_plan(state);
  return h;
}

}  // namespace nesy::planner
