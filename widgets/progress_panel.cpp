#include "widgets/progress_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QStyle>
#include <QToolButton>
#include <algorithm>

namespace nesy::widgets {

namespace {

constexpr int kTickMs = 250;
constexpr int kTextChars = 40;  // the report's width before it is elided
constexpr int kBarChars = 14;

}  // namespace

ProgressPanel::ProgressPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("progressPanel"));
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(8, 0, 8, 0);
  row->setSpacing(6);

  stage_ = new QLabel(this);
  stage_->setObjectName(QStringLiteral("progressStage"));
  stage_->setToolTip(tr("The pipeline stage that is running"));
  QFont bold = stage_->font();
  bold.setBold(true);
  stage_->setFont(bold);

  text_ = new QLabel(this);
  text_->setObjectName(QStringLiteral("progressText"));
  text_->setFixedWidth(text_->fontMetrics().averageCharWidth() * kTextChars);

  bar_ = new QProgressBar(this);
  bar_->setObjectName(QStringLiteral("progressBar"));
  bar_->setAccessibleName(tr("Progress of the running step"));
  bar_->setToolTip(tr("How far the running step is; a moving bar when it cannot tell"));
  bar_->setFixedWidth(bar_->fontMetrics().averageCharWidth() * kBarChars);
  bar_->setMaximumHeight(bar_->fontMetrics().height() + 4);

  elapsed_ = new QLabel(this);
  elapsed_->setObjectName(QStringLiteral("progressElapsed"));
  elapsed_->setToolTip(tr("Seconds since the stage started"));
  // Secondary text in the palette's dimmed colour: follows a light/dark palette change.
  elapsed_->setForegroundRole(QPalette::PlaceholderText);
  elapsed_->setMinimumWidth(elapsed_->fontMetrics().horizontalAdvance(QStringLiteral("0000 s")));

  cancel_ = new QToolButton(this);
  cancel_->setObjectName(QStringLiteral("progressCancel"));
  cancel_->setText(tr("Cancel"));
  cancel_->setIcon(style()->standardIcon(QStyle::SP_DialogCancelButton));
  cancel_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  cancel_->setToolTip(
      tr("Cancel the running step: it stops at its next check and is recorded as cancelled "
         "(same as STOP, Esc)"));
  cancel_->setAccessibleName(tr("Cancel the running step"));
  // Reachable with Tab (and clickable); Esc stays the window's STOP.
  cancel_->setFocusPolicy(Qt::StrongFocus);

  row->addWidget(stage_);
  row->addWidget(text_);
  row->addWidget(bar_);
  row->addWidget(elapsed_);
  row->addWidget(cancel_);

  tick_.setInterval(kTickMs);
  connect(&tick_, &QTimer::timeout, this, &ProgressPanel::updateElapsed);
  connect(cancel_, &QToolButton::clicked, this, &ProgressPanel::cancelRequested);

  clock_.start();
  updateElapsed();
  hide();  // idle until a stage starts (explicit, so a status bar's addPermanentWidget keeps it hidden)
}

void ProgressPanel::start(const QString& stageName) {
  stage_->setText(stageName);
  setProgress(-1, QString());
  clock_.restart();
  updateElapsed();
  show();
}

void ProgressPanel::setProgress(double fraction, const QString& text) {
  if (fraction >= 0) {
    bar_->setRange(0, 100);
    bar_->setValue(std::clamp(qRound(fraction * 100), 0, 100));
    bar_->setTextVisible(true);
  } else {
    bar_->setRange(0, 0);  // QProgressBar's busy indicator
    bar_->setTextVisible(false);
  }
  text_->setText(text_->fontMetrics().elidedText(text, Qt::ElideRight, text_->maximumWidth()));
  text_->setToolTip(text);
}

void ProgressPanel::finish() {
  hide();
}

void ProgressPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  updateElapsed();
  tick_.start();
}

void ProgressPanel::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  tick_.stop();
}

void ProgressPanel::updateElapsed() {
  // Whole seconds, counted up (not rounded): "0 s" for the first second.
  elapsed_->setText(tr("%1 s").arg(QLocale().toString(clock_.elapsed() / 1000)));
}

}  // namespace nesy::widgets
