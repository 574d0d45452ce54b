#pragma once

#include <QDockWidget>
#include <QString>
#include <vector>

#include "session/session.h"
#include "widgets/models/attempts_model.h"

class QAction;
class QFrame;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSplitter;
class QTreeWidget;
class QTreeWidgetItem;

namespace nesy::widgets {

class AttemptDetailView;

// The attempt history (docs/operator-window.md, issue 9): each replanning round — which stage ran,
// which round of its loop, how it ended (ok, failure code, cancelled, edited by the
// operator), tokens, latency and who answered — beside the selected attempt in full
// (AttemptDetailView). Above it, while a replan is pending, the feedback that replan will
// send, editable; and "Revert to this attempt" for attempts that wrote a description,
// problem or program. The attempts are held once, in an AttemptsModel; list() renders them
// and is for reading only — fill it with setAttempts/appendAttempt.
class AttemptsDock : public QDockWidget {
  Q_OBJECT

 public:
  enum Column {
    NumberColumn,  // Qt::UserRole holds the attempt number
    StageColumn,
    RoundColumn,
    OutcomeColumn,
    TokensColumn,
    LatencyColumn,
    ModelColumn,
    DetailColumn,  // the failure message
    ColumnCount
  };

  explicit AttemptsDock(QWidget* parent = nullptr);

  // Replaces every row; the selected attempt (by number) stays selected when it is still there.
  void setAttempts(const std::vector<session::Attempt>& attempts);
  // One live row; ignored when that number is already listed. When the last row was
  // selected the new one is (the history follows the run unless the operator looks back).
  // It ends a streaming row: the recorded attempt takes its place.
  void appendAttempt(const session::Attempt& attempt);
  // The running attempt's reply as it streams in: a row after the recorded ones ("streaming…",
  // the tokens so far estimated), selected when the last row was, and shown in the detail
  // view's Reply tab as it grows. Not an attempt: count() and selectedAttempt() leave it out.
  void showLiveReply(const ReplyStream& stream);
  // The stream is over without a record (a new attempt started, the step ended): its row goes.
  void clearLiveReply();
  [[nodiscard]] bool hasLiveReply() const { return liveItem_ != nullptr; }
  // The streaming row, null when there is none.
  [[nodiscard]] QTreeWidgetItem* liveReplyItem() const { return liveItem_; }
  [[nodiscard]] int count() const { return model_.count(); }
  // The selected attempt's number, 0 for none.
  [[nodiscard]] int selectedAttempt() const;
  // Selects attempt `number` and shows it; an unknown number (or 0) clears the selection.
  void selectAttempt(int number);
  [[nodiscard]] const AttemptsModel& model() const { return model_; }

  // The feedback the next replan of `stage`'s loop ("formulate", "translate") will send,
  // shown editable; an empty text hides it. Setting the same stage and text again keeps an
  // edit the operator has not used yet (a refresh must not throw away their typing).
  void setPendingFeedback(const QString& stage, const QString& text);
  void clearPendingFeedback();
  [[nodiscard]] bool hasPendingFeedback() const { return !pendingStage_.isEmpty(); }
  [[nodiscard]] QString pendingFeedbackStage() const { return pendingStage_; }
  // The editor's text now, used or not.
  [[nodiscard]] QString pendingFeedback() const;

  [[nodiscard]] QTreeWidget* list() const { return list_; }
  [[nodiscard]] AttemptDetailView* detailView() const { return detail_; }
  [[nodiscard]] QAction* revertAction() const { return revert_; }
  [[nodiscard]] QFrame* pendingFeedbackPanel() const { return pendingPanel_; }
  [[nodiscard]] QPlainTextEdit* pendingFeedbackEditor() const { return pendingEditor_; }
  [[nodiscard]] QPushButton* useFeedbackButton() const { return useFeedback_; }
  [[nodiscard]] QPushButton* discardFeedbackButton() const { return discardFeedback_; }

 signals:
  // "Revert to this attempt": make that attempt's description, problem or program the
  // current one (the lead's wiring calls Pipeline::revert_to).
  void revertRequested(int attemptNumber);
  // "Use this feedback" (or Ctrl+Return in the editor): the operator's text for the pending replan.
  void pendingFeedbackEdited(const QString& text);
  void selectedAttemptChanged(int attemptNumber);

 protected:
  void changeEvent(QEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void buildPendingPanel();
  void fillRow(QTreeWidgetItem* item, const session::Attempt& attempt) const;
  void fillLiveRow(QTreeWidgetItem* item, const ReplyStream& stream) const;
  // Removes the streaming row; true when it was selected.
  bool removeLiveRow();
  void rebuildRows();
  void showSelected();
  void updatePendingButtons();
  void useFeedback();

  AttemptsModel model_;
  QSplitter* splitter_ = nullptr;
  QTreeWidget* list_ = nullptr;
  AttemptDetailView* detail_ = nullptr;
  QAction* revert_ = nullptr;
  QFrame* pendingPanel_ = nullptr;
  QLabel* pendingTitle_ = nullptr;
  QPlainTextEdit* pendingEditor_ = nullptr;
  QPushButton* useFeedback_ = nullptr;
  QPushButton* discardFeedback_ = nullptr;
  QString pendingStage_;
  QString pendingSent_;                  // what the pipeline will send now: as set, or as last used
  int shownNumber_ = -1;                 // the attempt the detail view shows (-1 before the first)
  QTreeWidgetItem* liveItem_ = nullptr;  // the streaming row, always the last
};

}  // namespace nesy::widgets
