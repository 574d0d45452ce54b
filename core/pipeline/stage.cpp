#include "pipeline/stage.h"

namespace nesy::pipeline {

std::string_view to_string(Stage stage) {
  switch (stage) {
    case Stage::Perceive:
      return "perceive";
    case Stage::Describe:
      return "describe";
    case Stage::Formulate:
      return "formulate";
    case Stage::Check:
      return "check";
    case Stage::Plan:
      return "plan";
    case Stage::Translate:
      return "translate";
    case Stage::CheckCode:
      return "check-code";
    case Stage::DryRun:
      return "dry-run";
    case Stage::Approve:
      return "approve";
    case Stage::Dispatch:
      return "dispatch";
  }
  return "unknown";
}

std::optional<Stage> parse_stage(std::string_view name) {
  for (Stage s : kStages)
    if (to_string(s) == name) return s;
  return std::nullopt;
}

bool asks_llm(Stage stage) {
  return stage == Stage::Describe || stage == Stage::Formulate || stage == Stage::Translate;
}

}  // namespace nesy::pipeline
