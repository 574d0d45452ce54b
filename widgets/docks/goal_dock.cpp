#include "widgets/docks/goal_dock.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>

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
  edit_->setToolTip(tr("What the arms should achieve, in plain words. Press Return to submit."));
  layout->addWidget(edit_, 1);

  auto* hint = new QLabel(QStringLiteral("⏎"), body);
  hint->setEnabled(false);
  layout->addWidget(hint);

  connect(edit_, &QLineEdit::returnPressed, this, [this] {
    const QString goal = edit_->text().trimmed();
    if (!goal.isEmpty()) emit goalSubmitted(goal);
  });
  setWidget(body);
}

}  // namespace nesy::widgets
