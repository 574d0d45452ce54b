#pragma once

#include <QDockWidget>

class QPlainTextEdit;

namespace nesy::widgets {

// The robot program (the Python subset of core/script) that Translate wrote.
class ProgramDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit ProgramDock(QWidget* parent = nullptr);

  [[nodiscard]] QPlainTextEdit* editor() const { return editor_; }

 private:
  QPlainTextEdit* editor_ = nullptr;
};

}  // namespace nesy::widgets
