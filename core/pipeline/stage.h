#pragma once

// The ten stages of docs/pipeline.md, by name. The names are the `stage` of every attempt in a
// session file and in `nesyplan run --json`, so they are stable.

#include <array>
#include <optional>
#include <string_view>

namespace nesy::pipeline {

enum class Stage { Perceive, Describe, Formulate, Check, Plan, Translate, CheckCode, DryRun, Approve, Dispatch };

inline constexpr std::array<Stage, 10> kStages{Stage::Perceive, Stage::Describe,  Stage::Formulate, Stage::Check,
                                               Stage::Plan,     Stage::Translate, Stage::CheckCode, Stage::DryRun,
                                               Stage::Approve,  Stage::Dispatch};

// "perceive", "describe", "formulate", "check", "plan", "translate", "check-code",
// "dry-run", "approve", "dispatch".
[[nodiscard]] std::string_view to_string(Stage stage);
[[nodiscard]] std::optional<Stage> parse_stage(std::string_view name);

// The stages that ask the LLM.
[[nodiscard]] bool asks_llm(Stage stage);

}  // namespace nesy::pipeline
