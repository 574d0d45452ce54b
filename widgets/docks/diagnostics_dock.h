#pragma once

#include <QDockWidget>
#include <vector>

#include "session/session.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace nesy::widgets {

// Diagnostics of the problem PDDL and the program: severity, stable code, location, message.
// Each item keeps its line and column on the location column (Qt::UserRole, UserRole + 1);
// clicking or activating it emits diagnosticActivated so the editor can jump there.
class DiagnosticsDock : public QDockWidget {
  Q_OBJECT

 public:
  enum Column { SeverityColumn, CodeColumn, LocationColumn, MessageColumn };
  static constexpr int LineRole = Qt::UserRole;
  static constexpr int ColumnRole = Qt::UserRole + 1;

  explicit DiagnosticsDock(QWidget* parent = nullptr);

  [[nodiscard]] QTreeWidget* list() const { return list_; }

  // Replaces the list with `diagnostics`, in order; the hint is the message's tooltip.
  void setDiagnostics(const std::vector<nesy::session::Diagnostic>& diagnostics);

 signals:
  // An item with a location (line > 0) was clicked or activated.
  void diagnosticActivated(int line, int column);

 private:
  void activate(QTreeWidgetItem* item);

  QTreeWidget* list_ = nullptr;
};

}  // namespace nesy::widgets
