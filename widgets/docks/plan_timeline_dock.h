#pragma once

#include <QDockWidget>

namespace nesy::widgets {

class PlanTimelineView;

// The plan timeline: one lane per arm, each action a block (docs/operator-window.md).
class PlanTimelineDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit PlanTimelineDock(QWidget* parent = nullptr);

  [[nodiscard]] PlanTimelineView* view() const { return view_; }

 private:
  PlanTimelineView* view_ = nullptr;
};

}  // namespace nesy::widgets
