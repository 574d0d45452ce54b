#include "planner/heuristic.h"

#include "planner/lm_cut.h"
#include "planner/relaxation_heuristic.h"
#include "planner/run_budget.h"

namespace nesy::planner {
namespace {

// 0 for goal states, the cheapest operator cost otherwise: admissible, and informative
// only about the goal test (uniform-cost search).
class BlindHeuristic final : public Heuristic {
 public:
  explicit BlindHeuristic(const Task& task) : task_(task) {
    for (const Operator& op : task.operators) min_cost_ = std::min(min_cost_, task.unit_cost ? 1 : op.cost);
    if (task.operators.empty()) min_cost_ = 0;
  }
  [[nodiscard]] Cost evaluate(std::span<const Word> state) override {
    for (FactId g : task_.goal) {
      if (!StateRegistry::test(state, g)) return min_cost_;
    }
    for (FactId g : task_.goal_false) {
      if (StateRegistry::test(state, g)) return min_cost_;
    }
    return 0;
  }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  const Task& task_;
  Cost min_cost_ = std::numeric_limits<Cost>::max();
};

}  // namespace

bool Heuristic::interrupted(std::uint64_t work) const {
  return budget_ != nullptr && budget_->exhausted(work);
}

std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const Task& task) {
  if (name == "blind") return std::make_unique<BlindHeuristic>(task);
  if (name == "hmax") return std::make_unique<RelaxationHeuristic>(task, RelaxationHeuristic::Kind::Max);
  if (name == "add") return std::make_unique<RelaxationHeuristic>(task, RelaxationHeuristic::Kind::Add);
  if (name == "ff") return std::make_unique<RelaxationHeuristic>(task, RelaxationHeuristic::Kind::FF);
  if (name == "lmcut") return std::make_unique<LmCutHeuristic>(task);
  return nullptr;
}

const std::vector<std::string>& heuristic_names() {
  static const std::vector<std::string> names = {"lmcut", "hmax", "add", "ff", "blind"};
  return names;
}

}  // namespace nesy::planner
