#include "widgets/views/playback_bar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QShortcut>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <cmath>

#include "widgets/views/elided_label.h"

namespace nesy::widgets {

namespace {

constexpr int kSliderTicksPerSecond = 1000;  // the slider counts milliseconds
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};
constexpr int kDefaultSpeed = 2;  // 1×

QToolButton* transportButton(QWidget* parent, QStyle::StandardPixmap icon, const QString& name, const QString& tip) {
  auto* b = new QToolButton(parent);
  b->setObjectName(name);
  b->setIcon(parent->style()->standardIcon(icon));
  b->setToolTip(tip);
  b->setAutoRaise(true);
  b->setFocusPolicy(Qt::TabFocus);
  return b;
}

QString seconds(double s) {
  return QString::number(s, 'f', 1);
}

}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("playbackBar"));
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(6, 2, 6, 2);
  row->setSpacing(4);

  back_ = transportButton(this, QStyle::SP_MediaSkipBackward, QStringLiteral("stepBackButton"),
                          tr("Back to the end of the previous step (Left)"));
  play_ = transportButton(this, QStyle::SP_MediaPlay, QStringLiteral("playButton"), tr("Play the dry run (Space)"));
  forward_ = transportButton(this, QStyle::SP_MediaSkipForward, QStringLiteral("stepForwardButton"),
                             tr("On to the end of the next step (Right)"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("scrubSlider"));
  slider_->setToolTip(tr("Drag to scrub through the dry run"));
  slider_->setFocusPolicy(Qt::NoFocus);  // Left/Right step instead of nudging the slider
  time_ = new QLabel(this);
  time_->setObjectName(QStringLiteral("timeLabel"));
  time_->setToolTip(tr("Dry-run time: now / total"));
  time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance(QStringLiteral("000.0 s / 000.0 s")));
  // Elided rather than asking for its text's width: a longer step name must not widen the
  // 3D view (and squeeze the docks beside it) while the dry run plays.
  step_ = new ElidedLabel(this, 10);
  step_->setObjectName(QStringLiteral("stepLabel"));
  step_->setToolTip(tr("The robot-program step running at this time"));
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("speedBox"));
  speed_->setToolTip(tr("Playback speed"));
  for (double s : kSpeeds) speed_->addItem(tr("%1×").arg(s), s);
  speed_->setCurrentIndex(kDefaultSpeed);
  reset_ = transportButton(this, QStyle::SP_BrowserReload, QStringLiteral("resetViewButton"),
                           tr("Reset the camera to the home view (Home)"));

  row->addWidget(back_);
  row->addWidget(play_);
  row->addWidget(forward_);
  row->addWidget(slider_, 1);
  row->addWidget(time_);
  row->addWidget(step_);
  row->addWidget(speed_);
  row->addWidget(reset_);

  connect(back_, &QToolButton::clicked, this, &PlaybackBar::stepBackwardRequested);
  connect(play_, &QToolButton::clicked, this, &PlaybackBar::playPauseRequested);
  connect(forward_, &QToolButton::clicked, this, &PlaybackBar::stepForwardRequested);
  connect(reset_, &QToolButton::clicked, this, &PlaybackBar::resetViewRequested);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (!updating_) emit scrubbed(static_cast<double>(value) / kSliderTicksPerSecond);
  });
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });

  setDuration(0);
  setStep(-1, 0, {});
}

void PlaybackBar::installShortcuts(QWidget* scope) {
  auto add = [&](const QKeySequence& key, void (PlaybackBar::*signal)()) {
    auto* s = new QShortcut(key, scope);
    s->setContext(Qt::WidgetWithChildrenShortcut);
    connect(s, &QShortcut::activated, this, [this, signal] {
      if (signal == &PlaybackBar::resetViewRequested || duration_ > 0) emit(this->*signal)();
    });
  };
  add(QKeySequence(Qt::Key_Space), &PlaybackBar::playPauseRequested);
  add(QKeySequence(Qt::Key_Left), &PlaybackBar::stepBackwardRequested);
  add(QKeySequence(Qt::Key_Right), &PlaybackBar::stepForwardRequested);
  add(QKeySequence(Qt::Key_Home), &PlaybackBar::resetViewRequested);
}

void PlaybackBar::setDuration(double s) {
  duration_ = std::max(0.0, s);
  const bool enabled = duration_ > 0;
  for (QWidget* w : {static_cast<QWidget*>(back_), static_cast<QWidget*>(play_), static_cast<QWidget*>(forward_),
                     static_cast<QWidget*>(slider_)})
    w->setEnabled(enabled);
  updating_ = true;
  slider_->setRange(0, static_cast<int>(std::lround(duration_ * kSliderTicksPerSecond)));
  updating_ = false;
  updateTimeLabel();
}

void PlaybackBar::setTime(double s) {
  seconds_ = s;
  updating_ = true;
  if (!slider_->isSliderDown()) slider_->setValue(static_cast<int>(std::lround(s * kSliderTicksPerSecond)));
  updating_ = false;
  updateTimeLabel();
}

void PlaybackBar::setPlaying(bool playing) {
  playing_ = playing;
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  play_->setToolTip(playing ? tr("Pause the dry run (Space)") : tr("Play the dry run (Space)"));
}

void PlaybackBar::setStep(int index, int count, const QString& primitive) {
  if (count <= 0)
    step_->setText(tr("no dry run"));
  else if (index < 0)
    step_->setText(tr("step –/%1").arg(count));
  else
    step_->setText(tr("step %1/%2 %3").arg(index + 1).arg(count).arg(primitive));
}

double PlaybackBar::speed() const {
  return speed_->currentData().toDouble();
}

void PlaybackBar::updateTimeLabel() {
  time_->setText(tr("%1 s / %2 s").arg(seconds(seconds_), seconds(duration_)));
}

}  // namespace nesy::widgets
