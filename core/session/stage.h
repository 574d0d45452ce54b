#pragma once

// The ten stages of docs/pipeline.md. Every attempt of a session is of one stage; the names
// are what a session file and `nesyplan run --json` write, so they are stable. Only the
// session file's reader and writer (and the JSON/text a front end prints) turn a stage into
// its name or back; everything else compares the enum.

#include <array>
#include <optional>
#include <string_view>

namespace nesy::session {

enum class Stage { Perceive, Describe, Formulate, Check, Plan, Translate, CheckCode, DryRun, Approve, Dispatch };

inline constexpr std::array<Stage, 10> kStages{Stage::Perceive, Stage::Describe,  Stage::Formulate, Stage::Check,
                                               Stage::Plan,     Stage::Translate, Stage::CheckCode, Stage::DryRun,
                                               Stage::Approve,  Stage::Dispatch};

// "perceive", "describe", "formulate", "check", "plan", "translate", "check-code",
// "dry-run", "approve", "dispatch".
[[nodiscard]] std::string_view to_string(Stage stage);
[[nodiscard]] std::optional<Stage> parse_stage(std::string_view name);

// The stages that ask the LLM: describe, formulate, translate.
[[nodiscard]] bool asks_llm(Stage stage);

// The replanning loop a stage belongs to, named by the LLM stage that loop repeats: formulate,
// check and plan are the problem loop (Stage::Formulate); translate, check-code and dry-run the
// program loop (Stage::Translate). nullopt for the stages of neither.
[[nodiscard]] std::optional<Stage> loop_of(Stage stage);

// The stages whose attempts hold a check's findings for an artifact: check (the problem),
// check-code and dry-run (the program).
[[nodiscard]] bool checks_an_artifact(Stage stage);

}  // namespace nesy::session
