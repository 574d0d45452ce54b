#pragma once

#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>

namespace nesy::widgets {

// The plan timeline's canvas (DESIGN.md §6): one lane per arm, each plan action a block
// placed in the step slots of the planner's two-arm schedule.
class PlanTimelineView : public QWidget {
  Q_OBJECT

 public:
  struct Action {
    int lane = 0;   // 0 left arm, 1 right arm
    int start = 0;  // step slots
    int end = 1;
    QString text;  // "(unstack blue red)"
  };

  explicit PlanTimelineView(QWidget* parent = nullptr);

  [[nodiscard]] QStringList laneNames() const { return lanes_; }
  // An empty list shows the "no plan yet" hint.
  void setActions(QList<Action> actions, int makespan);
  [[nodiscard]] const QList<Action>& actions() const { return actions_; }
  [[nodiscard]] QSize sizeHint() const override { return {800, 96}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {200, 64}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QStringList lanes_;
  QList<Action> actions_;
  int makespan_ = 0;
};

}  // namespace nesy::widgets
