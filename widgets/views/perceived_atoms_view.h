#pragma once

#include <QList>
#include <QStringList>
#include <QTreeWidget>

namespace nesy::perception {
struct PerceivedAtoms;
}

namespace nesy::widgets {

// The atoms perception derived from the detections (perception::perceive_atoms), one row
// each — the atom, its confidence, the detections it rests on by their labels — and then
// the notes on what could not be derived, greyed. Selecting atoms emits the detections they
// rest on, so the camera view can light up their boxes.
class PerceivedAtomsView : public QTreeWidget {
  Q_OBJECT

 public:
  enum Column { AtomColumn = 0, ConfidenceColumn, EvidenceColumn };
  // Item data: the atom's detection indices (QList<int>) in AtomColumn; notes have none.
  static constexpr int kDetectionsRole = Qt::UserRole + 1;
  static constexpr int kIsNoteRole = Qt::UserRole + 2;

  explicit PerceivedAtomsView(QWidget* parent = nullptr);

  // `detectionLabels[i]` names detection i in the Evidence column ("red block"); an index
  // without a label shows as "#i".
  void setAtoms(const perception::PerceivedAtoms& atoms, QStringList detectionLabels);
  // Also clears what is listed; the hint shows instead.
  void clearAtoms();
  [[nodiscard]] int atomCount() const { return atomCount_; }
  // The row of atom `index` (notes follow the atoms), or nullptr.
  [[nodiscard]] QTreeWidgetItem* atomItem(int index) const;
  // Selects the atoms resting on detection `index` without emitting atomSelected (a box
  // clicked in the view shows what it supports).
  void showAtomsOf(int detection);

 signals:
  // The union of the selected atoms' detections, sorted; empty when none is selected.
  void atomSelected(const QList<int>& detectionIndices);

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int atomCount_ = 0;
  QString signature_;  // what is listed, to skip refilling with the same
};

}  // namespace nesy::widgets
