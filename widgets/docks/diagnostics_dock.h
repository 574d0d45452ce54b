#pragma once

#include <QDockWidget>
#include <QString>
#include <optional>
#include <string>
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
  // Whose findings these are ("problem PDDL", "program"), said in the dock's title.
  void setSubject(const QString& subject);
  [[nodiscard]] QString subject() const { return subject_; }
  // "error", "warning", "note" in the interface's language.
  [[nodiscard]] static QString severityText(const std::string& severity);

 signals:
  // An item with a location (line > 0) was clicked or activated.
  void diagnosticActivated(int line, int column);

 private:
  void activate(QTreeWidgetItem* item);

  QTreeWidget* list_ = nullptr;
  QString subject_;
  std::optional<std::vector<nesy::session::Diagnostic>> shown_;
};

}  // namespace nesy::widgets
