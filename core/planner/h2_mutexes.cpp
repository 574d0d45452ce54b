#include "planner/h2_mutexes.h"

#include <algorithm>
#include <chrono>

#include "planner/run_budget.h"

namespace nesy::planner {
namespace {

class PairTable {
 public:
  explicit PairTable(std::size_t n) : n_(n), bits_(n * n, 0) {}
  [[nodiscard]] bool get(FactId a, FactId b) const { return bits_[a * n_ + b] != 0; }
  // Returns true if the pair was new.
  bool set(FactId a, FactId b) {
    if (bits_[a * n_ + b]) return false;
    bits_[a * n_ + b] = 1;
    bits_[b * n_ + a] = 1;
    return true;
  }

 private:
  std::size_t n_;
  std::vector<unsigned char> bits_;
};

bool contains(const std::vector<FactId>& sorted, FactId f) {
  return std::binary_search(sorted.begin(), sorted.end(), f);
}

// Why no operator ever adds `goal`: for the first few that could, the precondition that
// never holds, or the two that never hold together.
std::string never_added(const Task& task, FactId goal, const std::vector<char>& reached, const PairTable& pairs) {
  constexpr std::size_t kMaxReasons = 3;
  std::vector<std::string> reasons;
  std::size_t adders = 0;
  for (const Operator& op : task.operators) {
    if (!contains(op.add, goal)) continue;
    ++adders;
    if (reasons.size() == kMaxReasons) continue;
    std::string why;
    for (std::size_t i = 0; i < op.pre.size() && why.empty(); ++i) {
      if (!reached[op.pre[i]]) {
        why = op.name + " needs " + task.facts[op.pre[i]] + ", which never holds";
        break;
      }
      for (std::size_t j = i + 1; j < op.pre.size(); ++j) {
        if (!pairs.get(op.pre[i], op.pre[j])) {
          why = op.name + " needs " + task.facts[op.pre[i]] + " and " + task.facts[op.pre[j]] +
                " at once, which never happens";
          break;
        }
      }
    }
    if (!why.empty()) reasons.push_back(why);
  }
  if (adders == 0) return ": no action adds it";
  std::string out = ":";
  for (std::size_t i = 0; i < reasons.size(); ++i) out += (i > 0 ? ";" : "") + std::string(" ") + reasons[i];
  if (adders > reasons.size()) out += " (and " + std::to_string(adders - reasons.size()) + " more actions)";
  return out;
}

}  // namespace

H2Pruning prune_with_h2(Task& task, std::size_t max_facts, double max_seconds, RunBudget* budget) {
  H2Pruning result;
  const std::size_t n = task.fact_count();
  if (n > max_facts || n == 0) return result;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_seconds);

  std::vector<char> reached(n, 0);
  PairTable pairs(n);  // pairs(f, f) stands for "f is reached"
  for (FactId a : task.init) {
    reached[a] = 1;
    for (FactId b : task.init) pairs.set(a, b);
  }
  // An operator fires in h^2 once its preconditions are reached pairwise.
  const auto fires = [&](const Operator& op) {
    for (std::size_t i = 0; i < op.pre.size(); ++i) {
      if (!reached[op.pre[i]]) return false;
      for (std::size_t j = i + 1; j < op.pre.size(); ++j) {
        if (!pairs.get(op.pre[i], op.pre[j])) return false;
      }
    }
    return true;
  };
  std::vector<char> fired(task.operators.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (OperatorId o = 0; o < task.operators.size(); ++o) {
      if ((o & 63) == 0 && std::chrono::steady_clock::now() > deadline) return result;  // too costly: skip
      if (budget != nullptr && budget->exhausted(n)) return result;
      const Operator& op = task.operators[o];
      if (!fired[o]) {
        if (!fires(op)) continue;
        fired[o] = 1;
      }
      for (FactId a : op.add) {
        if (!reached[a]) reached[a] = 1, changed = true;
        for (FactId b : op.add) changed = pairs.set(a, b) || changed;
      }
      // A fact f that holds with all preconditions and is not deleted holds after the
      // operator together with each of its effects.
      for (FactId f = 0; f < n; ++f) {
        if (!reached[f] || contains(op.del, f) || contains(op.add, f)) continue;
        bool with_all = true;
        for (FactId p : op.pre) {
          if (!pairs.get(f, p)) {
            with_all = false;
            break;
          }
        }
        if (!with_all) continue;
        for (FactId a : op.add) changed = pairs.set(a, f) || changed;
      }
    }
  }

  result.computed = true;
  // Goals first: an unreachable goal, or two that exclude each other, make the task unsolvable.
  for (std::size_t i = 0; i < task.goal.size(); ++i) {
    const FactId g = task.goal[i];
    if (!reached[g]) {
      result.unreachable_goals.push_back(task.facts[g] + " can never hold" + never_added(task, g, reached, pairs));
      continue;
    }
    for (std::size_t j = i + 1; j < task.goal.size(); ++j) {
      if (reached[task.goal[j]] && !pairs.get(g, task.goal[j])) {
        result.unreachable_goals.push_back(task.facts[g] + " and " + task.facts[task.goal[j]] +
                                           " can never hold at the same time");
      }
    }
  }
  for (FactId a = 0; a < n; ++a) {
    for (FactId b = a + 1; b < n; ++b) result.mutex_pairs += reached[a] && reached[b] && !pairs.get(a, b);
  }
  if (!result.unreachable_goals.empty()) return result;

  // Rewrite the task without the operators that never fire and the facts never reached.
  std::vector<FactId> remap(n, ~FactId{0});
  std::vector<std::string> facts;
  for (FactId f = 0; f < n; ++f) {
    if (!reached[f]) continue;
    remap[f] = static_cast<FactId>(facts.size());
    facts.push_back(std::move(task.facts[f]));
  }
  const auto rewrite = [&](std::vector<FactId>& list) {
    std::vector<FactId> out;
    out.reserve(list.size());
    for (FactId f : list) {
      if (remap[f] != ~FactId{0}) out.push_back(remap[f]);
    }
    list = std::move(out);
  };
  std::vector<Operator> operators;
  for (OperatorId o = 0; o < task.operators.size(); ++o) {
    if (!fired[o]) continue;
    Operator& op = task.operators[o];
    rewrite(op.pre);
    rewrite(op.neg_pre);  // a never-reached fact is always false: the condition always holds
    rewrite(op.add);
    rewrite(op.del);
    operators.push_back(std::move(op));
  }
  result.pruned_operators = task.operators.size() - operators.size();
  result.pruned_facts = n - facts.size();
  task.operators = std::move(operators);
  task.facts = std::move(facts);
  rewrite(task.init);
  rewrite(task.goal);
  rewrite(task.goal_false);
  for (FactGroup& group : task.groups) rewrite(group.facts);
  std::erase_if(task.groups, [](const FactGroup& g) { return g.facts.size() < 2 && !g.exactly_one; });
  task.stats.facts = task.facts.size();
  task.stats.groups = task.groups.size();
  task.stats.operators = task.operators.size();
  return result;
}

}  // namespace nesy::planner
