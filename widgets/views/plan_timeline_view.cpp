#include "widgets/views/plan_timeline_view.h"

#include <QMouseEvent>
#include <QPainter>

namespace nesy::widgets {

PlanTimelineView::PlanTimelineView(QWidget* parent) : QWidget(parent), lanes_({tr("left arm"), tr("right arm")}) {
  setObjectName(QStringLiteral("planTimelineView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setToolTip(tr("The plan on the arms' lanes. Click an action to see the state after it in the 3D view."));
}

void PlanTimelineView::setHighlightedStep(int step) {
  if (step == highlighted_) return;
  highlighted_ = step;
  update();
}

namespace {
constexpr int kMargin = 6;
}  // namespace

PlanTimelineView::Layout PlanTimelineView::layout() const {
  Layout l;
  const QFontMetrics metrics(font());
  for (const QString& lane : lanes_) l.labelWidth = std::max(l.labelWidth, metrics.horizontalAdvance(lane));
  l.labelWidth += 24;
  l.laneHeight = std::max(18, (height() - 2 * kMargin) / std::max(1, static_cast<int>(lanes_.size())) - 4);
  l.tracks = QRect(kMargin + l.labelWidth, kMargin, width() - 2 * kMargin - l.labelWidth, height() - 2 * kMargin);
  return l;
}

QRect PlanTimelineView::blockRect(int index) const {
  if (index < 0 || index >= actions_.size() || makespan_ <= 0) return {};
  const Action& a = actions_.at(index);
  if (a.lane < 0 || a.lane >= static_cast<int>(lanes_.size())) return {};
  const Layout l = layout();
  const double slot = static_cast<double>(l.tracks.width()) / makespan_;
  const int top = kMargin + static_cast<int>(a.lane) * (l.laneHeight + 4) + 3;
  return {l.tracks.left() + static_cast<int>(a.start * slot) + 1, top,
          std::max(4, static_cast<int>((a.end - a.start) * slot) - 2), l.laneHeight - 6};
}

void PlanTimelineView::mousePressEvent(QMouseEvent* event) {
  for (int i = 0; i < actions_.size(); ++i) {
    if (blockRect(i).contains(event->position().toPoint())) {
      setHighlightedStep(actions_.at(i).step);
      emit stepClicked(actions_.at(i).step);
      return;
    }
  }
  QWidget::mousePressEvent(event);
}

void PlanTimelineView::setLanes(const QStringList& names) {
  if (names == lanes_) return;
  lanes_ = names;
  update();
}

void PlanTimelineView::setActions(QList<Action> actions, double makespan) {
  actions_ = std::move(actions);
  makespan_ = makespan;
  for (const Action& a : actions_) makespan_ = std::max(makespan_, a.end);
  update();
}

void PlanTimelineView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Base));

  const QFontMetrics metrics(font());
  const Layout l = layout();
  const int labelWidth = l.labelWidth;
  const int margin = kMargin;
  const int laneCount = static_cast<int>(lanes_.size());
  const int laneHeight = l.laneHeight;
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

  const QRect& tracks = l.tracks;
  if (actions_.isEmpty() || makespan_ <= 0) {
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(tracks, Qt::AlignCenter,
                     tr("No plan yet: each planned action appears here as a block on its arm's lane."));
    return;
  }
  for (int i = 0; i < actions_.size(); ++i) {
    const Action& a = actions_.at(i);
    const QRect block = blockRect(i);
    if (block.isEmpty()) continue;
    // The running or previewed step stands out; the others keep the selection colour.
    const bool lit = a.step >= 0 && a.step == highlighted_;
    const QColor fill = lit ? palette().color(QPalette::Link) : palette().color(QPalette::Highlight);
    painter.setPen(QPen(lit ? palette().color(QPalette::Text) : fill.darker(130), lit ? 2 : 1));
    painter.setBrush(lit ? fill.lighter(115) : fill);
    painter.drawRoundedRect(block, 3, 3);
    painter.setPen(palette().color(QPalette::HighlightedText));
    painter.drawText(block.adjusted(4, 0, -4, 0), Qt::AlignVCenter | Qt::AlignLeft,
                     metrics.elidedText(a.text, Qt::ElideRight, block.width() - 8));
  }
}

}  // namespace nesy::widgets
