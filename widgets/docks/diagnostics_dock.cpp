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
  // The same findings again (a live re-check of unchanged text): the rows, and the
  // operator's selection in them, stay.
  if (shown_ && diagnostics == *shown_) return;
  shown_ = diagnostics;
  list_->clear();
  for (const nesy::session::Diagnostic& d : diagnostics) {
    auto* item = new QTreeWidgetItem(list_);
    item->setText(SeverityColumn, severityText(d.severity));
    item->setText(CodeColumn, QString::fromStdString(d.code));
    item->setText(LocationColumn, d.line > 0 ? QStringLiteral("%1:%2").arg(d.line).arg(d.column) : QStringLiteral("—"));
    item->setText(MessageColumn, QString::fromStdString(d.message));
    item->setData(LocationColumn, LineRole, d.line);
    item->setData(LocationColumn, ColumnRole, d.column);
    // The hint, else the message itself (a long one is cut off in its column).
    item->setToolTip(MessageColumn, QString::fromStdString(d.hint.empty() ? d.message : d.hint));
    item->setToolTip(CodeColumn, QString::fromStdString(d.code));
  }
  // The code and the place are short and must be read whole; the message takes the rest.
  list_->resizeColumnToContents(CodeColumn);
  list_->resizeColumnToContents(LocationColumn);
}

void DiagnosticsDock::setSubject(const QString& subject) {
  subject_ = subject;
  setWindowTitle(subject.isEmpty() ? tr("Diagnostics") : tr("Diagnostics: %1").arg(subject));
}

QString DiagnosticsDock::severityText(const std::string& severity) {
  if (severity == "error") return tr("error");
  if (severity == "warning") return tr("warning");
  if (severity == "note") return tr("note");
  return QString::fromStdString(severity);
}

void DiagnosticsDock::activate(QTreeWidgetItem* item) {
  if (item == nullptr) return;
  const int line = item->data(LocationColumn, LineRole).toInt();
  if (line > 0) emit diagnosticActivated(line, item->data(LocationColumn, ColumnRole).toInt());
}

}  // namespace nesy::widgets
