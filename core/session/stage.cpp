#include "session/stage.h"

namespace nesy::session {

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

std::optional<Stage> loop_of(Stage stage) {
  switch (stage) {
    case Stage::Formulate:
    case Stage::Check:
    case Stage::Plan:
      return Stage::Formulate;
    case Stage::Translate:
    case Stage::CheckCode:
    case Stage::DryRun:
      return Stage::Translate;
    case Stage::Perceive:
    case Stage::Describe:
    case Stage::Approve:
    case Stage::Dispatch:
      return std::nullopt;
  }
  return std::nullopt;
}

bool checks_an_artifact(Stage stage) {
  return stage == Stage::Check || stage == Stage::CheckCode || stage == Stage::DryRun;
}

}  // namespace nesy::session
