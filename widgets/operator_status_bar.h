#pragma once

#include <QStatusBar>
#include <QString>
#include <optional>

class QLabel;

namespace nesy::widgets {

class ProgressPanel;

// The status bar of docs/operator-window.md: LLM backend and model, planner, tokens used, latency of the
// last LLM call and, for a streamed reply, its time to the first token and tokens per second
// (estimated, "≈", while it streams; the server's count after). Transient messages (what just
// happened) show on its left; while a step runs, its progress panel (with Cancel) shows left
// of the fields.
class OperatorStatusBar : public QStatusBar {
  Q_OBJECT

 public:
  explicit OperatorStatusBar(QWidget* parent = nullptr);

  void setBackend(const QString& backend);
  void setPlanner(const QString& planner);
  // `someUnknown`: a server reported no usage for some call, so the total is a floor.
  void setTokens(qint64 tokens, bool someUnknown = false);
  void setLastCallSeconds(double seconds);
  // A reply streaming in: the first piece's time and the estimated rate (none yet: "…").
  void showStreaming(double firstTokenSeconds, std::optional<double> estimatedTokensPerSecond);
  // A streamed call that is over: its first token and the rate from the server's count
  // (none: the server gave no usage, or the stretch was too short to measure).
  void showStreamedCall(double firstTokenSeconds, std::optional<double> tokensPerSecond, bool tokensKnown);
  // No streamed call to speak of (the last call did not stream): the field hides.
  void clearStreamFigures();

  // What the window says happened. It stays: a status tip (the mouse over an action)
  // covers it only while the mouse is there. Hides QStatusBar::showMessage, which Qt's own
  // status tips keep using.
  void showMessage(const QString& text, int timeout = 0);
  // "Ready": what a window with a fresh session says (also after File > New, where the last
  // session's "plan done." would otherwise stay).
  void showReady();

  [[nodiscard]] QLabel* backendLabel() const { return backend_; }
  [[nodiscard]] QLabel* plannerLabel() const { return planner_; }
  [[nodiscard]] QLabel* tokensLabel() const { return tokens_; }
  [[nodiscard]] QLabel* latencyLabel() const { return latency_; }
  [[nodiscard]] QLabel* streamLabel() const { return stream_; }
  // The running step's progress and Cancel; hidden while idle.
  [[nodiscard]] ProgressPanel* progressPanel() const { return progress_; }

 private:
  QLabel* addField(const char* objectName);

  ProgressPanel* progress_ = nullptr;
  QLabel* backend_ = nullptr;
  QLabel* planner_ = nullptr;
  QLabel* tokens_ = nullptr;
  QLabel* latency_ = nullptr;
  QLabel* stream_ = nullptr;
  QString said_;
};

}  // namespace nesy::widgets
