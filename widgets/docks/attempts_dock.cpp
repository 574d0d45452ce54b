#include "widgets/docks/attempts_dock.h"

#include <QAction>
#include <QEvent>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "widgets/stage_names.h"
#include "widgets/views/attempt_detail_view.h"
#include "widgets/views/code_font.h"

namespace nesy::widgets {

namespace {

// `tint` mixed into the palette's base colour: visible on both light and dark bases.
QColor blend(const QColor& base, const QColor& tint, double amount) {
  return QColor::fromRgbF(static_cast<float>(base.redF() * (1 - amount) + tint.redF() * amount),
                          static_cast<float>(base.greenF() * (1 - amount) + tint.greenF() * amount),
                          static_cast<float>(base.blueF() * (1 - amount) + tint.blueF() * amount));
}

QString seconds(double s) {
  return AttemptsDock::tr("%1 s").arg(QLocale().toString(s, 'f', 2));
}

}  // namespace

AttemptsDock::AttemptsDock(QWidget* parent) : QDockWidget(tr("Attempts"), parent) {
  setObjectName(QStringLiteral("attemptsDock"));

  list_ = new QTreeWidget(this);
  list_->setObjectName(QStringLiteral("attemptsList"));
  list_->setRootIsDecorated(false);
  list_->setUniformRowHeights(true);
  list_->setAlternatingRowColors(true);
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  list_->setSelectionBehavior(QAbstractItemView::SelectRows);
  list_->setHeaderLabels(
      {tr("#"), tr("Stage"), tr("Round"), tr("Outcome"), tr("Tokens"), tr("Latency"), tr("Model"), tr("Detail")});
  list_->header()->setStretchLastSection(true);
  list_->setColumnWidth(NumberColumn, 32);
  list_->setColumnWidth(StageColumn, 80);
  list_->setColumnWidth(RoundColumn, 46);
  list_->setColumnWidth(OutcomeColumn, 150);
  list_->setColumnWidth(TokensColumn, 56);
  list_->setColumnWidth(LatencyColumn, 56);
  list_->setColumnWidth(ModelColumn, 180);  // wide enough for "nesyplan-sim (simulated)"
  list_->setToolTip(tr("Every run of every stage; select one to see what was sent and what came back."));
  connect(list_, &QTreeWidget::itemSelectionChanged, this, &AttemptsDock::showSelected);

  detail_ = new AttemptDetailView(this);

  // One action, on a button in the detail tabs' corner and in the list's context menu.
  revert_ = new QAction(tr("Revert to &this attempt"), this);
  revert_->setObjectName(QStringLiteral("revertAttemptAction"));
  revert_->setToolTip(
      tr("Make the selected attempt's description, problem or program the current one again (as an operator edit)."));
  revert_->setStatusTip(revert_->toolTip());
  revert_->setIconText(tr("Revert"));  // the corner button's short label; the menu shows the whole text
  revert_->setEnabled(false);
  connect(revert_, &QAction::triggered, this, [this] {
    const int number = selectedAttempt();
    const session::Attempt* a = model_.find(number);
    if (a != nullptr && isRevertible(*a)) emit revertRequested(number);
  });
  list_->setContextMenuPolicy(Qt::ActionsContextMenu);
  list_->addAction(revert_);
  auto* revertButton = new QToolButton(detail_);
  revertButton->setObjectName(QStringLiteral("revertAttemptButton"));
  revertButton->setDefaultAction(revert_);
  revertButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
  revertButton->setAutoRaise(true);
  detail_->setCornerWidget(revertButton, Qt::TopRightCorner);

  buildPendingPanel();

  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->setObjectName(QStringLiteral("attemptsSplitter"));
  splitter_->setChildrenCollapsible(false);
  splitter_->addWidget(list_);
  splitter_->addWidget(detail_);
  splitter_->addWidget(pendingPanel_);
  splitter_->setStretchFactor(0, 4);
  splitter_->setStretchFactor(1, 4);
  splitter_->setStretchFactor(2, 2);
  setWidget(splitter_);
  showSelected();
}

void AttemptsDock::buildPendingPanel() {
  pendingPanel_ = new QFrame(this);
  pendingPanel_->setObjectName(QStringLiteral("pendingFeedbackPanel"));
  pendingPanel_->setFrameShape(QFrame::StyledPanel);
  auto* layout = new QVBoxLayout(pendingPanel_);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);

