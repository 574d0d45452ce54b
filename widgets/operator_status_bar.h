#pragma once

#include <QStatusBar>
#include <QString>

class QLabel;

namespace nesy::widgets {

class ProgressPanel;

// The status bar of docs/operator-window.md: LLM backend and model, planner, tokens used, latency of the
// last LLM call. Transient messages (what just happened) show on its left; while a step runs,
// its progress panel (with Cancel) shows left of the fields.
class OperatorStatusBar : public QStatusBar {
  Q_OBJECT

 public:
  explicit OperatorStatusBar(QWidget* parent = nullptr);

  void setBackend(const QString& backend);
  void setPlanner(const QString& planner);
  void setTokens(qint64 tokens);
  void setLastCallSeconds(double seconds);

  // What the window says happened. It stays: a status tip (the mouse over an action)
  // covers it only while the mouse is there. Hides QStatusBar::showMessage, which Qt's own
  // status tips keep using.
  void showMessage(const QString& text, int timeout = 0);

  [[nodiscard]] QLabel* backendLabel() const { return backend_; }
  [[nodiscard]] QLabel* plannerLabel() const { return planner_; }
  [[nodiscard]] QLabel* tokensLabel() const { return tokens_; }
  [[nodiscard]] QLabel* latencyLabel() const { return latency_; }
  // The running step's progress and Cancel; hidden while idle.
  [[nodiscard]] ProgressPanel* progressPanel() const { return progress_; }

 private:
  QLabel* addField(const char* objectName);

  ProgressPanel* progress_ = nullptr;
  QLabel* backend_ = nullptr;
  QLabel* planner_ = nullptr;
  QLabel* tokens_ = nullptr;
  QLabel* latency_ = nullptr;
  QString said_;
};

}  // namespace nesy::widgets
