#include "widgets/models/attempts_model.h"

#include <algorithm>

#include "pipeline/pipeline.h"

namespace nesy::widgets {

namespace {

// The artifact an attempt's diff is about: its own, or the one the stage judged or used.
ArtifactKind comparedKindOf(session::Stage stage) {
  // A check judges the artifact of its loop's LLM stage.
  return artifactKindOf(session::loop_of(stage).value_or(stage));
}

bool isVersionOf(const session::Attempt& a, ArtifactKind kind) {
  return artifactKindOf(a.stage) == kind && !a.artifact.empty();
}

}  // namespace

ArtifactKind artifactKindOf(session::Stage stage) {
  switch (stage) {
    case session::Stage::Describe:
      return ArtifactKind::Description;
    case session::Stage::Formulate:
      return ArtifactKind::Problem;
    case session::Stage::Translate:
      return ArtifactKind::Program;
    default:
      return ArtifactKind::None;
  }
}

AttemptOutcome outcomeOf(const session::Attempt& attempt) {
  if (attempt.cancelled || attempt.failure == pipeline::kCancelledCode) return AttemptOutcome::Cancelled;
  if (!attempt.failure.empty()) return AttemptOutcome::Failed;
  if (attempt.edited_by_operator) return AttemptOutcome::EditedByOperator;
  return AttemptOutcome::Ok;
}

bool isRevertible(const session::Attempt& attempt) {
  return artifactKindOf(attempt.stage) != ArtifactKind::None && !attempt.artifact.empty();
}

double latencyOf(const session::Attempt& attempt) {
  return attempt.llm_seconds > 0 ? attempt.llm_seconds : attempt.seconds;
}

bool AttemptsModel::append(const session::Attempt& attempt) {
  if (find(attempt.number) != nullptr) return false;
  attempts_.push_back(attempt);
  return true;
}

const session::Attempt* AttemptsModel::find(int number) const {
  const auto it = std::find_if(attempts_.begin(), attempts_.end(),
                               [number](const session::Attempt& a) { return a.number == number; });
  return it == attempts_.end() ? nullptr : &*it;
}

AttemptsModel::DiffPair AttemptsModel::diffFor(int number) const {
  const auto at = std::find_if(attempts_.begin(), attempts_.end(),
                               [number](const session::Attempt& a) { return a.number == number; });
  if (at == attempts_.end()) return {};
  const ArtifactKind kind = comparedKindOf(at->stage);
  if (kind == ArtifactKind::None) return {};
  // Walk back from the attempt (inclusive) to the subject, then on to the version before it.
  // An answer of formulate or translate without an artifact has nothing to show: no subject.
  const auto rat = std::make_reverse_iterator(at + 1);
  const auto subject = std::find_if(rat, attempts_.rend(), [kind](const auto& a) { return isVersionOf(a, kind); });
  if (subject == attempts_.rend() || (artifactKindOf(at->stage) != ArtifactKind::None && subject != rat)) return {};
  const auto baseline =
      std::find_if(subject + 1, attempts_.rend(), [kind](const auto& a) { return isVersionOf(a, kind); });
  return {&*subject, baseline == attempts_.rend() ? nullptr : &*baseline};
}

}  // namespace nesy::widgets
