#include "llm/fault.h"

#include <cmath>

namespace nesy::llm {

namespace {

constexpr std::array<FaultKind, kFaultKindCount> kAll = {FaultKind::DomainName,      FaultKind::UnbalancedParens,
                                                         FaultKind::ObjectName,      FaultKind::OnVsOnTable,
                                                         FaultKind::InitialRelation, FaultKind::GoalOrder,
                                                         FaultKind::PoseBeforeGrasp, FaultKind::MisspelledPrimitive};

}  // namespace

std::string_view to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::DomainName:
      return "domain-name";
    case FaultKind::UnbalancedParens:
      return "unbalanced-parens";
    case FaultKind::ObjectName:
      return "object-name";
    case FaultKind::OnVsOnTable:
      return "on-vs-on-table";
    case FaultKind::InitialRelation:
      return "initial-relation";
    case FaultKind::GoalOrder:
      return "goal-order";
    case FaultKind::PoseBeforeGrasp:
      return "pose-before-grasp";
    case FaultKind::MisspelledPrimitive:
      return "misspelled-primitive";
  }
  return "";
}

std::optional<FaultKind> parse_fault_kind(std::string_view name) {
  for (FaultKind k : kAll) {
    if (to_string(k) == name) return k;
  }
  return std::nullopt;
}

FaultStage stage_of(FaultKind kind) {
  return category_of(kind) == FaultCategory::Program ? FaultStage::Program : FaultStage::Problem;
}

FaultCategory category_of(FaultKind kind) {
  switch (kind) {
    case FaultKind::DomainName:
    case FaultKind::UnbalancedParens:
    case FaultKind::ObjectName:
    case FaultKind::OnVsOnTable:
      return FaultCategory::Syntax;
    case FaultKind::InitialRelation:
    case FaultKind::GoalOrder:
      return FaultCategory::Semantic;
    case FaultKind::PoseBeforeGrasp:
    case FaultKind::MisspelledPrimitive:
      return FaultCategory::Program;
  }
  return FaultCategory::Syntax;
}

std::string_view to_string(FaultCategory category) {
  switch (category) {
    case FaultCategory::Syntax:
      return "syntax";
    case FaultCategory::Semantic:
      return "semantic";
    case FaultCategory::Program:
      return "program";
  }
  return "";
}

std::string_view expected_failure(FaultKind kind) {
  switch (kind) {
    case FaultKind::UnbalancedParens:
      return "problem.syntax";
    case FaultKind::DomainName:
    case FaultKind::ObjectName:
    case FaultKind::OnVsOnTable:
      return "problem.semantic.unknown-name";  // docs/diagnostics.md's mapping
    case FaultKind::InitialRelation:
      return "problem.semantic.perception-mismatch";
    case FaultKind::GoalOrder:
      return "problem.semantic.goal-mismatch";  // the pipeline's goal cross-check (issue 8)
    case FaultKind::PoseBeforeGrasp:
      return "code.name";
    case FaultKind::MisspelledPrimitive:
      return "code.primitive";
  }
  return "";
}

std::vector<FaultKind> fault_kinds(FaultStage stage) {
  std::vector<FaultKind> out;
  for (FaultKind k : kAll) {
    if (stage_of(k) == stage) out.push_back(k);
  }
  return out;
}

FaultRates FaultRates::paper_defaults() {
  FaultRates r;
  r.set_category(FaultCategory::Syntax, 0.066);
  r.set_category(FaultCategory::Semantic, 0.167);
  r.set_category(FaultCategory::Program, 0.033);
  return r;
}

void FaultRates::set_category(FaultCategory category, double total) {
  std::vector<FaultKind> kinds;
  for (FaultKind k : kAll) {
    if (category_of(k) == category) kinds.push_back(k);
  }
  for (FaultKind k : kinds) set(k, total / static_cast<double>(kinds.size()));
}

double FaultRates::total(FaultStage stage) const {
  double sum = 0;
  for (FaultKind k : fault_kinds(stage)) sum += rate(k);
  return sum;
}

std::string FaultRates::validate() const {
  for (FaultKind k : kAll) {
    const double r = rate(k);
    if (!std::isfinite(r) || r < 0 || r > 1)
      return "the rate of " + std::string(to_string(k)) + " must be in [0, 1], not " + std::to_string(r);
  }
  for (FaultStage s : {FaultStage::Problem, FaultStage::Program}) {
    if (total(s) > 1 + 1e-12)
      return std::string("the ") + (s == FaultStage::Problem ? "problem" : "program") +
             " fault rates add up to more than 1 (one answer carries at most one fault)";
  }
  return {};
}

std::optional<FaultKind> FaultRates::draw(FaultStage stage, double u) const {
  double edge = 0;
  for (FaultKind k : fault_kinds(stage)) {
    edge += rate(k);
    if (u < edge) return k;
  }
  return std::nullopt;
}

}  // namespace nesy::llm
