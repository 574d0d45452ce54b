#include "planner/deorder.h"

#include <algorithm>

namespace nesy::planner {
namespace {

std::string predicate_of(const std::string& fact) {
  const std::size_t end = fact.find_first_of(" )", 1);
  return fact.substr(1, end - 1);
}

bool intersects(const std::vector<FactId>& a, const std::vector<FactId>& b, const std::vector<char>& arm) {
  for (FactId f : a) {
    if (!arm[f] && std::binary_search(b.begin(), b.end(), f)) return true;
  }
  return false;
}

}  // namespace

TwoArmSchedule schedule_two_arms(const Task& task, const std::vector<OperatorId>& plan, const DeorderOptions& options) {
  TwoArmSchedule out;
  const std::size_t n = plan.size();
  std::vector<char> arm(task.fact_count(), 0);
  std::vector<FactId> holding_facts;
  for (FactId f = 0; f < task.fact_count(); ++f) {
    const std::string p = predicate_of(task.facts[f]);
    if (std::find(options.arm_predicates.begin(), options.arm_predicates.end(), p) != options.arm_predicates.end()) {
      arm[f] = 1;
    }
  }

  // Step i must stay before step j (i < j) when they interfere on a fact that is not an
  // arm's own: j needs what i adds or deletes, j deletes what i needs, or their effects
  // clash. Conservative, hence always valid; far from total once arm facts are ignored.
  std::vector<std::vector<char>> before(n, std::vector<char>(n, 0));
  for (std::size_t j = 0; j < n; ++j) {
    const Operator& b = task.operators[plan[j]];
    for (std::size_t i = 0; i < j; ++i) {
      const Operator& a = task.operators[plan[i]];
      before[i][j] = intersects(a.add, b.pre, arm) || intersects(a.del, b.pre, arm) || intersects(a.pre, b.del, arm) ||
                     intersects(a.add, b.del, arm) || intersects(a.del, b.add, arm);
    }
  }
  // Transitive closure (plans are short: n^3 is nothing), then the reduction for display.
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < k; ++i) {
      if (!before[i][k]) continue;
      for (std::size_t j = k + 1; j < n; ++j) before[i][j] = before[i][j] || before[k][j];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!before[i][j]) continue;
      bool implied = false;
      for (std::size_t k = i + 1; k < j && !implied; ++k) implied = before[i][k] && before[k][j];
      if (!implied) out.order.emplace_back(i, j);
    }
  }

  // Moves: a step that starts holding something, up to the step that stops holding it.
  std::vector<int> move_of(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (move_of[i] >= 0) continue;
    move_of[i] = static_cast<int>(out.moves.size());
    out.moves.push_back({i});
    const Operator& op = task.operators[plan[i]];
    for (FactId h : op.add) {
      if (!arm[h] || predicate_of(task.facts[h]) != "holding") continue;
      for (std::size_t j = i + 1; j < n; ++j) {
        const auto& del = task.operators[plan[j]].del;
        if (std::binary_search(del.begin(), del.end(), h)) {
          move_of[j] = move_of[i];
          out.moves.back().push_back(j);
          break;
        }
      }
    }
  }

  // List scheduling: moves in plan order (a topological order of their dependencies),
  // each on the lane that lets it start first.
  std::array<int, 2> lane_free{0, 0};
  std::vector<int> finish(n, 0);
  for (const std::vector<std::size_t>& move : out.moves) {
    int ready = 0;
    for (std::size_t s : move) {
      for (std::size_t i = 0; i < s; ++i) {
        if (before[i][s] && move_of[i] != move_of[s]) ready = std::max(ready, finish[i]);
      }
    }
    const int lane = std::max(ready, lane_free[0]) <= std::max(ready, lane_free[1]) ? 0 : 1;
    int t = std::max(ready, lane_free[static_cast<std::size_t>(lane)]);
    for (std::size_t s : move) {
      out.lanes[static_cast<std::size_t>(lane)].push_back({s, t, t + 1});
      finish[s] = ++t;
    }
    lane_free[static_cast<std::size_t>(lane)] = t;
  }
  out.makespan = std::max(lane_free[0], lane_free[1]);
  return out;
}

}  // namespace nesy::planner