  pendingTitle_ = new QLabel(pendingPanel_);
  pendingTitle_->setObjectName(QStringLiteral("pendingFeedbackTitle"));
  pendingTitle_->setWordWrap(true);
  pendingEditor_ = new QPlainTextEdit(pendingPanel_);
  pendingEditor_->setObjectName(QStringLiteral("pendingFeedbackEditor"));
  // The checker's feedback points at columns with carets: fixed pitch, unwrapped.
  pendingEditor_->setFont(codeFont());
  pendingEditor_->setLineWrapMode(QPlainTextEdit::NoWrap);
  pendingEditor_->setToolTip(
      tr("What the next replan tells the LLM about the failure. Edit it, then press \"Use this feedback\" "
         "(Ctrl+Return)."));
  pendingEditor_->installEventFilter(this);
  connect(pendingEditor_, &QPlainTextEdit::textChanged, this, &AttemptsDock::updatePendingButtons);

  // An explicit button rather than a debounce: the operator decides when the text is
  // final, and nothing half-typed is handed to the pipeline.
  useFeedback_ = new QPushButton(tr("&Use this feedback"), pendingPanel_);
  useFeedback_->setObjectName(QStringLiteral("useFeedbackButton"));
  useFeedback_->setToolTip(tr("The next replan sends the text as edited (Ctrl+Return in the editor)."));
  connect(useFeedback_, &QPushButton::clicked, this, &AttemptsDock::useFeedback);
  discardFeedback_ = new QPushButton(tr("Discard &changes"), pendingPanel_);
  discardFeedback_->setObjectName(QStringLiteral("discardFeedbackButton"));
  discardFeedback_->setToolTip(tr("Put back the feedback the next replan would send now."));
  connect(discardFeedback_, &QPushButton::clicked, this, [this] { pendingEditor_->setPlainText(pendingSent_); });

  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  buttons->addWidget(discardFeedback_);
  buttons->addWidget(useFeedback_);
  layout->addWidget(pendingTitle_);
  layout->addWidget(pendingEditor_, 1);
  layout->addLayout(buttons);
  pendingPanel_->hide();
  updatePendingButtons();
}

// ---- the rows --------------------------------------------------------------------------

void AttemptsDock::setAttempts(const std::vector<session::Attempt>& attempts) {
  // A refresh after every stage mostly changes nothing: no flicker, no lost scroll position.
  if (attempts == model_.attempts() && list_->topLevelItemCount() == model_.count()) return;
  model_.setAttempts(attempts);
  rebuildRows();
}

void AttemptsDock::appendAttempt(const session::Attempt& attempt) {
  // The record of a streamed reply replaces its live row, selected if that was.
  const bool liveSelected = removeLiveRow();
  const int rows = list_->topLevelItemCount();
  const bool followTail = liveSelected || (rows > 0 && list_->topLevelItem(rows - 1)->isSelected());
  if (!model_.append(attempt)) {
    if (liveSelected) showSelected();
    return;
  }
  auto* item = new QTreeWidgetItem(list_);
  fillRow(item, attempt);
  if (followTail) list_->setCurrentItem(item);  // selects it (single selection) and shows it
  list_->scrollToItem(item);
}

