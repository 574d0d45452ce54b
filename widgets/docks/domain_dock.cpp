#include "widgets/docks/domain_dock.h"

#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QVBoxLayout>

#include "about/resource_path.h"
#include "pddl/parse.h"
#include "pipeline/problem_check.h"
#include "widgets/views/pddl_highlighter.h"

namespace nesy::widgets {

DomainDock::DomainDock(QWidget* parent) : QDockWidget(tr("Domain"), parent) {
  setObjectName(QStringLiteral("domainDock"));

  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);

  summary_ = new QLabel(body);
  summary_->setObjectName(QStringLiteral("domainSummary"));
  summary_->setContentsMargins(6, 4, 6, 4);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);

  editor_ = new CodeEditor(body);
  editor_->setObjectName(QStringLiteral("domainEditor"));
  editor_->setReadOnly(true);
  new PddlHighlighter(editor_->document());
  layout->addWidget(editor_, 1);

  setWidget(body);
  loadDomain(defaultDomainPath());
}

QString DomainDock::defaultDomainPath() {
  return QString::fromStdString(nesy::about::resource_path("domains/blocksworld.pddl"));
}

bool DomainDock::loadDomain(const QString& path) {
  path_ = path;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    loaded_ = false;
    editor_->clear();
    editor_->clearMarks();
    editor_->setPlaceholderText(tr("Could not read the domain file %1: %2").arg(path, file.errorString()));
    summary_->setText(tr("No domain"));
    summary_->setToolTip(path);
    return false;
  }
  const QByteArray bytes = file.readAll();
  loaded_ = true;
  editor_->setPlainText(QString::fromUtf8(bytes));

  const std::string fileName = QFileInfo(path).fileName().toStdString();
  nesy::pddl::Diagnostics diagnostics;
  const auto domain =
      nesy::pddl::parse_domain(std::string_view(bytes.constData(), bytes.size()), fileName, diagnostics);
  // A domain that does not read cleanly shows why, underlined where core found it.
  QList<CodeEditor::Mark> marks;
  for (const nesy::pddl::Diagnostic& d : diagnostics.items())
    marks.append(CodeEditor::markFromDiagnostic(nesy::pipeline::to_session(d), editor_->toPlainText()));
  editor_->setMarks(marks);
  if (domain && !diagnostics.has_errors()) {
    summary_->setText(tr("domain %1 · actions: %2 · predicates: %3 · %4")
                          .arg(QString::fromStdString(domain->name))
                          .arg(domain->actions.size())
                          .arg(domain->predicates.size())
                          .arg(QFileInfo(path).fileName()));
  } else {
    summary_->setText(tr("%1 · does not parse").arg(QFileInfo(path).fileName()));
  }
  summary_->setToolTip(path);
  return true;
}

}  // namespace nesy::widgets
