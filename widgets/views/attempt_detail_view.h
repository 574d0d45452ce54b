#pragma once

#include <QString>
#include <QTabWidget>

#include "session/session.h"
#include "widgets/reply_stream.h"

class QLabel;
class QPlainTextEdit;
class QTreeWidget;

namespace nesy::widgets {

class TextDiffView;

// One attempt of the history in full (docs/operator-window.md "what failed, what was sent, what came
// back, diff between versions"): the prompt, the feedback it carried, the reply (over a line
// with its tokens and, streamed, its first token's time and rate), the model's reasoning
// where the server returned it apart (never part of the artifact), the artifact, the diff of
// the artifact against its previous version and the diagnostics. Or, while an LLM stage
// runs, the reply as it streams in ("Reply (streaming…)"). Read-only; the attempts dock
// chooses which attempt and which versions to compare.
class AttemptDetailView : public QTabWidget {
  Q_OBJECT

 public:
  enum Tab { PromptTab, FeedbackTab, ReplyTab, ReasoningTab, ArtifactTab, DiffTab, DiagnosticsTab };
  enum DiagnosticColumn { SeverityColumn, CodeColumn, LocationColumn, MessageColumn };

  explicit AttemptDetailView(QWidget* parent = nullptr);

  // Shows `attempt`; the diff tab shows how `diffSubject`'s artifact differs from
  // `diffBaseline`'s (AttemptsModel::diffFor): nothing to compare when either is null.
  void showAttempt(const session::Attempt& attempt, const session::Attempt* diffSubject,
                   const session::Attempt* diffBaseline);
  // No attempt selected: every tab shows the hint to select one.
  void showNoAttempt();
  // The running attempt `number`'s reply so far. Called again as it grows, the new text is
  // added at the end (the view stays where the operator scrolled it, or follows the end).
  void showLiveReply(const ReplyStream& stream, int number);
  // The attempt shown, 0 for none (also while the live reply is shown: it is no attempt yet).
  [[nodiscard]] int attemptNumber() const { return number_; }
  [[nodiscard]] bool showsLiveReply() const { return live_; }

  [[nodiscard]] QPlainTextEdit* promptView() const { return prompt_; }
  [[nodiscard]] QPlainTextEdit* feedbackView() const { return feedback_; }
  [[nodiscard]] QPlainTextEdit* replyView() const { return reply_; }
  // Above the reply: its tokens (or "tokens unknown"), reasoning tokens, first token, rate.
  [[nodiscard]] QLabel* replyCaption() const { return replyCaption_; }
  [[nodiscard]] QPlainTextEdit* reasoningView() const { return reasoning_; }
  [[nodiscard]] QPlainTextEdit* artifactView() const { return artifact_; }
  [[nodiscard]] TextDiffView* diffView() const { return diff_; }
  // "Problem of attempt #5 against attempt #2": which versions the diff compares.
  [[nodiscard]] QLabel* diffCaption() const { return diffCaption_; }
  [[nodiscard]] QTreeWidget* diagnosticsList() const { return diagnostics_; }

 private:
  void retitle();
  // The live reply is no longer shown: its views stop following their end.
  void endLive();

  QPlainTextEdit* prompt_ = nullptr;
  QPlainTextEdit* feedback_ = nullptr;
  QLabel* replyCaption_ = nullptr;
  QPlainTextEdit* reply_ = nullptr;
  QPlainTextEdit* reasoning_ = nullptr;
  QPlainTextEdit* artifact_ = nullptr;
  TextDiffView* diff_ = nullptr;
  QLabel* diffCaption_ = nullptr;
  QTreeWidget* diagnostics_ = nullptr;
  int number_ = 0;
  bool live_ = false;
  int liveNumber_ = 0;  // the attempt whose live reply is shown
  QString liveText_;    // what the reply and reasoning views were given of it
  QString liveReasoning_;
};

}  // namespace nesy::widgets