void AttemptsDock::showLiveReply(const ReplyStream& stream) {
  model_.setLive(stream);
  if (liveItem_ == nullptr) {
    // Followed unless the operator is looking at an earlier attempt: a reply arriving is
    // what there is to watch.
    const int rows = list_->topLevelItemCount();
    const bool followTail = list_->selectedItems().isEmpty() || list_->topLevelItem(rows - 1)->isSelected();
    liveItem_ = new QTreeWidgetItem(list_);
    fillLiveRow(liveItem_, stream);
    if (followTail) {
      list_->setCurrentItem(liveItem_);  // shows it, through showSelected
      // What there is to see while it streams is the reply.
      detail_->setCurrentIndex(AttemptDetailView::ReplyTab);
    }
    list_->scrollToItem(liveItem_);
    return;
  }
  fillLiveRow(liveItem_, stream);
  if (liveItem_->isSelected()) detail_->showLiveReply(stream, model_.liveNumber());
}

void AttemptsDock::clearLiveReply() {
  model_.setLive(std::nullopt);
  if (!removeLiveRow()) return;
  // The history goes on following the run: the last recorded attempt.
  const int rows = list_->topLevelItemCount();
  if (rows > 0) {
    list_->setCurrentItem(list_->topLevelItem(rows - 1));
  } else {
    showSelected();
  }
}

bool AttemptsDock::removeLiveRow() {
  if (liveItem_ == nullptr) return false;
  const bool selected = liveItem_->isSelected();
  {
    // No "nothing selected" shown in between: the caller selects what comes next.
    const QSignalBlocker blocker(list_);
    delete liveItem_;
  }
  liveItem_ = nullptr;
  model_.setLive(std::nullopt);
  return selected;
}

void AttemptsDock::fillLiveRow(QTreeWidgetItem* item, const ReplyStream& stream) const {
  item->setText(NumberColumn, QString::number(model_.liveNumber()));
  item->setData(NumberColumn, Qt::UserRole, 0);  // no attempt yet
  item->setText(StageColumn, stageDisplayName(stream.stage));
  item->setText(RoundColumn, QString::number(stream.round));
  item->setText(OutcomeColumn, tr("streaming…"));
  item->setToolTip(OutcomeColumn, tr("The reply is arriving; the attempt is recorded when it is complete."));
  item->setText(TokensColumn, tr("≈ %1").arg(QLocale().toString(estimatedTokens(stream))));
  item->setToolTip(TokensColumn, tr("Estimated while it streams; the server's count comes with the record."));
  item->setText(LatencyColumn, seconds(stream.last_piece_seconds));
  item->setToolTip(LatencyColumn, tr("Since the request was sent"));
  item->setText(DetailColumn,
                tr("%1 characters so far")
                    .arg(QLocale().toString(static_cast<qlonglong>(QString::fromStdString(stream.text).size()))));
  item->setTextAlignment(TokensColumn, Qt::AlignRight | Qt::AlignVCenter);
  item->setTextAlignment(LatencyColumn, Qt::AlignRight | Qt::AlignVCenter);
  for (int c = 0; c < ColumnCount; ++c) {
    QFont font = item->font(c);
    font.setBold(c == OutcomeColumn);
    item->setFont(c, font);
  }
}

int AttemptsDock::selectedAttempt() const {
  const QList<QTreeWidgetItem*> selected = list_->selectedItems();
  return selected.isEmpty() ? 0 : selected.front()->data(NumberColumn, Qt::UserRole).toInt();
}

void AttemptsDock::selectAttempt(int number) {
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = list_->topLevelItem(i);
    if (number > 0 && item->data(NumberColumn, Qt::UserRole).toInt() == number) {
      list_->setCurrentItem(item);
      list_->scrollToItem(item);
      return;
    }
  }
  list_->clearSelection();
  list_->setCurrentItem(nullptr);
}

void AttemptsDock::rebuildRows() {
  const int selected = selectedAttempt();
  const bool liveSelected = liveItem_ != nullptr && liveItem_->isSelected();
  {
    // One update of the detail view afterwards, not one per removed and re-added row.
    const QSignalBlocker blocker(list_);
    list_->clear();
    liveItem_ = nullptr;
    for (const session::Attempt& a : model_.attempts()) fillRow(new QTreeWidgetItem(list_), a);
    for (int i = 0; i < list_->topLevelItemCount(); ++i)
      if (selected > 0 && list_->topLevelItem(i)->data(NumberColumn, Qt::UserRole).toInt() == selected)
        list_->setCurrentItem(list_->topLevelItem(i));
    if (const std::optional<ReplyStream>& live = model_.live()) {
      liveItem_ = new QTreeWidgetItem(list_);
      fillLiveRow(liveItem_, *live);
      if (liveSelected) list_->setCurrentItem(liveItem_);
    }
  }
  showSelected();
}

