#include "widgets/views/scene_view_placeholder.h"

#include <QLinearGradient>
#include <QPainter>
#include <QPainterPath>

namespace nesy::widgets {

namespace {

// A fixed oblique view of the cell. Table coordinates: u across (-1 left … 1 right),
// v into the picture (0 near edge … 1 far edge); everything else is placed relative to it.
class CellProjection {
 public:
  explicit CellProjection(const QRectF& area) : area_(area) {}

  [[nodiscard]] QPointF at(qreal u, qreal v) const {
    const qreal nearHalf = area_.width() * 0.34;
    const qreal farHalf = area_.width() * 0.24;
    const qreal half = nearHalf + (farHalf - nearHalf) * v;
    const qreal nearY = area_.top() + area_.height() * 0.74;
    const qreal farY = area_.top() + area_.height() * 0.40;
    return {area_.center().x() + u * half, nearY + (farY - nearY) * v};
  }

  [[nodiscard]] QPolygonF quad(qreal u0, qreal v0, qreal u1, qreal v1) const {
    return QPolygonF({at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)});
  }

 private:
  QRectF area_;
};

void drawArmBase(QPainter& painter, const CellProjection& cell, qreal u, const QString& label) {
  const QPointF base = cell.at(u, 0.5);
  const qreal r = cell.at(1, 0.5).x() - cell.at(0.9, 0.5).x();
  painter.setPen(QPen(QColor(0x8a, 0x96, 0xa3), 1.5));
  painter.setBrush(QColor(0x3b, 0x44, 0x4e));
  painter.drawEllipse(base, r, r * 0.55);
  // A folded arm: shoulder up, upper arm towards the table, forearm down.
  const QPointF shoulder = base - QPointF(0, r * 1.6);
  const qreal reach = (u < 0 ? 1 : -1) * r * 2.2;
  const QPointF elbow = shoulder + QPointF(reach, -r * 0.9);
  const QPointF wrist = elbow + QPointF(reach * 0.6, r * 1.3);
  painter.setPen(QPen(QColor(0x9f, 0xab, 0xb8), r * 0.45, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter.drawPolyline(QPolygonF({base, shoulder, elbow, wrist}));
  painter.setPen(QColor(0xa9, 0xb4, 0xbf));
  painter.drawText(QRectF(base.x() - 80, base.y() + r, 160, 24), Qt::AlignHCenter | Qt::AlignTop, label);
}

}  // namespace

SceneViewPlaceholder::SceneViewPlaceholder(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("sceneView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void SceneViewPlaceholder::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QRectF area = rect();

  QLinearGradient sky(area.topLeft(), area.bottomLeft());
  sky.setColorAt(0.0, QColor(0x2c, 0x33, 0x3b));
  sky.setColorAt(1.0, QColor(0x16, 0x19, 0x1d));
  painter.fillRect(area, sky);

  const CellProjection cell(area);

  // Floor grid, fading towards the horizon.
  for (int i = -8; i <= 8; ++i) {
    painter.setPen(QPen(QColor(0x4a, 0x53, 0x5d, 90), 1));
    painter.drawLine(cell.at(i * 0.35, -0.9), cell.at(i * 0.35, 2.2));
  }
  for (int j = -3; j <= 11; ++j) {
    painter.setPen(QPen(QColor(0x4a, 0x53, 0x5d, 90), 1));
    painter.drawLine(cell.at(-2.8, j * 0.2), cell.at(2.8, j * 0.2));
  }

  // Table top with its front edge, then the six sections t1…t6 (two rows of three).
  const QPolygonF top = cell.quad(-1, 0, 1, 1);
  const qreal thickness = area.height() * 0.025;
  QPolygonF edge(
      {cell.at(-1, 0), cell.at(1, 0), cell.at(1, 0) + QPointF(0, thickness), cell.at(-1, 0) + QPointF(0, thickness)});
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(0x5b, 0x4a, 0x3a));
  painter.drawPolygon(edge);
  painter.setBrush(QColor(0x7a, 0x65, 0x50));
  painter.drawPolygon(top);

  QFont labelFont = font();
  labelFont.setBold(true);
  painter.setFont(labelFont);
  for (int row = 0; row < 2; ++row) {
    for (int col = 0; col < 3; ++col) {
      const qreal u0 = -0.9 + col * 0.62;
      const qreal v0 = row == 0 ? 0.55 : 0.08;
      const QPolygonF section = cell.quad(u0, v0, u0 + 0.5, v0 + 0.37);
      painter.setPen(QPen(QColor(0xe0, 0xd4, 0xc4, 140), 1.2, Qt::DashLine));
      painter.setBrush(QColor(0x86, 0x70, 0x5a));
      painter.drawPolygon(section);
      painter.setPen(QColor(0xf0, 0xe8, 0xdc, 200));
      const QString name = QStringLiteral("t%1").arg(row * 3 + col + 1);
      painter.drawText(section.boundingRect(), Qt::AlignCenter, name);
    }
  }
  painter.setFont(font());

  drawArmBase(painter, cell, -1.22, tr("left arm"));
  drawArmBase(painter, cell, 1.22, tr("right arm"));

  // Caption: what this panel becomes.
  QFont headline = font();
  headline.setPointSizeF(headline.pointSizeF() * 1.15);
  headline.setBold(true);
  const QRectF caption = area.adjusted(16, 12, -16, -12);
  painter.setFont(headline);
  painter.setPen(QColor(0xd5, 0xdb, 0xe1));
  painter.drawText(caption, Qt::AlignLeft | Qt::AlignTop, tr("3D view"));
  painter.setFont(font());
  painter.setPen(QColor(0x8c, 0x96, 0xa0));
  painter.drawText(caption.adjusted(0, QFontMetrics(headline).height() + 2, 0, 0), Qt::AlignLeft | Qt::AlignTop,
                   tr("Arms, table, blocks and planned trajectories appear here (issues 6 and 9)."));
  painter.drawText(caption, Qt::AlignHCenter | Qt::AlignBottom, tr("Preview only: not connected to a scene"));
}

}  // namespace nesy::widgets
