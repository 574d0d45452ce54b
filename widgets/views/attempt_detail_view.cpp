#include "widgets/views/attempt_detail_view.h"

#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QStringList>
#include <QTextCursor>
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

// A live view keeps its end in sight as text is added, until the operator scrolls up to read;
// scrolling back to the end follows again. The range is watched, not set after each piece:
// wrapped lines are laid out when painted, after the piece was added.
constexpr const char* kFollowEnd = "followEnd";

void followEnd(QPlainTextEdit* view) {
  QScrollBar* bar = view->verticalScrollBar();
  view->setProperty(kFollowEnd, false);
  QObject::connect(bar, &QScrollBar::rangeChanged, view, [view, bar](int, int max) {
    if (view->property(kFollowEnd).toBool()) bar->setValue(max);
  });
  // Only the operator's scrolling (wheel, keys, the bar) decides; sliderPosition is the new one.
  QObject::connect(bar, &QScrollBar::actionTriggered, view, [view, bar](int) {
    if (view->property(kFollowEnd).isValid() && view->property("live").toBool())
      view->setProperty(kFollowEnd, bar->sliderPosition() >= bar->maximum());
  });
}

// `text` in `view`, which shows `shown` of it so far: what is new goes at the end, so a long
// reply is not laid out again for each piece.
void grow(QPlainTextEdit* view, QString& shown, const QString& text) {
  if (text == shown) return;
  if (!shown.isEmpty() && text.startsWith(shown)) {
    QTextCursor end(view->document());
    end.movePosition(QTextCursor::End);
    end.insertText(text.mid(shown.size()));
  } else {
    view->setPlainText(text);
  }
  shown = text;
  QScrollBar* bar = view->verticalScrollBar();
  if (view->property(kFollowEnd).toBool()) bar->setValue(bar->maximum());
}

QString secondsText(double s) {
  return AttemptDetailView::tr("%1 s").arg(QLocale().toString(s, 'f', 2));
}

// The line over a recorded reply: its tokens, and how it streamed.
QString replyFigures(const session::Attempt& a) {
  QStringList parts;
  if (!a.tokens_reported) {
    parts << AttemptDetailView::tr("Tokens unknown: the server reported no usage");
  } else if (a.prompt_tokens + a.completion_tokens > 0) {
    QString tokens = AttemptDetailView::tr("%1 prompt + %2 completion tokens")
                         .arg(QLocale().toString(a.prompt_tokens), QLocale().toString(a.completion_tokens));
    if (a.reasoning_tokens > 0)
      tokens = AttemptDetailView::tr("%1, %2 of them reasoning").arg(tokens, QLocale().toString(a.reasoning_tokens));
    parts << tokens;
  }
  if (a.streamed) {
    parts << AttemptDetailView::tr("streamed: first token after %1").arg(secondsText(a.first_token_seconds));
    if (const std::optional<double> rate = tokensPerSecond(a))
      parts << AttemptDetailView::tr("%1 tokens/s").arg(QLocale().toString(*rate, 'f', 0));
  }
  return parts.join(QStringLiteral(" · "));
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
  auto* replyPage = new QWidget(this);
  auto* replyLayout = new QVBoxLayout(replyPage);
  replyLayout->setContentsMargins(0, 0, 0, 0);
  replyLayout->setSpacing(2);
  replyCaption_ = new QLabel(replyPage);
  replyCaption_->setObjectName(QStringLiteral("attemptReplyCaption"));
  replyCaption_->setContentsMargins(4, 2, 4, 0);
  replyCaption_->setWordWrap(true);
  reply_ = makeTextView(QStringLiteral("attemptReply"), tr("The LLM's whole answer."), replyPage, true);
  replyLayout->addWidget(replyCaption_);
  replyLayout->addWidget(reply_, 1);
  // Apart from the reply and never in the artifact: what the model thought is not what it said.
  reasoning_ = makeTextView(QStringLiteral("attemptReasoning"),
                            tr("The model's reasoning, where the server returned it beside the answer. It is not "
                               "part of the answer, and nothing is taken from it."),
                            this, true);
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
  followEnd(reply_);
  followEnd(reasoning_);
  addTab(replyPage, QString());
  addTab(reasoning_, QString());
  addTab(artifact_, QString());
  addTab(diffPage, QString());
  addTab(diagnostics_, QString());
  setTabToolTip(PromptTab, prompt_->toolTip());
  setTabToolTip(FeedbackTab, feedback_->toolTip());
  setTabToolTip(ReplyTab, reply_->toolTip());
  setTabToolTip(ReasoningTab, reasoning_->toolTip());
  setTabToolTip(ArtifactTab, artifact_->toolTip());
  setTabToolTip(DiffTab, tr("This attempt's artifact against its previous version."));
  setTabToolTip(DiagnosticsTab, diagnostics_->toolTip());
  showNoAttempt();
}

void AttemptDetailView::endLive() {
  live_ = false;
  for (QPlainTextEdit* view : {reply_, reasoning_}) {
    view->setProperty("live", false);
    view->setProperty(kFollowEnd, false);
  }
}

