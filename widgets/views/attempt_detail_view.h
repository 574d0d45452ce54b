#pragma once

#include <QTabWidget>

#include "session/session.h"

class QLabel;
class QPlainTextEdit;
class QTreeWidget;

namespace nesy::widgets {

class TextDiffView;

// One attempt of the history in full (docs/operator-window.md "what failed, what was sent, what came
// back, diff between versions"): the prompt, the feedback it carried, the reply, the
// artifact, the diff of the artifact against its previous version and the diagnostics.
// Read-only; the attempts dock chooses which attempt and which versions to compare.
class AttemptDetailView : public QTabWidget {
  Q_OBJECT

 public:
  enum Tab { PromptTab, FeedbackTab, ReplyTab, ArtifactTab, DiffTab, DiagnosticsTab };
  enum DiagnosticColumn { SeverityColumn, CodeColumn, LocationColumn, MessageColumn };

  explicit AttemptDetailView(QWidget* parent = nullptr);

  // Shows `attempt`; the diff tab shows how `diffSubject`'s artifact differs from
  // `diffBaseline`'s (AttemptsModel::diffFor): nothing to compare when either is null.
  void showAttempt(const session::Attempt& attempt, const session::Attempt* diffSubject,
                   const session::Attempt* diffBaseline);
  // No attempt selected: every tab shows the hint to select one.
  void showNoAttempt();
  // The attempt shown, 0 for none.
  [[nodiscard]] int attemptNumber() const { return number_; }

  [[nodiscard]] QPlainTextEdit* promptView() const { return prompt_; }
  [[nodiscard]] QPlainTextEdit* feedbackView() const { return feedback_; }
  [[nodiscard]] QPlainTextEdit* replyView() const { return reply_; }
  [[nodiscard]] QPlainTextEdit* artifactView() const { return artifact_; }
  [[nodiscard]] TextDiffView* diffView() const { return diff_; }
  // "Problem of attempt #5 against attempt #2": which versions the diff compares.
  [[nodiscard]] QLabel* diffCaption() const { return diffCaption_; }
  [[nodiscard]] QTreeWidget* diagnosticsList() const { return diagnostics_; }

 private:
  void retitle();

  QPlainTextEdit* prompt_ = nullptr;
  QPlainTextEdit* feedback_ = nullptr;
  QPlainTextEdit* reply_ = nullptr;
  QPlainTextEdit* artifact_ = nullptr;
  TextDiffView* diff_ = nullptr;
  QLabel* diffCaption_ = nullptr;
  QTreeWidget* diagnostics_ = nullptr;
  int number_ = 0;
};

}  // namespace nesy::widgets
