#pragma once

#include <QToolBar>

class QToolButton;

namespace nesy::widgets {

class ActionRegistry;

// The toolbar that walks the operator through the stages (docs/operator-window.md):
// Describe › Formulate › Plan › Translate › Dry-run › Approve › Dispatch | Replan | STOP.
// It cannot be moved, floated or hidden, so STOP stays on screen.
class ActionBar : public QToolBar {
  Q_OBJECT

 public:
  explicit ActionBar(const ActionRegistry& registry, QWidget* parent = nullptr);

  [[nodiscard]] QToolButton* stopButton() const { return stopButton_; }
  // The bar's buttons, left to right (the stages, Replan, Edit, STOP): the window's tab order
  // walks them in this order.
  [[nodiscard]] QList<QToolButton*> buttons() const;
  // As wide as all its buttons: the window cannot get so narrow that STOP moves into the
  // toolbar's overflow menu.
  [[nodiscard]] QSize minimumSizeHint() const override { return sizeHint(); }

 private:
  QToolButton* stopButton_ = nullptr;
};

}  // namespace nesy::widgets
