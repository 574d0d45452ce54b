#include "widgets/action_bar.h"

#include <QAction>
#include <QLabel>
#include <QSizePolicy>
#include <QToolButton>

#include "widgets/action_registry.h"

namespace nesy::widgets {

ActionBar::ActionBar(const ActionRegistry& registry, QWidget* parent) : QToolBar(tr("Action bar"), parent) {
  setObjectName(QStringLiteral("actionBar"));
  setMovable(false);
  setFloatable(false);
  setAllowedAreas(Qt::TopToolBarArea);
  setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  setIconSize(QSize(16, 16));
  // Hiding the bar would hide STOP: the bar is not listed in any menu.
  toggleViewAction()->setVisible(false);

  const QList<QAction*> stages = registry.stageActions();
  for (qsizetype i = 0; i < stages.size(); ++i) {
    if (i > 0) {
      auto* chevron = new QLabel(QStringLiteral("›"), this);
      chevron->setObjectName(QStringLiteral("stageChevron"));
      chevron->setEnabled(false);  // drawn in the muted text colour
      chevron->setContentsMargins(2, 0, 2, 0);
      addWidget(chevron);
    }
    addAction(stages[i]);
  }
  addSeparator();
  addAction(registry.action(ActionId::Replan));
  addAction(registry.action(ActionId::Edit));

  auto* spacer = new QWidget(this);
  spacer->setObjectName(QStringLiteral("actionBarSpacer"));
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  addWidget(spacer);

  QAction* stop = registry.action(ActionId::Stop);
  addAction(stop);
  stopButton_ = qobject_cast<QToolButton*>(widgetForAction(stop));
  Q_ASSERT(stopButton_ != nullptr);
  // QToolBar makes its buttons NoFocus; the operator walks the stages with Tab too (Space
  // presses the focused one). Disabled stages are skipped by Tab, so the walk lands on the
  // stages that can run now, and on STOP.
  for (QAction* action : actions())
    if (auto* button = qobject_cast<QToolButton*>(widgetForAction(action))) button->setFocusPolicy(Qt::TabFocus);
  stopButton_->setObjectName(QStringLiteral("stopButton"));
  stopButton_->setMinimumWidth(96);
  stopButton_->setStyleSheet(
      QStringLiteral("QToolButton#stopButton { background-color: #c62828; color: white; font-weight: bold;"
                     " border: 1px solid #8e0000; border-radius: 4px; padding: 4px 14px; }"
                     "QToolButton#stopButton:hover { background-color: #d32f2f; }"
                     "QToolButton#stopButton:pressed { background-color: #8e0000; }"));
}

QList<QToolButton*> ActionBar::buttons() const {
  QList<QToolButton*> result;
  for (QAction* action : actions())
    if (auto* button = qobject_cast<QToolButton*>(widgetForAction(action))) result.append(button);
  return result;
}

}  // namespace nesy::widgets
