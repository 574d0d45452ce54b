#pragma once

#include <QDockWidget>

class QTreeWidget;

namespace nesy::widgets {

// Diagnostics of the problem PDDL and the program: severity, stable code, location, message.
// Clicking one will jump to its line once the checkers are wired.
class DiagnosticsDock : public QDockWidget {
  Q_OBJECT

 public:
  enum Column { SeverityColumn, CodeColumn, LocationColumn, MessageColumn };

  explicit DiagnosticsDock(QWidget* parent = nullptr);

  [[nodiscard]] QTreeWidget* list() const { return list_; }

 private:
  QTreeWidget* list_ = nullptr;
};

}  // namespace nesy::widgets
