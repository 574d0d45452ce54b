#include "widgets/operator_status_bar.h"

#include <QLabel>
#include <QLocale>

#include "widgets/progress_panel.h"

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

  backend_->setText(tr("LLM: not configured"));
  planner_->setText(tr("Planner: A* + LM-cut"));
  setTokens(0);
  latency_->setText(tr("Last call: —"));
  // A status tip's end clears the message: what the window said comes back.
  connect(this, &QStatusBar::messageChanged, this, [this](const QString& shown) {
    if (shown.isEmpty() && !said_.isEmpty()) QStatusBar::showMessage(said_);
  });
  showMessage(tr("Ready"));
}

void OperatorStatusBar::setBackend(const QString& backend) {
  backend_->setText(tr("LLM: %1").arg(backend));
}

void OperatorStatusBar::setPlanner(const QString& planner) {
  planner_->setText(tr("Planner: %1").arg(planner));
}

void OperatorStatusBar::setTokens(qint64 tokens) {
  tokens_->setText(tr("%1 tokens").arg(QLocale().toString(tokens)));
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
