#include "widgets/views/plan_timeline_view.h"

#include <QPainter>

namespace nesy::widgets {

PlanTimelineView::PlanTimelineView(QWidget* parent) : QWidget(parent), lanes_({tr("left arm"), tr("right arm")}) {
  setObjectName(QStringLiteral("planTimelineView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PlanTimelineView::setActions(QList<Action> actions, int makespan) {
  actions_ = std::move(actions);
  makespan_ = makespan;
  for (const Action& a : actions_) makespan_ = std::max(makespan_, a.end);
  update();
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
  if (actions_.isEmpty() || makespan_ <= 0) {
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(tracks, Qt::AlignCenter,
                     tr("No plan yet: each planned action appears here as a block on its arm's lane."));
    return;
  }
  const double slot = static_cast<double>(tracks.width()) / makespan_;
  for (const Action& a : actions_) {
    if (a.lane < 0 || a.lane >= laneCount) continue;
    const int top = margin + a.lane * (laneHeight + 4) + 3;
    const QRect block(tracks.left() + static_cast<int>(a.start * slot) + 1, top,
                      std::max(4, static_cast<int>((a.end - a.start) * slot) - 2), laneHeight - 6);
    painter.setPen(palette().color(QPalette::Highlight).darker(130));
    painter.setBrush(palette().color(QPalette::Highlight));
    painter.drawRoundedRect(block, 3, 3);
    painter.setPen(palette().color(QPalette::HighlightedText));
    painter.drawText(block.adjusted(4, 0, -4, 0), Qt::AlignVCenter | Qt::AlignLeft,
                     metrics.elidedText(a.text, Qt::ElideRight, block.width() - 8));
  }
}

}  // namespace nesy::widgets
