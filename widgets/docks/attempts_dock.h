#pragma once

#include <QDockWidget>

class QTreeWidget;

namespace nesy::widgets {

// The attempt history: each replanning round — which stage ran, what failed (failure code),
// what was sent and what came back.
class AttemptsDock : public QDockWidget {
  Q_OBJECT

 public:
  enum Column { NumberColumn, StageColumn, OutcomeColumn, DetailColumn };

  explicit AttemptsDock(QWidget* parent = nullptr);

  [[nodiscard]] QTreeWidget* list() const { return list_; }

 private:
  QTreeWidget* list_ = nullptr;
};

}  // namespace nesy::widgets
