#pragma once

#include <QDockWidget>
#include <QString>

class QLabel;
class QTableWidget;

namespace nesy::world {
struct World;
}

namespace nesy::widgets {

// The table's sections t1…t6 (issue 9): each one's label, its position on the table and
// the blocks standing on it. The operator recalibrates a section by editing its x or y —
// the dock only asks (sectionMoveRequested); the owner checks the move, applies it as an
// undoable edit and sets the world again, or says why not (setMessage) and sets it back.
class SectionsDock : public QDockWidget {
  Q_OBJECT

 public:
  enum Column { SectionColumn, LabelColumn, XColumn, YColumn, BlocksColumn };

  explicit SectionsDock(QWidget* parent = nullptr);

  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] QLabel* messageLabel() const { return message_; }

  // The rows from the world's cell (an edit in progress is abandoned: the world wins).
  void setWorld(const world::World& world);
  // Editing is off while a stage runs.
  void setEditable(bool editable);
  // Why the last move was refused, or "" to clear.
  void setMessage(const QString& message);

 signals:
  // x and y in metres, in the world frame.
  void sectionMoveRequested(const QString& section, double x, double y);

 private:
  void onItemChanged(int row, int column);

  QTableWidget* table_ = nullptr;
  QLabel* message_ = nullptr;
  bool filling_ = false;
  bool editable_ = true;
};

}  // namespace nesy::widgets
