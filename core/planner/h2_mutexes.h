#pragma once

// h^2 reachability (Haslum & Geffner 2000; the pairs Fast Downward's preprocessor uses):
// which single facts and which pairs of facts can ever hold together. Pairs that cannot
// are mutexes: an operator that needs both is never applicable, a goal that needs both
// is unsolvable. Pruning such operators (and the facts only they add) shrinks the task
// every heuristic evaluation walks: (stack a a) and (on a a) disappear from blocksworld.

#include <string>
#include <vector>

#include "planner/task.h"

namespace nesy::planner {

class RunBudget;

struct H2Pruning {
  bool computed = false;  // false: the task was too large for the quadratic tables
  std::size_t pruned_operators = 0;
  std::size_t pruned_facts = 0;
  std::size_t mutex_pairs = 0;
  // Goals that can never hold (alone or together), in words; empty if none.
  std::vector<std::string> unreachable_goals;
};

// Rewrites `task` without the operators and facts h^2 proves useless. Skipped (computed =
// false, task unchanged) above `max_facts` facts or when it would take longer than
// `max_seconds`: pruning is an optimisation, never worth more than a fraction of the search.
// With a run's budget, a limit hit while pruning also skips it (the search then stops at once).
H2Pruning prune_with_h2(Task& task, std::size_t max_facts = 3000, double max_seconds = 1.0,
                        RunBudget* budget = nullptr);

}  // namespace nesy::planner
