#include "planner/lm_cut.h"

#include <algorithm>
#include <limits>

namespace nesy::planner {

LmCutHeuristic::Rows LmCutHeuristic::make_rows(const std::vector<std::vector<Index>>& lists) {
  Rows rows;
  rows.begin.reserve(lists.size() + 1);
  rows.begin.push_back(0);
  for (const auto& l : lists) {
    rows.items.insert(rows.items.end(), l.begin(), l.end());
    rows.begin.push_back(static_cast<Index>(rows.items.size()));
  }
  return rows;
}

LmCutHeuristic::LmCutHeuristic(const Task& task) {
  const auto facts = static_cast<Index>(task.fact_count());
  true_prop_ = facts;
  goal_prop_ = facts + 1;
  const Index props = facts + 2;
  const auto ops = static_cast<Index>(task.operators.size() + 1);

  std::vector<std::vector<Index>> pre(ops), eff(ops), precondition_of(props), effect_of(props);
  for (Index o = 0; o + 1 < ops; ++o) {
    const Operator& op = task.operators[o];
    pre[o].assign(op.pre.begin(), op.pre.end());
    eff[o].assign(op.add.begin(), op.add.end());
    base_cost_.push_back(task.unit_cost ? 1 : op.cost);
  }
  pre[ops - 1].assign(task.goal.begin(), task.goal.end());
  eff[ops - 1].push_back(goal_prop_);
  base_cost_.push_back(0);
  for (Index o = 0; o < ops; ++o) {
    if (pre[o].empty()) pre[o].push_back(true_prop_);  // every operator has a supporter
    for (Index p : pre[o]) precondition_of[p].push_back(o);
    for (Index p : eff[o]) effect_of[p].push_back(o);
  }
  pre_ = make_rows(pre);
  eff_ = make_rows(eff);
  precondition_of_ = make_rows(precondition_of);
  effect_of_ = make_rows(effect_of);
  h_max_.assign(props, 0);
  status_.assign(props, kUnreached);
  cost_.assign(ops, 0);
  unsatisfied_.assign(ops, 0);
  pre_count_.resize(ops);
  for (Index o = 0; o < ops; ++o) pre_count_[o] = static_cast<std::uint32_t>(pre_.row(o).size());
  supporter_.assign(ops, 0);
  supporter_cost_.assign(ops, 0);
  supported_head_.assign(props, kNone);
  next_supported_.assign(ops, kNone);
  prev_supported_.assign(ops, kNone);
}

void LmCutHeuristic::link(Index o, Index p) {
  supporter_[o] = p;
  prev_supported_[o] = kNone;
  next_supported_[o] = supported_head_[p];
  if (supported_head_[p] != kNone) prev_supported_[supported_head_[p]] = o;
  supported_head_[p] = o;
}

void LmCutHeuristic::unlink(Index o, Index p) {
  if (prev_supported_[o] != kNone) {
    next_supported_[prev_supported_[o]] = next_supported_[o];
  } else {
    supported_head_[p] = next_supported_[o];
  }
  if (next_supported_[o] != kNone) prev_supported_[next_supported_[o]] = prev_supported_[o];
}

void LmCutHeuristic::enqueue_if_necessary(Index p, Cost cost) {
  if (status_[p] == kUnreached || h_max_[p] > cost) {
    status_[p] = kReached;
    h_max_[p] = cost;
    queue_.push(cost, p);
  }
}

void LmCutHeuristic::first_exploration(std::span<const Word> state) {
  std::fill(status_.begin(), status_.end(), kUnreached);
  std::fill(supported_head_.begin(), supported_head_.end(), kNone);
  std::copy(base_cost_.begin(), base_cost_.end(), cost_.begin());
  std::copy(pre_count_.begin(), pre_count_.end(), unsatisfied_.begin());
  queue_.clear();
  state_facts_.clear();
  for (std::size_t w = 0; w < state.size(); ++w) {
    for (Word bits = state[w]; bits != 0; bits &= bits - 1) {
      state_facts_.push_back(static_cast<Index>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
    }
  }
  enqueue_if_necessary(true_prop_, 0);
  for (Index f : state_facts_) enqueue_if_necessary(f, 0);
  while (!queue_.empty()) {
    const auto [cost, p] = queue_.pop();
    if (h_max_[p] < cost) continue;
    for (Index o : precondition_of_.row(p)) {
      if (--unsatisfied_[o] == 0) {
        link(o, p);  // the last precondition reached has the maximum h^max
        supporter_cost_[o] = cost;
        const Cost target = cost + cost_[o];
        for (Index e : eff_.row(o)) enqueue_if_necessary(e, target);
      }
    }
  }
}

void LmCutHeuristic::first_exploration_incremental() {
  queue_.clear();
  for (Index o : cut_) {
    const Cost target = h_max_[supporter_[o]] + cost_[o];
    for (Index e : eff_.row(o)) {
      if (h_max_[e] > target) {
        h_max_[e] = target;
        queue_.push(target, e);
      }
    }
  }
  while (!queue_.empty()) {
    const auto [cost, p] = queue_.pop();
    if (h_max_[p] < cost) continue;
    for (Index o = supported_head_[p], next = kNone; o != kNone; o = next) {
      next = next_supported_[o];  // o may move to another proposition's list below
      const Cost old_cost = supporter_cost_[o];
      if (old_cost <= h_max_[p]) continue;
      Index best = p;
      for (Index q : pre_.row(o)) {
        if (h_max_[q] > h_max_[best]) best = q;
      }
      if (best != p) {
        unlink(o, p);
        link(o, best);
      }
      supporter_cost_[o] = h_max_[best];
      if (supporter_cost_[o] != old_cost) {
        const Cost target = supporter_cost_[o] + cost_[o];
        for (Index e : eff_.row(o)) enqueue_if_necessary(e, target);
      }
    }
  }
}

void LmCutHeuristic::mark_goal_plateau() {
  // Everything from which the goal is reached through zero-cost supporters.
  stack_.assign(1, goal_prop_);
  while (!stack_.empty()) {
    const Index p = stack_.back();
    stack_.pop_back();
    if (status_[p] == kGoalZone) continue;
    status_[p] = kGoalZone;
    for (Index o : effect_of_.row(p)) {
      if (cost_[o] == 0 && unsatisfied_[o] == 0) stack_.push_back(supporter_[o]);
    }
  }
}

void LmCutHeuristic::second_exploration(std::span<const Word>) {
  cut_.clear();
  stack_.clear();
  status_[true_prop_] = kBeforeGoalZone;
  stack_.push_back(true_prop_);
  for (Index f : state_facts_) {
    status_[f] = kBeforeGoalZone;
    stack_.push_back(f);
  }
  while (!stack_.empty()) {
    const Index p = stack_.back();
    stack_.pop_back();
    for (Index o = supported_head_[p]; o != kNone; o = next_supported_[o]) {
      const auto effects = eff_.row(o);
      bool into_goal_zone = false;
      for (Index e : effects) {
        if (status_[e] == kGoalZone) {
          into_goal_zone = true;
          break;
        }
      }
      if (into_goal_zone) {
        cut_.push_back(o);
        continue;
      }
      for (Index e : effects) {
        if (status_[e] != kBeforeGoalZone) {
          status_[e] = kBeforeGoalZone;
          stack_.push_back(e);
        }
      }
    }
  }
}

Cost LmCutHeuristic::evaluate(std::span<const Word> state) {
  // Each exploration is a pass over the whole task: one poll per pass.
  const std::uint64_t pass = cost_.size() + 1;
  if (interrupted(pass)) return 0;
  first_exploration(state);
  if (status_[goal_prop_] == kUnreached) return kDeadEnd;
  Cost h = 0;
  while (h_max_[goal_prop_] != 0) {
    if (interrupted(pass)) return h;
    mark_goal_plateau();
    second_exploration(state);
    Cost cut_cost = std::numeric_limits<Cost>::max();
    for (Index o : cut_) cut_cost = std::min(cut_cost, cost_[o]);
    if (cut_.empty() || cut_cost <= 0) break;  // impossible for a correct h^max; never loop forever
    for (Index o : cut_) cost_[o] -= cut_cost;
    h += cut_cost;
    first_exploration_incremental();
    for (unsigned char& s : status_) {
      if (s != kUnreached) s = kReached;
    }
  }
  return h;
}

}  // namespace nesy::planner
