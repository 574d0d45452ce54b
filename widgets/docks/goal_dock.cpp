#include "widgets/docks/goal_dock.h"

#include <QAction>
#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QToolButton>
#include <utility>

namespace nesy::widgets {

GoalDock::GoalDock(QWidget* parent) : QDockWidget(tr("Goal"), parent) {
  setObjectName(QStringLiteral("goalDock"));
  auto* body = new QWidget(this);
  auto* layout = new QHBoxLayout(body);
  layout->setContentsMargins(6, 4, 6, 6);
  edit_ = new QLineEdit(body);
  edit_->setObjectName(QStringLiteral("goalEdit"));
  edit_->setPlaceholderText(tr("e.g. Stack the red block on the green block"));
  edit_->setClearButtonEnabled(true);
  edit_->setToolTip(
      tr("What the arms should achieve, in plain words. Return submits it; Up and Down walk the goals given before."));
  edit_->installEventFilter(this);
  layout->addWidget(edit_, 1);
  examples_ = new QToolButton(body);
  examples_->setObjectName(QStringLiteral("goalExamplesButton"));
  examples_->setText(tr("E&xamples"));
  examples_->setToolTip(tr("Goals this scene's task catalogue knows (the paper's demonstrations)"));
  examples_->setPopupMode(QToolButton::InstantPopup);
  examples_->setMenu(new QMenu(examples_));
  examples_->setEnabled(false);
  layout->addWidget(examples_);
  connect(edit_, &QLineEdit::returnPressed, this, &GoalDock::submit);
  setWidget(body);
}

void GoalDock::setExamples(const QStringList& goals) {
  QMenu* menu = examples_->menu();
  menu->clear();
  for (const QString& goal : goals) {
    QAction* action = menu->addAction(goal);
    connect(action, &QAction::triggered, this, [this, goal] {
      edit_->setText(goal);
      edit_->setFocus();
    });
  }
  examples_->setEnabled(!goals.isEmpty());
}

void GoalDock::submit() {
  const QString goal = edit_->text().trimmed();
  if (goal.isEmpty()) return;
  if (history_.isEmpty() || history_.last() != goal) history_.append(goal);
  while (history_.size() > kHistoryLimit) history_.removeFirst();
  historyIndex_ = -1;
  emit goalSubmitted(goal);
}

void GoalDock::walkHistory(int step) {
  if (history_.isEmpty()) return;
  if (historyIndex_ < 0) {
    if (step > 0) return;  // already at the newest: the draft
    draft_ = edit_->text();
    historyIndex_ = static_cast<int>(history_.size());
  }
  const int next = historyIndex_ + step;
  if (next < 0) return;
  if (next >= history_.size()) {
    historyIndex_ = -1;
    edit_->setText(draft_);
    return;
  }
  historyIndex_ = next;
  edit_->setText(history_.at(next));
}

bool GoalDock::eventFilter(QObject* watched, QEvent* event) {
  if (watched == edit_ && event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Up || key == Qt::Key_Down) {
      walkHistory(key == Qt::Key_Up ? -1 : 1);
      return true;
    }
  }
  return QDockWidget::eventFilter(watched, event);
}

}  // namespace nesy::widgets
