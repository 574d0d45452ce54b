#include "widgets/docks/problem_pddl_dock.h"

#include <QFile>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>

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
  connect(checker_, &PddlLiveChecker::checked, this, &ProblemPddlDock::onLiveChecked);
  connect(editor_, &QPlainTextEdit::textChanged, this, &ProblemPddlDock::refreshDiff);
  // An edit drops what was found in the text before it, at once (the live check follows).
  connect(editor_, &QPlainTextEdit::textChanged, this, [this] {
    if (editor_->toPlainText() != liveText_ || (!checkDiagnostics_.empty() && editor_->toPlainText() != checkedText_))
      showFindings();
  });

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

void ProblemPddlDock::setCheckDiagnostics(const std::vector<session::Diagnostic>& diagnostics) {
  checkedText_ = editor_->toPlainText();
  checkDiagnostics_ = diagnostics;
  showFindings();
}

void ProblemPddlDock::onLiveChecked() {
  // The checker drops results for text that changed while it ran, so this is the text now.
  liveText_ = editor_->toPlainText();
  liveDiagnostics_ = checker_->lastResult().diagnostics;
  showFindings();
  emit liveChecked(checker_->lastResult().errors, checker_->lastResult().warnings);
}

void ProblemPddlDock::showFindings() {
  const QString text = editor_->toPlainText();
  // The pipeline's findings stay with the text they were found in; an edit drops them. The
  // live check's are for the text it saw: until it reports on an edit, the edit has none.
  if (!checkDiagnostics_.empty() && text != checkedText_) checkDiagnostics_.clear();
  findings_ = checkDiagnostics_;
  if (text == liveText_) {
    // One finding per place: where the pipeline's check and the live check both report the
    // same spot (an unknown name, under their own codes), the pipeline's stands.
    const auto same = [](const session::Diagnostic& a, const session::Diagnostic& b) {
      return a.line == b.line && a.column == b.column && a.severity == b.severity;
    };
    for (const session::Diagnostic& d : liveDiagnostics_)
      if (std::none_of(findings_.begin(), findings_.end(), [&](const session::Diagnostic& f) { return same(f, d); }))
        findings_.push_back(d);
  }
  QList<CodeEditor::Mark> marks;
  int errors = 0, warnings = 0, notes = 0;
  for (const session::Diagnostic& d : findings_) {
    session::Diagnostic placed = d;
    if (placed.line <= 0) placed.line = 1;  // about the whole file: on its first line
    marks.append(CodeEditor::markFromDiagnostic(placed, text));
    if (d.severity == "error")
      ++errors;
    else if (d.severity == "warning")
      ++warnings;
    else
      ++notes;
  }
  editor_->setMarks(marks);
  if (text.trimmed().isEmpty()) {
    status_->clear();
  } else if (findings_.empty()) {
    status_->setText(text == liveText_ ? tr("No problems found") : tr("Checking…"));
  } else {
    QString counts =
        tr("%n error(s)", nullptr, errors) + QStringLiteral(" · ") + tr("%n warning(s)", nullptr, warnings);
    if (notes > 0) counts += QStringLiteral(" · ") + tr("%n note(s)", nullptr, notes);
    status_->setText(counts);
  }
  emit findingsChanged();
}

}  // namespace nesy::widgets