void AttemptsDock::fillRow(QTreeWidgetItem* item, const session::Attempt& a) const {
  item->setText(NumberColumn, QString::number(a.number));
  item->setData(NumberColumn, Qt::UserRole, a.number);
  item->setText(StageColumn, stageDisplayName(a.stage));
  item->setText(RoundColumn, QString::number(a.round));
  item->setToolTip(RoundColumn,
                   a.round > 0 ? tr("Replan %1 of its loop").arg(a.round) : tr("The first try of its loop"));

  const AttemptOutcome outcome = outcomeOf(a);
  switch (outcome) {
    case AttemptOutcome::Ok:
      item->setText(OutcomeColumn, tr("ok"));
      break;
    case AttemptOutcome::Failed:
      item->setText(OutcomeColumn, QString::fromStdString(a.failure));
      break;
    case AttemptOutcome::Cancelled:
      item->setText(OutcomeColumn, tr("cancelled"));
      break;
    case AttemptOutcome::EditedByOperator:
      item->setText(OutcomeColumn, tr("edited by operator"));
      break;
  }
  item->setText(DetailColumn, QString::fromStdString(a.failure_message));
  item->setToolTip(DetailColumn, item->text(DetailColumn));
  item->setToolTip(OutcomeColumn,
                   a.failure_message.empty() ? item->text(OutcomeColumn) : QString::fromStdString(a.failure_message));

  const int tokens = a.prompt_tokens + a.completion_tokens;
  if (!a.tokens_reported) {
    // Unknown is not zero: a server that reports no usage still spent tokens.
    item->setText(TokensColumn, tr("?"));
    item->setToolTip(TokensColumn, tr("Tokens unknown: the server reported no usage"));
  } else {
    item->setText(TokensColumn, tokens > 0 ? QLocale().toString(tokens) : QString());
    if (tokens > 0)
      item->setToolTip(TokensColumn,
                       a.reasoning_tokens > 0
                           ? tr("%1 prompt + %2 completion tokens, %3 of them reasoning")
                                 .arg(QLocale().toString(a.prompt_tokens), QLocale().toString(a.completion_tokens),
                                      QLocale().toString(a.reasoning_tokens))
                           : tr("%1 prompt + %2 completion tokens")
                                 .arg(QLocale().toString(a.prompt_tokens), QLocale().toString(a.completion_tokens)));
  }
  item->setText(LatencyColumn, seconds(latencyOf(a)));
  item->setToolTip(LatencyColumn,
                   a.llm_seconds > 0
                       ? tr("LLM call %1 of the stage's %2").arg(seconds(a.llm_seconds), seconds(a.seconds))
                       : tr("The stage's wall time"));
  item->setTextAlignment(TokensColumn, Qt::AlignRight | Qt::AlignVCenter);
  item->setTextAlignment(LatencyColumn, Qt::AlignRight | Qt::AlignVCenter);

  QStringList who;
  // An operator's edit is recorded with the backend "operator": a person, said in the
  // interface's language; backends proper ("sim", "http") are names.
  if (a.backend == "operator")
    who << tr("operator");
  else if (!a.backend.empty())
    who << QString::fromStdString(a.backend);
  if (!a.model.empty()) who << QString::fromStdString(a.model);
  const QString backendAndModel = who.join(QStringLiteral(" · "));
  if (a.simulated) {
    // A simulated answer is always marked as such, wherever it is shown; the mark goes right
    // after the model name (the backend, implied, moves to the tooltip) so a narrow column
    // does not clip it.
    item->setText(ModelColumn,
                  tr("%1 (simulated)").arg(a.model.empty() ? backendAndModel : QString::fromStdString(a.model)));
    const QString fault =
        a.injected_fault.empty()
            ? tr("The simulated LLM answered; it injected no fault.")
            : tr("The simulated LLM answered with an injected fault: %1").arg(QString::fromStdString(a.injected_fault));
    item->setToolTip(ModelColumn, backendAndModel + QLatin1Char('\n') + fault);
  } else {
    item->setText(ModelColumn, backendAndModel);
    item->setToolTip(ModelColumn, backendAndModel);
  }

  // Failures stand out on a tinted row; cancelled ones are greyed; operator edits italic.
  const QPalette& pal = list_->palette();
  for (int c = 0; c < ColumnCount; ++c) {
    if (outcome == AttemptOutcome::Failed)
      item->setBackground(c, blend(pal.color(QPalette::Base), QColor(220, 50, 47), 0.25));
    if (outcome == AttemptOutcome::Cancelled) item->setForeground(c, pal.color(QPalette::PlaceholderText));
    if (outcome == AttemptOutcome::EditedByOperator) {
      QFont font = item->font(c);
      font.setItalic(true);
      item->setFont(c, font);
    }
  }
}

