#pragma once

// The LM-cut heuristic (Helmert & Domshlak, ICAPS 2009): repeatedly find a cut of the
// h^max justification graph between the state and the goal, a disjunctive action
// landmark; add its cheapest cost and subtract it from the cut. Admissible; the sum of
// landmark costs dominates h^max. Incremental h^max after each cut, as Fast Downward does.
//
// Data are laid out as arrays by field (and adjacency lists flattened), because the
// explorations touch one field of many operators at a time: the supporter test in the
// second exploration runs over every operator a fact is a precondition of.

#include "planner/cost_queue.h"
#include "planner/heuristic.h"

namespace nesy::planner {

class LmCutHeuristic : public Heuristic {
 public:
  explicit LmCutHeuristic(const Task& task);

  [[nodiscard]] Cost evaluate(std::span<const Word> state) override;
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  enum Status : unsigned char { kUnreached, kReached, kGoalZone, kBeforeGoalZone };
  using Index = std::uint32_t;

  // A flattened adjacency list: the items of row i are items[begin[i] .. begin[i+1]).
  struct Rows {
    std::vector<Index> begin;
    std::vector<Index> items;
    [[nodiscard]] std::span<const Index> row(Index i) const {
      return {items.data() + begin[i], items.data() + begin[i + 1]};
    }
  };
  static Rows make_rows(const std::vector<std::vector<Index>>& lists);

  void first_exploration(std::span<const Word> state);
  void first_exploration_incremental();
  void mark_goal_plateau();
  void second_exploration(std::span<const Word> state);
  void enqueue_if_necessary(Index prop, Cost cost);
  void link(Index op, Index prop);
  void unlink(Index op, Index prop);

  // propositions: the task's facts, then "true" (precondition of precondition-free
  // operators) and "goal" (effect of the artificial goal operator)
  Index true_prop_ = 0;
  Index goal_prop_ = 0;
  Rows precondition_of_;  // by proposition
  Rows effect_of_;        // by proposition
  std::vector<Cost> h_max_;
  std::vector<unsigned char> status_;
  // operators: the task's, then the goal operator
  Rows pre_;
  Rows eff_;
  std::vector<Cost> base_cost_;
  std::vector<Cost> cost_;
  std::vector<std::uint32_t> unsatisfied_;
  std::vector<std::uint32_t> pre_count_;
  std::vector<Index> supporter_;
  std::vector<Cost> supporter_cost_;
  // The operators each proposition supports, as intrusive doubly linked lists: both
  // explorations visit only the operators a proposition supports, not all it is a
  // precondition of (about a third of the work on blocksworld).
  static constexpr Index kNone = ~Index{0};
  std::vector<Index> supported_head_;  // by proposition
  std::vector<Index> next_supported_;  // by operator
  std::vector<Index> prev_supported_;  // by operator

  std::vector<Index> state_facts_;
  std::vector<Index> cut_;
  std::vector<Index> stack_;
  CostQueue<Index> queue_;
};

}  // namespace nesy::planner
