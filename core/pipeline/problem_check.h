#pragma once

// Stage 4 (docs/pipeline.md): everything that can be said about an LLM's problem before the
// planner runs, each finding a located diagnostic with a docs/pipeline.md failure code:
//  - syntax (problem.syntax) and names, arities, types, the domain's name
//    (problem.semantic.unknown-name), from core/pddl's analysis;
//  - the domain's state invariants (problem.semantic.invariant): each block in exactly one
//    place, clear iff nothing on it, one block directly on a section, holding xor arm-empty;
//  - the perception cross-check (problem.semantic.perception-mismatch): every :init atom
//    the camera can judge against the atoms derived from the detections, with the evidence;
//  - the goal cross-check (problem.semantic.goal-mismatch): when the operator's goal is a
//    task of the scene's catalogue, the :goal against that task's structured goal.
// Semantic checks run only on a problem that reads cleanly, so the LLM is not sent a
// cascade of follow-on errors.

#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "pddl/source_text.h"
#include "perception/perceived_atoms.h"
#include "session/session.h"
#include "world/goal.h"

namespace nesy::pipeline {

inline constexpr const char* kProblemFile = "problem.pddl";

struct ProblemCheckInput {
  const pddl::SourceText* domain = nullptr;
  std::string problem_text;
  const perception::PerceivedAtoms* perceived = nullptr;  // null: no cross-check
  const world::StructuredGoal* expected_goal = nullptr;   // null: goal not in the catalogue
};

struct ProblemCheck {
  std::optional<pddl::Domain> domain;
  std::optional<pddl::Problem> problem;  // set when it reads cleanly (semantic findings may remain)
  std::vector<session::Diagnostic> diagnostics;
  std::string failure;   // the failure code of the first error; "" = clean
  std::string message;   // its one-line message
  std::string feedback;  // every error in compiler form with the offending line, for the LLM
  [[nodiscard]] bool ok() const { return failure.empty(); }
};

[[nodiscard]] ProblemCheck check_problem(const ProblemCheckInput& input);

// The docs/pipeline.md code of a core/pddl diagnostic code.
[[nodiscard]] std::string failure_code_of(const std::string& pddl_code);

// The positive atoms of a conjunctive goal (the blocks-world goals LLMs write).
[[nodiscard]] std::vector<pddl::Atom> goal_atoms_of(const pddl::Condition& goal);

[[nodiscard]] session::Diagnostic to_session(const pddl::Diagnostic& diagnostic);

}  // namespace nesy::pipeline