void AttemptsDock::showSelected() {
  const int number = selectedAttempt();
  const session::Attempt* a = model_.find(number);
  if (liveItem_ != nullptr && liveItem_->isSelected() && model_.live()) {
    detail_->showLiveReply(*model_.live(), model_.liveNumber());
  } else if (a != nullptr) {
    const AttemptsModel::DiffPair diff = model_.diffFor(number);
    detail_->showAttempt(*a, diff.subject, diff.baseline);
  } else {
    detail_->showNoAttempt();
  }
  revert_->setEnabled(a != nullptr && isRevertible(*a));
  if (number != shownNumber_) {
    shownNumber_ = number;
    emit selectedAttemptChanged(number);
  }
}

void AttemptsDock::changeEvent(QEvent* event) {
  QDockWidget::changeEvent(event);
  // The failure tint comes from the palette: recolour when the theme changes.
  if (event->type() == QEvent::PaletteChange && list_ != nullptr) rebuildRows();
}

// ---- the pending feedback --------------------------------------------------------------

void AttemptsDock::setPendingFeedback(const QString& stage, const QString& text) {
  if (text.isEmpty()) {
    clearPendingFeedback();
    return;
  }
  if (stage == pendingStage_ && text == pendingSent_) return;  // keep an edit not used yet
  pendingStage_ = stage;
  pendingSent_ = text;
  pendingTitle_->setText(tr("The next replan of %1 sends this feedback:").arg(stage));
  pendingEditor_->setPlainText(text);
  pendingPanel_->show();
  updatePendingButtons();
}

void AttemptsDock::clearPendingFeedback() {
  pendingStage_.clear();
  pendingSent_.clear();
  pendingEditor_->clear();
  pendingPanel_->hide();
  updatePendingButtons();
}

QString AttemptsDock::pendingFeedback() const {
  return pendingEditor_->toPlainText();
}

void AttemptsDock::updatePendingButtons() {
  const bool edited = hasPendingFeedback() && pendingEditor_->toPlainText() != pendingSent_;
  useFeedback_->setEnabled(edited && !pendingEditor_->toPlainText().trimmed().isEmpty());
  discardFeedback_->setEnabled(edited);
}

void AttemptsDock::useFeedback() {
  if (!useFeedback_->isEnabled()) return;
  pendingSent_ = pendingEditor_->toPlainText();
  updatePendingButtons();
  emit pendingFeedbackEdited(pendingSent_);
}

bool AttemptsDock::eventFilter(QObject* watched, QEvent* event) {
  if (watched == pendingEditor_ && event->type() == QEvent::KeyPress) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if ((key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter) &&
        (key->modifiers() & ~Qt::KeypadModifier) == Qt::ControlModifier) {
      useFeedback();
      return true;
    }
  }
  return QDockWidget::eventFilter(watched, event);
}

}  // namespace nesy::widgets
