#include "widgets/docks/program_dock.h"

#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "widgets/views/program_highlighter.h"

namespace nesy::widgets {

namespace {

enum FindingColumn { LocationColumn, MessageColumn };

// The outcome colours follow the palette's text colour, tinted, so both themes read.
QString tinted(const QPalette& palette, bool ok) {
  const bool dark = palette.color(QPalette::Base).lightness() < 128;
  if (ok) return dark ? QStringLiteral("#7fd17f") : QStringLiteral("#1e7a1e");
  return dark ? QStringLiteral("#ff8a80") : QStringLiteral("#b71c1c");
}

}  // namespace

ProgramDock::ProgramDock(QWidget* parent) : QDockWidget(tr("Program"), parent) {
  setObjectName(QStringLiteral("programDock"));

  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);

  editor_ = new CodeEditor(body);
  editor_->setObjectName(QStringLiteral("programEditor"));
  editor_->setPlaceholderText(tr("The robot program appears here after Translate."));
  highlighter_ = new ProgramHighlighter(editor_->document());
  layout->addWidget(editor_, 1);

  staticLabel_ = new QLabel(body);
  staticLabel_->setObjectName(QStringLiteral("programStaticCheckLabel"));
  staticLabel_->setContentsMargins(6, 0, 6, 0);
  staticLabel_->setToolTip(tr("The check of the program before it runs: syntax, names, primitives, arguments"));
  layout->addWidget(staticLabel_);

  findings_ = new QTreeWidget(body);
  findings_->setObjectName(QStringLiteral("programStaticCheckList"));
  findings_->setRootIsDecorated(false);
  findings_->setUniformRowHeights(true);
  findings_->setHeaderHidden(true);
  findings_->setColumnCount(2);
  findings_->header()->setStretchLastSection(true);
  findings_->setColumnWidth(LocationColumn, 60);
  findings_->setMaximumHeight(findings_->fontMetrics().height() * 5 + 8);  // compact: about four rows
  findings_->setToolTip(tr("Click a finding to go to its line"));
  findings_->hide();
  layout->addWidget(findings_);
  auto jump = [this](QTreeWidgetItem* item) {
    if (item == nullptr) return;
    const int line = item->data(LocationColumn, Qt::UserRole).toInt();
    if (line > 0) editor_->goTo(line, item->data(LocationColumn, Qt::UserRole + 1).toInt());
  };
  connect(findings_, &QTreeWidget::itemClicked, this, jump);
  connect(findings_, &QTreeWidget::itemActivated, this, jump);

  effectLabel_ = new QLabel(body);
  effectLabel_->setObjectName(QStringLiteral("programEffectCheckLabel"));
  effectLabel_->setContentsMargins(6, 0, 6, 2);
  effectLabel_->setWordWrap(true);
  effectLabel_->setToolTip(tr("The effect check: does the program move the blocks as the plan says"));
  layout->addWidget(effectLabel_);

  setWidget(body);
  clearResults();
}

void ProgramDock::setStaticCheck(QList<CodeEditor::Mark> findings) {
  findings_->clear();
  for (const CodeEditor::Mark& m : findings) {
    auto* item = new QTreeWidgetItem(findings_);
    item->setText(LocationColumn, m.line > 0 ? QStringLiteral("%1:%2").arg(m.line).arg(m.column) : QStringLiteral("—"));
    item->setText(MessageColumn, m.message);
    item->setData(LocationColumn, Qt::UserRole, m.line);
    item->setData(LocationColumn, Qt::UserRole + 1, m.column);
    item->setToolTip(MessageColumn, m.hint.isEmpty() ? m.message : m.message + QLatin1Char('\n') + m.hint);
  }
  findings_->setVisible(!findings.isEmpty());
  staticLabel_->setText(findings.isEmpty() ? tr("Static check: no findings")
                                           : tr("Static check: %n finding(s)", nullptr, int(findings.size())));
  editor_->setMarks(std::move(findings));
}

void ProgramDock::setEffectCheck(bool ok, const QString& text) {
  effectLabel_->setText(QStringLiteral("<span style=\"color:%1\">%2</span> %3")
                            .arg(tinted(palette(), ok), ok ? tr("Effect check passed.") : tr("Effect check failed."),
                                 text.toHtmlEscaped()));
  effectLabel_->setProperty("effectOk", ok);
  effectLabel_->show();
}

void ProgramDock::clearResults() {
  findings_->clear();
  findings_->hide();
  staticLabel_->clear();
  effectLabel_->clear();
  effectLabel_->setProperty("effectOk", QVariant());
  editor_->clearMarks();
  editor_->setFailingLine(0);
}

}  // namespace nesy::widgets
