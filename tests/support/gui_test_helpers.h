#pragma once
// Shared by the GUI suites (tests/gui): the window shown and laid out, the offscreen
// platform's harmless warnings kept out of the log, and the UI thread's largest pause.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>
#include <QTimer>
#include <QWidget>
#include <algorithm>

namespace nesy::test {

// Shown at `size` and laid out: layout and dock sizing run in posted events.
inline void show_and_settle(QWidget& window, QSize size = {1600, 1000}) {
  window.resize(size);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  for (int i = 0; i < 4; ++i) {
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
  }
}

// The offscreen platform warns that it cannot propagate size hints, for every window.
inline void quiet_offscreen_warnings() {
  static QtMessageHandler previous = nullptr;
  previous = qInstallMessageHandler([](QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type == QtWarningMsg && message.contains(QLatin1String("does not support propagateSizeHints"))) return;
    previous(type, context, message);
  });
}

// The largest time between two ticks of a 10 ms timer on the UI thread.
class GapMeter {
 public:
  GapMeter() {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(10);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const qint64 now = clock_.elapsed();
      note(now);
      ++ticks_;
    });
  }
  void start() {
    clock_.start();
    last_ = 0;
    maxGap_ = 0;
    maxGapEnd_ = 0;
    ticks_ = 0;
    timer_.start();
  }
  void stop() {
    note(clock_.elapsed());
    timer_.stop();
  }
  [[nodiscard]] qint64 maxGap() const { return maxGap_; }
  [[nodiscard]] int ticks() const { return ticks_; }
  // When (ms after start()) the largest gap ended: tells a stall at a stage's end from one
  // in the middle of the call.
  [[nodiscard]] qint64 maxGapEnd() const { return maxGapEnd_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0;
  qint64 maxGap_ = 0;
  qint64 maxGapEnd_ = 0;
  int ticks_ = 0;

  void note(qint64 now) {
    if (now - last_ > maxGap_) {
      maxGap_ = now - last_;
      maxGapEnd_ = now;
    }
    last_ = now;
  }
};

}  // namespace nesy::test
