#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "session/session.h"
#include "widgets/reply_stream.h"

namespace nesy::widgets {

// Which of the session's current artifacts an attempt wrote: what a revert restores and
// what the diff tab compares. Only describe, formulate and translate write one (the
// description, the problem PDDL, the program); every other stage's artifact is a summary of
// its work (a check's findings, the plan, a trace), which nothing restores.
enum class ArtifactKind { None, Description, Problem, Program };

// How an attempt ended, as the history shows it.
enum class AttemptOutcome { Ok, Failed, Cancelled, EditedByOperator };

[[nodiscard]] ArtifactKind artifactKindOf(session::Stage stage);
[[nodiscard]] AttemptOutcome outcomeOf(const session::Attempt& attempt);
// Reverting makes sense: a description, problem or program attempt that left one.
[[nodiscard]] bool isRevertible(const session::Attempt& attempt);
// The latency the history shows: the LLM call's, else the stage's wall time.
[[nodiscard]] double latencyOf(const session::Attempt& attempt);

// The attempt history of one session: the one copy of the attempts the attempts dock's rows
// and its detail view are drawn from. Not a Qt item model: the dock renders it into a
// QTreeWidget, which code outside the dock only reads.
class AttemptsModel {
 public:
  void setAttempts(std::vector<session::Attempt> attempts) { attempts_ = std::move(attempts); }
  // False when an attempt with that number is already there (a live row the session's
  // rebuild repeats).
  bool append(const session::Attempt& attempt);

  [[nodiscard]] const std::vector<session::Attempt>& attempts() const { return attempts_; }
  [[nodiscard]] int count() const { return static_cast<int>(attempts_.size()); }
  // nullptr when there is no attempt `number`.
  [[nodiscard]] const session::Attempt* find(int number) const;

  // The running attempt's reply while it streams in (not an attempt yet: none is recorded
  // until it completes, and then its record replaces this).
  void setLive(std::optional<ReplyStream> live) { live_ = std::move(live); }
  [[nodiscard]] const std::optional<ReplyStream>& live() const { return live_; }
  // The number the running attempt will be recorded under: the one after the last.
  [[nodiscard]] int liveNumber() const { return attempts_.empty() ? 1 : attempts_.back().number + 1; }

  // What the diff tab of attempt `number` compares, by artifact kind rather than by stage:
  // formulate and check share the problem, translate, check-code and dry-run the program.
  // So a failed check shows how the problem it rejected differs from the one before it —
  // the change the fix request has to undo — and a formulate after a replan shows what the
  // repair changed.
  //  - subject: the attempt itself when it wrote a description, problem or program; for
  //    check and plan the last formulate before it, for check-code and dry-run the last
  //    translate before it; nullptr for the other stages.
  //  - baseline: the last attempt before the subject that wrote the same kind of artifact
  //    (a non-empty one: an answer without an artifact is no version); nullptr when the
  //    subject is the first version.
  struct DiffPair {
    const session::Attempt* subject = nullptr;
    const session::Attempt* baseline = nullptr;
  };
  [[nodiscard]] DiffPair diffFor(int number) const;

 private:
  std::vector<session::Attempt> attempts_;
  std::optional<ReplyStream> live_;
};

}  // namespace nesy::widgets
