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
    QString text;   // "(unstack blue red)"
    int step = -1;  // its index in the plan
  };

  explicit PlanTimelineView(QWidget* parent = nullptr);

  [[nodiscard]] QStringList laneNames() const { return lanes_; }
  // An empty list shows the "no plan yet" hint.
  void setActions(QList<Action> actions, int makespan);
  [[nodiscard]] const QList<Action>& actions() const { return actions_; }
  // The running (or previewed) plan step, drawn highlighted; -1 for none.
  void setHighlightedStep(int step);
  [[nodiscard]] int highlightedStep() const { return highlighted_; }
  // Where action `index` of actions() is drawn (empty when it is not).
  [[nodiscard]] QRect blockRect(int index) const;

 signals:
  // The operator clicked an action's block: preview the state after that plan step.
  void stepClicked(int step);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  [[nodiscard]] QSize sizeHint() const override { return {800, 96}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {200, 64}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QStringList lanes_;
  struct Layout {  // shared by painting and hit-testing
    int labelWidth = 0;
    int laneHeight = 0;
    QRect tracks;
  };
  [[nodiscard]] Layout layout() const;

  QList<Action> actions_;
  int makespan_ = 0;
  int highlighted_ = -1;
};

}  // namespace nesy::widgets
