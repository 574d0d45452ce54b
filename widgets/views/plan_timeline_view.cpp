#include "widgets/views/plan_timeline_view.h"

#include <QPainter>

namespace nesy::widgets {

PlanTimelineView::PlanTimelineView(QWidget* parent) : QWidget(parent), lanes_({tr("left arm"), tr("right arm")}) {
  setObjectName(QStringLiteral("planTimelineView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PlanTimelineView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Base));

  const QFontMetrics metrics(font());
  int labelWidth = 0;
  for (const QString& lane : lanes_) labelWidth = std::max(labelWidth, metrics.horizontalAdvance(lane));
  labelWidth += 24;

  const int margin = 6;
  const int laneCount = static_cast<int>(lanes_.size());
  const int laneHeight = std::max(18, (height() - 2 * margin) / std::max(1, laneCount) - 4);
  const QColor laneColour = palette().color(QPalette::AlternateBase);
  for (int i = 0; i < laneCount; ++i) {
    const QRect row(margin, margin + i * (laneHeight + 4), width() - 2 * margin, laneHeight);
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(QRect(row.left() + 4, row.top(), labelWidth - 8, row.height()), Qt::AlignVCenter | Qt::AlignLeft,
                     lanes_[i]);
    const QRect track = row.adjusted(labelWidth, 2, 0, -2);
    painter.setPen(palette().color(QPalette::Midlight));
    painter.setBrush(laneColour);
    painter.drawRect(track);
  }

  const QRect tracks(margin + labelWidth, margin, width() - 2 * margin - labelWidth, height() - 2 * margin);
  painter.setPen(palette().color(QPalette::PlaceholderText));
  painter.drawText(tracks, Qt::AlignCenter,
                   tr("No plan yet: each planned action appears here as a block on its arm's lane."));
}

}  // namespace nesy::widgets
