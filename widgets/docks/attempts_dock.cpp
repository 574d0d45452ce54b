#include "widgets/docks/attempts_dock.h"

#include <QHeaderView>
#include <QTreeWidget>

namespace nesy::widgets {

AttemptsDock::AttemptsDock(QWidget* parent) : QDockWidget(tr("Attempts"), parent) {
  setObjectName(QStringLiteral("attemptsDock"));
  list_ = new QTreeWidget(this);
  list_->setObjectName(QStringLiteral("attemptsList"));
  list_->setRootIsDecorated(false);
  list_->setUniformRowHeights(true);
  list_->setAlternatingRowColors(true);
  list_->setHeaderLabels({tr("#"), tr("Stage"), tr("Outcome"), tr("Detail")});
  list_->header()->setStretchLastSection(true);
  list_->setColumnWidth(NumberColumn, 40);
  list_->setColumnWidth(StageColumn, 110);
  list_->setColumnWidth(OutcomeColumn, 200);
  setWidget(list_);
}

}  // namespace nesy::widgets
