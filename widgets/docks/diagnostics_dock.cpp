#include "widgets/docks/diagnostics_dock.h"

#include <QHeaderView>
#include <QStyle>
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
  list_->setToolTip(tr("Click a diagnostic (or press Enter on it) to go to its place in the text"));
  // Enter and double-click activate; a click jumps too, unless the style already treats a
  // single click as activation (then it would jump twice).
  connect(list_, &QTreeWidget::itemActivated, this, &DiagnosticsDock::activate);
  if (!list_->style()->styleHint(QStyle::SH_ItemView_ActivateItemOnSingleClick, nullptr, list_))
    connect(list_, &QTreeWidget::itemClicked, this, &DiagnosticsDock::activate);
  setWidget(list_);
}

void DiagnosticsDock::setDiagnostics(const std::vector<nesy::session::Diagnostic>& diagnostics) {
  list_->clear();
  for (const nesy::session::Diagnostic& d : diagnostics) {
    auto* item = new QTreeWidgetItem(list_);
    item->setText(SeverityColumn, QString::fromStdString(d.severity));
    item->setText(CodeColumn, QString::fromStdString(d.code));
    item->setText(LocationColumn, d.line > 0 ? QStringLiteral("%1:%2").arg(d.line).arg(d.column) : QStringLiteral("—"));
    item->setText(MessageColumn, QString::fromStdString(d.message));
    item->setData(LocationColumn, LineRole, d.line);
    item->setData(LocationColumn, ColumnRole, d.column);
    if (!d.hint.empty()) item->setToolTip(MessageColumn, QString::fromStdString(d.hint));
  }
}

void DiagnosticsDock::activate(QTreeWidgetItem* item) {
  if (item == nullptr) return;
  const int line = item->data(LocationColumn, LineRole).toInt();
  if (line > 0) emit diagnosticActivated(line, item->data(LocationColumn, ColumnRole).toInt());
}

}  // namespace nesy::widgets
