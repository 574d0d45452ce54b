#pragma once

#include <QDockWidget>

class QPlainTextEdit;

namespace nesy::widgets {

// The problem PDDL editor: what Formulate wrote, editable by the operator. Syntax
// highlighting and error underlines arrive with the diagnostics work.
class ProblemPddlDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit ProblemPddlDock(QWidget* parent = nullptr);

  [[nodiscard]] QPlainTextEdit* editor() const { return editor_; }

 private:
  QPlainTextEdit* editor_ = nullptr;
};

}  // namespace nesy::widgets
