#include "widgets/views/perceived_atoms_view.h"

#include <QHeaderView>
#include <QPainter>
#include <algorithm>

#include "perception/perceived_atoms.h"

namespace nesy::widgets {

PerceivedAtomsView::PerceivedAtomsView(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("perceivedAtomsView"));
  setRootIsDecorated(false);
  setUniformRowHeights(true);
  setAlternatingRowColors(true);
  setSelectionMode(QAbstractItemView::ExtendedSelection);
  setHeaderLabels({tr("Atom"), tr("Confidence"), tr("Evidence")});
  // Every column as wide as what it holds, so no atom or evidence is cut short in a narrow
  // dock: what does not fit scrolls sideways (and each cell's tooltip has it whole).
  // (The atom column is sized from the atoms alone: a note spans the row and would widen it.)
  header()->setStretchLastSection(false);
  header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(AtomColumn, QHeaderView::Interactive);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
  setTextElideMode(Qt::ElideNone);
  setColumnWidth(AtomColumn, fontMetrics().horizontalAdvance(QStringLiteral("(on-table blue t6)")) + 16);
  setToolTip(tr("What the camera supports, derived from the detections. Select an atom to light up its boxes."));
  connect(this, &QTreeWidget::itemSelectionChanged, this, [this] {
    QList<int> indices;
    for (const QTreeWidgetItem* item : selectedItems())
      indices += item->data(AtomColumn, kDetectionsRole).value<QList<int>>();
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    emit atomSelected(indices);
  });
}

void PerceivedAtomsView::setAtoms(const perception::PerceivedAtoms& atoms, QStringList detectionLabels) {
  // The operator window sets the same atoms on every refresh: those keep the selection.
  QString signature = detectionLabels.join(QChar(0x1f));
  for (const perception::PerceivedAtom& a : atoms.atoms) {
    signature += QChar(0x1e) + QString::fromStdString(a.text) + QChar(0x1f) + QString::number(a.confidence, 'g', 17);
    for (const int i : a.detections) signature += QChar(0x1f) + QString::number(i);
  }
  for (const std::string& note : atoms.notes) signature += QChar(0x1e) + QString::fromStdString(note);
  if (topLevelItemCount() > 0 && signature == signature_) return;
  signature_ = signature;

  const QSignalBlocker blocker(this);  // a refill is not the operator selecting nothing
  clear();
  atomCount_ = static_cast<int>(atoms.atoms.size());
  const auto labelOf = [&detectionLabels](int i) {
    return i >= 0 && i < detectionLabels.size() && !detectionLabels[i].isEmpty() ? detectionLabels[i]
                                                                                 : QStringLiteral("#%1").arg(i);
  };
  for (const perception::PerceivedAtom& a : atoms.atoms) {
    auto* item = new QTreeWidgetItem(this);
    item->setText(AtomColumn, QString::fromStdString(a.text));
    item->setToolTip(AtomColumn, item->text(AtomColumn));
    item->setText(ConfidenceColumn, QString::number(a.confidence, 'f', 2));
    item->setTextAlignment(ConfidenceColumn, Qt::AlignRight | Qt::AlignVCenter);
    QList<int> indices(a.detections.begin(), a.detections.end());
    QStringList evidence;
    for (const int i : indices) evidence << labelOf(i);
    if (evidence.isEmpty()) {  // (clear-table t3): it rests on nothing being seen there
      item->setText(EvidenceColumn, tr("nothing detected there"));
      item->setForeground(EvidenceColumn, palette().color(QPalette::PlaceholderText));
      item->setToolTip(EvidenceColumn, tr("Derived from no detection lying there."));
    } else {
      item->setText(EvidenceColumn, evidence.join(QStringLiteral(", ")));
      item->setToolTip(EvidenceColumn, tr("Derived from the detections: %1").arg(evidence.join(QStringLiteral(", "))));
    }
    item->setData(AtomColumn, kDetectionsRole, QVariant::fromValue(indices));
  }
  int atomWidth = header()->sectionSizeHint(AtomColumn);
  for (int i = 0; i < atomCount_; ++i)
    atomWidth = std::max(atomWidth, fontMetrics().horizontalAdvance(topLevelItem(i)->text(AtomColumn)) + 16);
  setColumnWidth(AtomColumn, atomWidth);
  const QColor grey = palette().color(QPalette::PlaceholderText);
  for (const std::string& note : atoms.notes) {
    auto* item = new QTreeWidgetItem(this);
    item->setText(AtomColumn, QString::fromStdString(note));
    item->setToolTip(AtomColumn, item->text(AtomColumn));
    item->setData(AtomColumn, kIsNoteRole, true);
    item->setForeground(AtomColumn, grey);
    item->setFlags(Qt::ItemIsEnabled);  // not an atom: nothing to light up
    item->setFirstColumnSpanned(true);
  }
}

void PerceivedAtomsView::clearAtoms() {
  const QSignalBlocker blocker(this);
  clear();
  atomCount_ = 0;
  signature_.clear();
}

QTreeWidgetItem* PerceivedAtomsView::atomItem(int index) const {
  return index >= 0 && index < atomCount_ ? topLevelItem(index) : nullptr;
}

void PerceivedAtomsView::showAtomsOf(int detection) {
  const QSignalBlocker blocker(this);
  clearSelection();
  for (int i = 0; i < atomCount_; ++i) {
    QTreeWidgetItem* item = topLevelItem(i);
    if (item->data(AtomColumn, kDetectionsRole).value<QList<int>>().contains(detection)) {
      item->setSelected(true);
      scrollToItem(item);
    }
  }
}

void PerceivedAtomsView::paintEvent(QPaintEvent* event) {
  QTreeWidget::paintEvent(event);
  if (topLevelItemCount() > 0) return;
  QPainter painter(viewport());
  painter.setPen(palette().color(QPalette::PlaceholderText));
  painter.drawText(viewport()->rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("No perceived atoms yet: they appear after Describe, each with the detections it rests on."));
}

}  // namespace nesy::widgets
