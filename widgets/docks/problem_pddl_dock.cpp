#include "widgets/docks/problem_pddl_dock.h"

#include <QFile>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>

#include "widgets/docks/domain_dock.h"
#include "widgets/pddl_live_checker.h"
#include "widgets/views/pddl_highlighter.h"
#include "widgets/views/text_diff_view.h"

namespace nesy::widgets {

ProblemPddlDock::ProblemPddlDock(QWidget* parent) : QDockWidget(tr("Problem PDDL"), parent) {
  setObjectName(QStringLiteral("problemPddlDock"));

  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);

  tabs_ = new QTabWidget(body);
  tabs_->setObjectName(QStringLiteral("problemPddlTabs"));
  tabs_->setDocumentMode(true);

  editor_ = new CodeEditor(tabs_);
  editor_->setObjectName(QStringLiteral("problemPddlEditor"));
  editor_->setPlaceholderText(tr("The problem PDDL appears here after Formulate. You can also type or paste one."));
  highlighter_ = new PddlHighlighter(editor_->document());
  tabs_->addTab(editor_, tr("Problem"));
  tabs_->setTabToolTip(ProblemTab, tr("The problem PDDL, checked against the domain while you type"));

  diff_ = new TextDiffView(tabs_);
  diff_->setObjectName(QStringLiteral("problemDiffView"));
  tabs_->addTab(diff_, tr("Diff"));
  tabs_->setTabToolTip(DiffTab, tr("Changes from the previous version of the problem"));
  layout->addWidget(tabs_, 1);

  status_ = new QLabel(body);
  status_->setObjectName(QStringLiteral("problemCheckStatus"));
  status_->setContentsMargins(6, 2, 6, 2);
  status_->setToolTip(tr("The live check of the problem against the domain"));
  layout->addWidget(status_);
  setWidget(body);

  checker_ = new PddlLiveChecker(editor_, this);
  connect(checker_, &PddlLiveChecker::checkStarted, this, [this] { status_->setText(tr("Checking…")); });
  connect(checker_, &PddlLiveChecker::checked, this, &ProblemPddlDock::showCheckResult);
  connect(editor_, &QPlainTextEdit::textChanged, this, &ProblemPddlDock::refreshDiff);

  QFile domain(DomainDock::defaultDomainPath());
  if (domain.open(QIODevice::ReadOnly | QIODevice::Text)) setDomainText(QString::fromUtf8(domain.readAll()));
  refreshDiff();
}

void ProblemPddlDock::setDomainText(const QString& text) {
  checker_->setDomainText(text, QStringLiteral("domain.pddl"));
}

void ProblemPddlDock::setPreviousVersion(const QString& text) {
  previous_ = text;
  refreshDiff();
}

void ProblemPddlDock::refreshDiff() {
  // PDDL problems are a few hundred lines at most; dtl diffs them in microseconds.
  diff_->setTexts(previous_, editor_->toPlainText());
  tabs_->setTabText(DiffTab, diff_->hasChanges()
                                 ? tr("Diff (+%1 −%2)").arg(diff_->addedLines()).arg(diff_->removedLines())
                                 : tr("Diff"));
}

void ProblemPddlDock::setCheckMarks(const QList<CodeEditor::Mark>& marks) {
  checkedText_ = editor_->toPlainText();
  checkMarks_ = marks;
  editor_->setMarks(marks);
}

void ProblemPddlDock::showCheckResult(const QList<CodeEditor::Mark>& marks, int errors, int warnings) {
  // The pipeline's findings (perception and goal cross-checks the live check cannot make)
  // stay with the text they were found in; an edit drops them.
  QList<CodeEditor::Mark> shown = marks;
  if (!checkMarks_.isEmpty() && editor_->toPlainText() == checkedText_) {
    for (const CodeEditor::Mark& m : checkMarks_)
      if (!shown.contains(m)) shown.append(m);
  } else {
    checkMarks_.clear();
  }
  editor_->setMarks(shown);
  if (editor_->toPlainText().trimmed().isEmpty())
    status_->clear();
  else if (errors == 0 && warnings == 0)
    status_->setText(tr("No problems found"));
  else
    status_->setText(tr("%n error(s)", nullptr, errors) + QStringLiteral(" · ") +
                     tr("%n warning(s)", nullptr, warnings));
  emit liveChecked(errors, warnings);
}

}  // namespace nesy::widgets
