#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "planner/state_registry.h"
#include "planner/task.h"

namespace nesy::planner {

class RunBudget;

// Estimates the cost from a state to the goal. One instance per search (they keep
// scratch space between calls); not thread-safe.
class Heuristic {
 public:
  static constexpr Cost kDeadEnd = -1;  // the goal is unreachable even without deletes

  virtual ~Heuristic() = default;
  [[nodiscard]] virtual Cost evaluate(std::span<const Word> state) = 0;
  // After evaluate(): operators of its relaxed plan applicable in that state (FF only).
  [[nodiscard]] virtual const std::vector<OperatorId>& preferred() const { return no_preferred_; }
  [[nodiscard]] virtual bool admissible() const = 0;

  // The run's limits, polled inside an evaluation (one LM-cut evaluation of a task with
  // millions of operators takes seconds). Once a limit is hit, evaluate() returns at once
  // with a meaningless value; the search looks at the budget before using it.
  void set_budget(RunBudget* budget) { budget_ = budget; }

 protected:
  [[nodiscard]] bool interrupted(std::uint64_t work) const;

 private:
  RunBudget* budget_ = nullptr;
  std::vector<OperatorId> no_preferred_;
};

// "blind", "hmax", "add", "ff", "lmcut". nullptr for an unknown name.
[[nodiscard]] std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const Task& task);
[[nodiscard]] const std::vector<std::string>& heuristic_names();

}  // namespace nesy::planner
