#pragma once

// h^max, h^add and FF over the delete relaxation, by one generalised Dijkstra
// exploration from the state's facts (Bonet & Geffner's h^max/h^add; Hoffmann & Nebel's
// FF relaxed plan extracted from h^add's best supporters).

#include "planner/cost_queue.h"
#include "planner/heuristic.h"

namespace nesy::planner {

class RelaxationHeuristic : public Heuristic {
 public:
  enum class Kind { Max, Add, FF };

  RelaxationHeuristic(const Task& task, Kind kind);

  [[nodiscard]] Cost evaluate(std::span<const Word> state) override;
  [[nodiscard]] const std::vector<OperatorId>& preferred() const override { return preferred_; }
  [[nodiscard]] bool admissible() const override { return kind_ == Kind::Max; }

 private:
  static constexpr Cost kInfinity = std::numeric_limits<Cost>::max();

  void explore(std::span<const Word> state);
  Cost extract_relaxed_plan(std::span<const Word> state);

  const Task& task_;
  Kind kind_;
  std::vector<std::vector<OperatorId>> precondition_of_;  // by fact
  std::vector<OperatorId> no_precondition_;
  // scratch, per evaluation
  std::vector<Cost> fact_cost_;
  std::vector<OperatorId> supporter_;  // best achiever of each fact
  std::vector<std::uint32_t> unsatisfied_;
  std::vector<Cost> op_value_;  // h of the operator's preconditions (max or sum)
  std::vector<char> marked_;
  std::vector<OperatorId> preferred_;
  CostQueue<FactId> queue_;
};

}  // namespace nesy::planner
