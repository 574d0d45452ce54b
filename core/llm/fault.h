#pragma once

// The faults the simulated LLM injects (docs/llm-simulator.md), the paper's observed failure kinds,
// with per-kind rates. docs/llm-simulator.md explains each kind, how the paper's Table 1
// rates are split over them, and what the pipeline should classify each one as.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nesy::llm {

enum class FaultKind {
  // problem, "syntax" in the paper's Table 1: the checker or planner rejects the file
  DomainName,        // (:domain blocks-world)
  UnbalancedParens,  // a ')' missing in :init
  ObjectName,        // red_block in :init and :goal, red in :objects
  OnVsOnTable,       // (on red t4) / (on-table blue red)
  // problem, "semantic": a well-formed file that says the wrong thing
  InitialRelation,  // two blocks' places swapped in :init
  GoalOrder,        // two blocks' roles swapped in :goal
  // program
  PoseBeforeGrasp,      // rw.pick(arm, grasp_pose) before grasp_pose = rw.get_grasp_pose(...)
  MisspelledPrimitive,  // rw.pick_up(...)
};

inline constexpr std::size_t kFaultKindCount = 8;

enum class FaultStage { Problem, Program };
enum class FaultCategory { Syntax, Semantic, Program };  // Table 1's columns

[[nodiscard]] std::string_view to_string(FaultKind kind);  // "domain-name", … (Response::injected_fault)
[[nodiscard]] std::optional<FaultKind> parse_fault_kind(std::string_view name);
[[nodiscard]] FaultStage stage_of(FaultKind kind);
[[nodiscard]] FaultCategory category_of(FaultKind kind);
[[nodiscard]] std::string_view to_string(FaultCategory category);  // "syntax", "semantic", "program"
// The docs/pipeline.md code the pipeline should give the failure. goal-order reads as a clean,
// solvable problem; only the goal cross-check against the scene's task catalogue
// (problem.semantic.goal-mismatch) or the operator's review can see it.
[[nodiscard]] std::string_view expected_failure(FaultKind kind);
[[nodiscard]] std::vector<FaultKind> fault_kinds(FaultStage stage);

class FaultRates {
 public:
  // Everything 0.
  FaultRates() { rates_.fill(0); }
  // The paper's Table 1, stacking, first answers: syntax 6.6 %, semantic 16.7 %, program
  // 3.3 %, each split evenly over its kinds.
  static FaultRates paper_defaults();

  [[nodiscard]] double rate(FaultKind kind) const { return rates_[static_cast<std::size_t>(kind)]; }
  void set(FaultKind kind, double rate) { rates_[static_cast<std::size_t>(kind)] = rate; }
  // Sets every kind of the category to total / (kinds in it).
  void set_category(FaultCategory category, double total);
  [[nodiscard]] double total(FaultStage stage) const;

  // "" when usable: every rate in [0, 1], and each stage's rates summing to at most 1 (an
  // answer carries at most one fault).
  [[nodiscard]] std::string validate() const;
  // The fault for one answer of `stage`, given u uniform in [0, 1): kinds in enum order
  // take consecutive slices of [0, 1) as wide as their rates; past them, none.
  [[nodiscard]] std::optional<FaultKind> draw(FaultStage stage, double u) const;

 private:
  std::array<double, kFaultKindCount> rates_{};
};

}  // namespace nesy::llm
