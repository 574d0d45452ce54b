#include "widgets/docks/diagnostics_dock.h"

#include <QHeaderView>
#include <QTreeWidget>

namespace nesy::widgets {

DiagnosticsDock::DiagnosticsDock(QWidget* parent) : QDockWidget(tr("Diagnostics"), parent) {
  setObjectName(QStringLiteral("diagnosticsDock"));
  list_ = new QTreeWidget(this);
  list_->setObjectName(QStringLiteral("diagnosticsList"));
  list_->setRootIsDecorated(false);
  list_->setUniformRowHeights(true);
  list_->setAlternatingRowColors(true);
  list_->setHeaderLabels({tr("Severity"), tr("Code"), tr("Location"), tr("Message")});
  list_->header()->setStretchLastSection(true);
  list_->setColumnWidth(SeverityColumn, 70);
  list_->setColumnWidth(CodeColumn, 150);
  list_->setColumnWidth(LocationColumn, 70);
  setWidget(list_);
}

}  // namespace nesy::widgets
