#pragma once

#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>

namespace nesy::widgets {

// The plan timeline's canvas: one lane per arm, each plan action a block at its times on the
// lane of the arm that executes it in the dry run (OperatorController::showPlan); before a
// dry run, one lane with the plan in order.
class PlanTimelineView : public QWidget {
  Q_OBJECT

 public:
  struct Action {
    int lane = 0;      // index into laneNames(): 0 left arm, 1 right arm
    double start = 0;  // seconds in the dry run, or step slots before one
    double end = 1;
    QString text;   // "(unstack blue red)"
    int step = -1;  // its index in the plan
  };

  explicit PlanTimelineView(QWidget* parent = nullptr);

  [[nodiscard]] QStringList laneNames() const { return lanes_; }
  void setLanes(const QStringList& names);
  // An empty list shows the "no plan yet" hint.
  void setActions(QList<Action> actions, double makespan);
  [[nodiscard]] double makespan() const { return makespan_; }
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
  double makespan_ = 0;
  int highlighted_ = -1;
};

}  // namespace nesy::widgets
