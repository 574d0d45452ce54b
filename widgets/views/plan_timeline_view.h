#pragma once

#include <QStringList>
#include <QWidget>

namespace nesy::widgets {

// The plan timeline's canvas: one lane per arm. Empty for now (no plan yet); the plan's
// actions become blocks on these lanes once planning is wired (DESIGN.md §6).
class PlanTimelineView : public QWidget {
  Q_OBJECT

 public:
  explicit PlanTimelineView(QWidget* parent = nullptr);

  [[nodiscard]] QStringList laneNames() const { return lanes_; }
  [[nodiscard]] QSize sizeHint() const override { return {800, 96}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {200, 64}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QStringList lanes_;
};

}  // namespace nesy::widgets
