#include "widgets/views/attempt_detail_view.h"

#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "widgets/models/attempts_model.h"
#include "widgets/views/code_font.h"
#include "widgets/views/text_diff_view.h"

namespace nesy::widgets {

namespace {

QPlainTextEdit* makeTextView(const QString& name, const QString& tooltip, QWidget* parent, bool wrap) {
  auto* view = new QPlainTextEdit(parent);
  view->setObjectName(name);
  view->setReadOnly(true);
  view->setFont(codeFont());
  view->setLineWrapMode(wrap ? QPlainTextEdit::WidgetWidth : QPlainTextEdit::NoWrap);
  view->setUndoRedoEnabled(false);
  view->setToolTip(tooltip);
  return view;
}

// The text, or the placeholder that says why there is none (an empty editor says nothing).
void fillText(QPlainTextEdit* view, const std::string& text, const QString& whyEmpty) {
  view->setPlainText(QString::fromStdString(text));
  view->setPlaceholderText(whyEmpty);
}

QString kindName(ArtifactKind kind) {
  switch (kind) {
    case ArtifactKind::Description:
      return AttemptDetailView::tr("Scene description");
    case ArtifactKind::Problem:
      return AttemptDetailView::tr("Problem");
    case ArtifactKind::Program:
      return AttemptDetailView::tr("Program");
    case ArtifactKind::None:
      break;
  }
  return {};
}

}  // namespace

AttemptDetailView::AttemptDetailView(QWidget* parent) : QTabWidget(parent) {
  setObjectName(QStringLiteral("attemptDetailView"));
  setDocumentMode(true);
  setUsesScrollButtons(true);

  // Prose wraps; text with line numbers and carets (feedback, PDDL, programs) does not.
  prompt_ = makeTextView(QStringLiteral("attemptPrompt"), tr("The user message sent to the LLM (images not repeated)."),
                         this, true);
  feedback_ = makeTextView(QStringLiteral("attemptFeedback"),
                           tr("What failed before, as this attempt told the LLM; empty on a first try."), this, false);
  reply_ = makeTextView(QStringLiteral("attemptReply"), tr("The LLM's whole answer."), this, true);
  artifact_ =
      makeTextView(QStringLiteral("attemptArtifact"),
                   tr("What the stage produced: description, problem PDDL, plan, program or a summary."), this, false);

  auto* diffPage = new QWidget(this);
  auto* diffLayout = new QVBoxLayout(diffPage);
  diffLayout->setContentsMargins(0, 0, 0, 0);
  diffLayout->setSpacing(2);
  diffCaption_ = new QLabel(diffPage);
  diffCaption_->setObjectName(QStringLiteral("attemptDiffCaption"));
  diffCaption_->setContentsMargins(4, 2, 4, 0);
  diff_ = new TextDiffView(diffPage);
  diffLayout->addWidget(diffCaption_);
  diffLayout->addWidget(diff_, 1);

  diagnostics_ = new QTreeWidget(this);
  diagnostics_->setObjectName(QStringLiteral("attemptDiagnostics"));
  diagnostics_->setRootIsDecorated(false);
  diagnostics_->setUniformRowHeights(true);
  diagnostics_->setAlternatingRowColors(true);
  diagnostics_->setHeaderLabels({tr("Severity"), tr("Code"), tr("Location"), tr("Message")});
  diagnostics_->header()->setStretchLastSection(true);
  diagnostics_->setColumnWidth(SeverityColumn, 70);
  diagnostics_->setColumnWidth(CodeColumn, 190);
  diagnostics_->setColumnWidth(LocationColumn, 70);
  diagnostics_->setToolTip(tr("The checker's findings on this attempt; hover a message for its hint."));

  // Indices follow the Tab enum.
  addTab(prompt_, QString());
  addTab(feedback_, QString());
  addTab(reply_, QString());
  addTab(artifact_, QString());
  addTab(diffPage, QString());
  addTab(diagnostics_, QString());
  setTabToolTip(PromptTab, prompt_->toolTip());
  setTabToolTip(FeedbackTab, feedback_->toolTip());
  setTabToolTip(ReplyTab, reply_->toolTip());
  setTabToolTip(ArtifactTab, artifact_->toolTip());
  setTabToolTip(DiffTab, tr("This attempt's artifact against its previous version."));
  setTabToolTip(DiagnosticsTab, diagnostics_->toolTip());
  showNoAttempt();
}

void AttemptDetailView::showNoAttempt() {
  number_ = 0;
  const QString hint = tr("Select an attempt to see what was sent and what came back.");
  for (QPlainTextEdit* view : {prompt_, feedback_, reply_, artifact_}) fillText(view, {}, hint);
  diff_->setTexts({}, {});
  diffCaption_->setText(hint);
  diagnostics_->clear();
  retitle();
}

void AttemptDetailView::showAttempt(const session::Attempt& a, const session::Attempt* diffSubject,
                                    const session::Attempt* diffBaseline) {
  number_ = a.number;
  fillText(prompt_, a.prompt, tr("No prompt: this attempt did not ask the LLM."));
  fillText(
      feedback_, a.feedback,
      a.round > 0 ? tr("No feedback was recorded for this replan.") : tr("No feedback: a first try of its stage."));
  fillText(reply_, a.reply, tr("No reply: this attempt did not ask the LLM, or no answer came."));
  fillText(artifact_, a.artifact, tr("No artifact."));

  if (diffSubject != nullptr && diffBaseline != nullptr) {
    diff_->setTexts(QString::fromStdString(diffBaseline->artifact), QString::fromStdString(diffSubject->artifact));
    diffCaption_->setText(tr("%1 of attempt #%2 against attempt #%3")
                              .arg(kindName(artifactKindOf(diffSubject->stage)))
                              .arg(diffSubject->number)
                              .arg(diffBaseline->number));
  } else {
    diff_->setTexts({}, {});
    diffCaption_->setText(diffSubject != nullptr ? tr("%1 of attempt #%2 is its first version.")
                                                       .arg(kindName(artifactKindOf(diffSubject->stage)))
                                                       .arg(diffSubject->number)
                                                 : tr("Nothing to compare: this attempt wrote no description, problem "
                                                      "or program."));
  }

  diagnostics_->clear();
  for (const session::Diagnostic& d : a.diagnostics) {
    auto* item = new QTreeWidgetItem(diagnostics_);
    item->setText(SeverityColumn, QString::fromStdString(d.severity));
    item->setText(CodeColumn, QString::fromStdString(d.code));
    item->setText(LocationColumn, d.line > 0 ? QStringLiteral("%1:%2").arg(d.line).arg(d.column) : QStringLiteral("—"));
    item->setText(MessageColumn, QString::fromStdString(d.message));
    if (!d.hint.empty()) item->setToolTip(MessageColumn, QString::fromStdString(d.hint));
  }
  retitle();
}

void AttemptDetailView::retitle() {
  // The counts in the titles say where there is something to read without opening a tab.
  setTabText(PromptTab, tr("Prompt"));
  setTabText(FeedbackTab, feedback_->toPlainText().isEmpty() ? tr("Feedback") : tr("Feedback •"));
  setTabText(ReplyTab, tr("Reply"));
  setTabText(ArtifactTab, tr("Artifact"));
  setTabText(DiffTab, diff_->hasChanges() ? tr("Diff (+%1 −%2)").arg(diff_->addedLines()).arg(diff_->removedLines())
                                          : tr("Diff"));
  const int findings = diagnostics_->topLevelItemCount();
  setTabText(DiagnosticsTab, findings > 0 ? tr("Diagnostics (%1)").arg(findings) : tr("Diagnostics"));
}

}  // namespace nesy::widgets
