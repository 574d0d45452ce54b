#include "widgets/docks/sections_dock.h"

#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>

#include "world/world.h"

namespace nesy::widgets {

namespace {

// Positions are edited in millimetre steps (the default QDoubleSpinBox shows two decimals
// of a metre: centimetres, too coarse for a calibration).
class MetresDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(QStringLiteral("sectionPositionEditor"));
    box->setDecimals(3);
    box->setRange(-3.0, 3.0);
    box->setSingleStep(0.005);
    box->setSuffix(QStringLiteral(" m"));
    box->setFrame(false);
    return box;
  }
  QString displayText(const QVariant& value, const QLocale& locale) const override {
    return locale.toString(value.toDouble(), 'f', 3);
  }
};

}  // namespace

SectionsDock::SectionsDock(QWidget* parent) : QDockWidget(tr("Table sections"), parent) {
  setObjectName(QStringLiteral("sectionsDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);

  table_ = new QTableWidget(0, 5, body);
  table_->setObjectName(QStringLiteral("sectionsTable"));
  table_->setHorizontalHeaderLabels({tr("Section"), tr("Label"), tr("x (m)"), tr("y (m)"), tr("Blocks on it")});
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectItems);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::AnyKeyPressed);
  table_->setToolTip(
      tr("Where each table section stands, in metres in the world frame. Edit x or y (F2 or a "
         "double-click) to recalibrate a section; Ctrl+Z undoes it."));
  auto* metres = new MetresDelegate(table_);
  table_->setItemDelegateForColumn(XColumn, metres);
  table_->setItemDelegateForColumn(YColumn, metres);
  layout->addWidget(table_);

  message_ = new QLabel(body);
  message_->setObjectName(QStringLiteral("sectionsMessage"));
  message_->setWordWrap(true);
  message_->hide();
  layout->addWidget(message_);
  setWidget(body);

  connect(table_, &QTableWidget::cellChanged, this, &SectionsDock::onItemChanged);
}

void SectionsDock::setWorld(const world::World& world) {
  filling_ = true;
  table_->setRowCount(static_cast<int>(world.cell.sections.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const world::TableSection& s = world.cell.sections[static_cast<std::size_t>(row)];
    const auto readOnly = [](const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      return item;
    };
    table_->setItem(row, SectionColumn, readOnly(QString::fromStdString(s.id)));
    table_->setItem(row, LabelColumn, readOnly(QString::fromStdString(s.label)));
    for (const auto& [column, value] : {std::pair{XColumn, s.pose.position.x}, std::pair{YColumn, s.pose.position.y}}) {
      auto* item = new QTableWidgetItem;
      item->setData(Qt::EditRole, value);
      item->setFlags(editable_ ? item->flags() | Qt::ItemIsEditable : item->flags() & ~Qt::ItemIsEditable);
      table_->setItem(row, column, item);
    }
    QStringList tower;
    for (const std::string& block : world.tower(s.id)) tower << QString::fromStdString(block);
    // Bottom to top, as the tower stands.
    table_->setItem(row, BlocksColumn, readOnly(tower.isEmpty() ? tr("(free)") : tower.join(QStringLiteral(" → "))));
  }
  table_->resizeColumnsToContents();
  filling_ = false;
}

void SectionsDock::setEditable(bool editable) {
  // An editor opened before a stage started may still commit mid-stage: the owner sets the
  // world back then (OperatorController::moveSection while busy).
  editable_ = editable;
  filling_ = true;
  for (int row = 0; row < table_->rowCount(); ++row)
    for (const int column : {XColumn, YColumn})
      if (QTableWidgetItem* item = table_->item(row, column))
        item->setFlags(editable ? item->flags() | Qt::ItemIsEditable : item->flags() & ~Qt::ItemIsEditable);
  filling_ = false;
}

void SectionsDock::setMessage(const QString& message) {
  message_->setText(message);
  message_->setVisible(!message.isEmpty());
}

void SectionsDock::onItemChanged(int row, int column) {
  if (filling_ || (column != XColumn && column != YColumn)) return;
  const QTableWidgetItem* id = table_->item(row, SectionColumn);
  const QTableWidgetItem* x = table_->item(row, XColumn);
  const QTableWidgetItem* y = table_->item(row, YColumn);
  if (id == nullptr || x == nullptr || y == nullptr) return;
  emit sectionMoveRequested(id->text(), x->data(Qt::EditRole).toDouble(), y->data(Qt::EditRole).toDouble());
}

}  // namespace nesy::widgets
