#pragma once

#include <QDockWidget>

class QLineEdit;

namespace nesy::widgets {

// The operator's goal in plain words ("stack the red block on the green block").
// Return submits it.
class GoalDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit GoalDock(QWidget* parent = nullptr);

  [[nodiscard]] QLineEdit* lineEdit() const { return edit_; }

 signals:
  void goalSubmitted(const QString& goal);

 private:
  QLineEdit* edit_ = nullptr;
};

}  // namespace nesy::widgets
