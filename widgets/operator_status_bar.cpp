#include "widgets/operator_status_bar.h"

#include <QLabel>
#include <QLocale>

#include "widgets/progress_panel.h"
#include "widgets/views/elided_label.h"

namespace nesy::widgets {

OperatorStatusBar::OperatorStatusBar(QWidget* parent) : QStatusBar(parent) {
  setObjectName(QStringLiteral("statusBar"));
  // First permanent widget: left of the fields, right of the transient message.
  progress_ = new ProgressPanel(this);
  addPermanentWidget(progress_);
  progress_->hide();  // idle; the operator controller shows it when a stage starts
  backend_ = addField("backendLabel");
  planner_ = addField("plannerLabel");
  tokens_ = addField("tokensLabel");
  latency_ = addField("latencyLabel");
  // Last, and elided rather than widening the bar: at 1280x720 the running stage's panel
  // leaves it little room (its tooltip has it whole).
  stream_ = new ElidedLabel(this, 6);
  stream_->setObjectName(QStringLiteral("streamLabel"));
  stream_->setContentsMargins(8, 0, 8, 0);
  addPermanentWidget(stream_);
  stream_->hide();

  backend_->setText(tr("LLM: not configured"));
  planner_->setText(tr("Planner: A* + LM-cut"));
  setTokens(0);
  latency_->setText(tr("Last call: —"));
  // A status tip's end clears the message: what the window said comes back.
  connect(this, &QStatusBar::messageChanged, this, [this](const QString& shown) {
    if (shown.isEmpty() && !said_.isEmpty()) QStatusBar::showMessage(said_);
  });
  showReady();
}

void OperatorStatusBar::showReady() {
  showMessage(tr("Ready"));
}

void OperatorStatusBar::setBackend(const QString& backend) {
  backend_->setText(tr("LLM: %1").arg(backend));
}

void OperatorStatusBar::setPlanner(const QString& planner) {
  planner_->setText(tr("Planner: %1").arg(planner));
}

void OperatorStatusBar::setTokens(qint64 tokens, bool someUnknown) {
  tokens_->setText(someUnknown ? tr("%1+ tokens").arg(QLocale().toString(tokens))
                               : tr("%1 tokens").arg(QLocale().toString(tokens)));
  tokens_->setToolTip(someUnknown ? tr("At least this many: a server reported no usage for some calls.")
                                  : tr("Tokens of every LLM call of the session"));
}

// The rate leads: where a small screen squeezes the field, its end is what is elided.
void OperatorStatusBar::showStreaming(double firstTokenSeconds, std::optional<double> estimatedTokensPerSecond) {
  const QString first = QLocale().toString(firstTokenSeconds, 'f', 2);
  stream_->setText(
      estimatedTokensPerSecond
          ? tr("≈ %1 tokens/s · first token %2 s").arg(QLocale().toString(*estimatedTokensPerSecond, 'f', 0), first)
          : tr("First token %1 s").arg(first));
  stream_->setToolTip(
      tr("The reply is streaming. Tokens per second are estimated from what has arrived (about four characters "
         "a token); the server's count replaces the estimate when the reply is complete.") +
      QLatin1Char('\n') + stream_->text());
  stream_->show();
}

void OperatorStatusBar::showStreamedCall(double firstTokenSeconds, std::optional<double> tokensPerSecond,
                                         bool tokensKnown) {
  const QString first = QLocale().toString(firstTokenSeconds, 'f', 2);
  if (tokensPerSecond) {
    stream_->setText(tr("%1 tokens/s · first token %2 s").arg(QLocale().toString(*tokensPerSecond, 'f', 0), first));
  } else if (!tokensKnown) {
    stream_->setText(tr("Tokens unknown · first token %1 s").arg(first));
  } else {
    stream_->setText(tr("First token %1 s").arg(first));
  }
  stream_->setToolTip(tr("The last streamed reply: its completion tokens per second as the server counted them, "
                         "and the time from sending to its first piece.") +
                      QLatin1Char('\n') + stream_->text());
  stream_->show();
}

void OperatorStatusBar::clearStreamFigures() {
  stream_->clear();
  stream_->hide();
}

void OperatorStatusBar::setLastCallSeconds(double seconds) {
  latency_->setText(tr("Last call: %1 s").arg(QLocale().toString(seconds, 'f', 1)));
}

QLabel* OperatorStatusBar::addField(const char* objectName) {
  auto* label = new QLabel(this);
  label->setObjectName(QString::fromLatin1(objectName));
  label->setContentsMargins(8, 0, 8, 0);
  addPermanentWidget(label);
  return label;
}

void OperatorStatusBar::showMessage(const QString& text, int timeout) {
  said_ = timeout > 0 ? QString() : text;  // a timed message is not kept
  QStatusBar::showMessage(text, timeout);
}

}  // namespace nesy::widgets
