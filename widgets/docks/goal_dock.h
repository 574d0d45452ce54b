#pragma once

#include <QDockWidget>
#include <QStringList>

class QLineEdit;
class QToolButton;

namespace nesy::widgets {

// The operator's goal in plain words ("stack the red block on the green block"). Return
// submits it and adds it to the history, which Up and Down walk like a shell's; the
// Examples button offers the scene's catalogued tasks (the paper's demonstrations on the
// shipped scenes).
class GoalDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit GoalDock(QWidget* parent = nullptr);

  [[nodiscard]] QLineEdit* lineEdit() const { return edit_; }
  [[nodiscard]] QToolButton* examplesButton() const { return examples_; }

  // Goals submitted, oldest first, without repeats in a row; at most kHistoryLimit.
  static constexpr int kHistoryLimit = 50;
  [[nodiscard]] const QStringList& history() const { return history_; }
  // The examples menu's entries; an empty list disables the button.
  void setExamples(const QStringList& goals);

 signals:
  void goalSubmitted(const QString& goal);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void submit();
  void walkHistory(int step);

  QLineEdit* edit_ = nullptr;
  QToolButton* examples_ = nullptr;
  QStringList history_;
  int historyIndex_ = -1;  // -1: editing a new goal; else the history entry shown
  QString draft_;          // what was typed before walking the history
};

}  // namespace nesy::widgets
