#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace nesy::widgets {

// The status bar's progress indicator for the running step (docs/operator-window.md: "Every long step
// shows progress and can be cancelled"): the stage's name, what it reports, a bar (a
// percentage when the stage knows its fraction, a busy bar when it does not), the seconds
// since the stage started, and a Cancel button. Hidden while idle. It holds no pipeline
// state: the operator controller tells it what runs (start, setProgress, finish) and acts on
// cancelRequested(). The elapsed time ticks (250 ms) only while the panel is visible.
class ProgressPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ProgressPanel(QWidget* parent = nullptr);

  // A stage started: shown, its name, a busy bar until it reports, the clock from zero.
  void start(const QString& stageName);
  // `fraction` in [0, 1] gives a percentage; < 0 means unknown (a busy bar). Does not show a
  // hidden panel: a late report after finish() changes nothing visible.
  void setProgress(double fraction, const QString& text);
  // The step is over: hidden, the clock stopped.
  void finish();

  [[nodiscard]] QProgressBar* bar() const { return bar_; }
  [[nodiscard]] QToolButton* cancelButton() const { return cancel_; }
  [[nodiscard]] QLabel* stageLabel() const { return stage_; }
  // The stage's last report, elided to fit; the full text is its tooltip.
  [[nodiscard]] QLabel* textLabel() const { return text_; }
  [[nodiscard]] QLabel* elapsedLabel() const { return elapsed_; }
  // Whether the elapsed-time timer runs (only while shown).
  [[nodiscard]] bool isTicking() const { return tick_.isActive(); }

 signals:
  void cancelRequested();

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  void updateElapsed();

  QLabel* stage_ = nullptr;
  QLabel* text_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QLabel* elapsed_ = nullptr;
  QToolButton* cancel_ = nullptr;
  QTimer tick_;
  QElapsedTimer clock_;
};

}  // namespace nesy::widgets
