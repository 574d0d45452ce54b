#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace nesy::widgets {

// The 3D view's dry-run transport: step back, play/pause, step forward, a scrub slider, the
// time and the running step, the speed, and "reset view". It holds no playback state of its
// own: it asks (signals) and shows what it is told (setters), so the view stays the one
// owner of time. Keyboard (installShortcuts): Space play/pause, Left/Right step, Home resets
// the camera.
class PlaybackBar : public QWidget {
  Q_OBJECT

 public:
  explicit PlaybackBar(QWidget* parent = nullptr);

  // Shortcuts that work while focus is anywhere inside `scope` (the view and this bar).
  void installShortcuts(QWidget* scope);

  // 0 = nothing to play: the transport is disabled.
  void setDuration(double seconds);
  // Moves the slider and the time label without emitting scrubbed().
  void setTime(double seconds);
  void setPlaying(bool playing);
  // index -1 = before the first step; count 0 = no steps.
  void setStep(int index, int count, const QString& primitive);
  [[nodiscard]] double speed() const;

  [[nodiscard]] QToolButton* playButton() const { return play_; }
  [[nodiscard]] QToolButton* stepBackButton() const { return back_; }
  [[nodiscard]] QToolButton* stepForwardButton() const { return forward_; }
  [[nodiscard]] QSlider* slider() const { return slider_; }
  [[nodiscard]] QLabel* timeLabel() const { return time_; }
  [[nodiscard]] QLabel* stepLabel() const { return step_; }
  [[nodiscard]] QComboBox* speedBox() const { return speed_; }

 signals:
  void playPauseRequested();
  void stepBackwardRequested();
  void stepForwardRequested();
  void scrubbed(double seconds);
  void speedChanged(double factor);
  void resetViewRequested();

 private:
  void updateTimeLabel();

  QToolButton* back_ = nullptr;
  QToolButton* play_ = nullptr;
  QToolButton* forward_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* time_ = nullptr;
  QLabel* step_ = nullptr;
  QComboBox* speed_ = nullptr;
  QToolButton* reset_ = nullptr;
  double duration_ = 0;
  double seconds_ = 0;
  bool playing_ = false;
  bool updating_ = false;  // setTime moving the slider: not a scrub
};

}  // namespace nesy::widgets