void AttemptDetailView::showNoAttempt() {
  number_ = 0;
  endLive();
  const QString hint = tr("Select an attempt to see what was sent and what came back.");
  for (QPlainTextEdit* view : {prompt_, feedback_, reply_, reasoning_, artifact_}) fillText(view, {}, hint);
  replyCaption_->hide();
  diff_->setTexts({}, {});
  diffCaption_->setText(hint);
  diagnostics_->clear();
  retitle();
}

void AttemptDetailView::showAttempt(const session::Attempt& a, const session::Attempt* diffSubject,
                                    const session::Attempt* diffBaseline) {
  number_ = a.number;
  endLive();
  fillText(prompt_, a.prompt, tr("No prompt: this attempt did not ask the LLM."));
  fillText(
      feedback_, a.feedback,
      a.round > 0 ? tr("No feedback was recorded for this replan.") : tr("No feedback: a first try of its stage."));
  // A call that failed (a stream that broke off, a cancel) left no answer: the reason says
  // why, and whatever had streamed in before is not shown as if it were one.
  const bool asked = !a.prompt.empty();
  QString noReply = tr("No reply: this attempt did not ask the LLM, or no answer came.");
  if (asked && a.reply.empty() && outcomeOf(a) == AttemptOutcome::Cancelled) {
    noReply = tr("No answer: STOP ended the call before the reply was complete.");
  } else if (asked && a.reply.empty() && !a.failure.empty()) {
    noReply =
        tr("No answer (%1): %2").arg(QString::fromStdString(a.failure), QString::fromStdString(a.failure_message));
  }
  fillText(reply_, a.reply, noReply);
  const QString figures = asked ? replyFigures(a) : QString();
  replyCaption_->setText(figures);
  replyCaption_->setVisible(!figures.isEmpty());
  fillText(reasoning_, a.reasoning,
           asked ? tr("No reasoning came back beside the answer (some models keep it hidden; its tokens are "
                      "counted with the reply's).")
                 : tr("No reasoning: this attempt did not ask the LLM."));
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

void AttemptDetailView::showLiveReply(const ReplyStream& stream, int number) {
  const QString text = QString::fromStdString(stream.text);
  const QString reasoning = QString::fromStdString(stream.reasoning);
  if (!live_ || liveNumber_ != number) {
    live_ = true;
    liveNumber_ = number;
    number_ = 0;
    liveText_.clear();
    liveReasoning_.clear();
    const QString later = tr("Attempt #%1 is running: this shows once it is recorded.").arg(number);
    for (QPlainTextEdit* view : {prompt_, feedback_, artifact_}) fillText(view, {}, later);
    reply_->clear();
    reasoning_->clear();
    for (QPlainTextEdit* view : {reply_, reasoning_}) {
      view->setProperty("live", true);
      view->setProperty(kFollowEnd, true);
    }
    reply_->setPlaceholderText(tr("Waiting for the first piece of the reply…"));
    reasoning_->setPlaceholderText(tr("No reasoning has come beside the reply (yet)."));
    diff_->setTexts({}, {});
    diffCaption_->setText(later);
    diagnostics_->clear();
  }
  grow(reply_, liveText_, text);
  grow(reasoning_, liveReasoning_, reasoning);
  // A model that thinks aloud first (reasoning_content) streams into the other tab.
  if (text.isEmpty() && !reasoning.isEmpty())
    reply_->setPlaceholderText(tr("The model is reasoning (the Reasoning tab); its reply follows."));
  QString figures =
      tr("Streaming: %1 pieces, first after %2").arg(stream.pieces).arg(secondsText(stream.first_piece_seconds));
  if (const std::optional<double> rate = estimatedTokensPerSecond(stream))
    figures += tr(", ≈ %1 tokens/s").arg(QLocale().toString(*rate, 'f', 0));
  replyCaption_->setText(tr("%1. Not the answer until it is complete.").arg(figures));
  replyCaption_->show();
  retitle();
}

void AttemptDetailView::retitle() {
  // The counts in the titles say where there is something to read without opening a tab.
  setTabText(PromptTab, tr("Prompt"));
  setTabText(FeedbackTab, feedback_->toPlainText().isEmpty() ? tr("Feedback") : tr("Feedback •"));
  setTabText(ReplyTab, live_ ? tr("Reply (streaming…)") : tr("Reply"));
  if (live_ && !liveReasoning_.isEmpty()) {
    setTabText(ReasoningTab, tr("Reasoning (streaming…)"));
  } else {
    setTabText(ReasoningTab, reasoning_->toPlainText().isEmpty() ? tr("Reasoning") : tr("Reasoning •"));
  }
  setTabText(ArtifactTab, tr("Artifact"));
  setTabText(DiffTab, diff_->hasChanges() ? tr("Diff (+%1 −%2)").arg(diff_->addedLines()).arg(diff_->removedLines())
                                          : tr("Diff"));
  const int findings = diagnostics_->topLevelItemCount();
  setTabText(DiagnosticsTab, findings > 0 ? tr("Diagnostics (%1)").arg(findings) : tr("Diagnostics"));
}

}  // namespace nesy::widgets
