#include "widgets/views/camera_frame_view.h"

#include <QPainter>

namespace nesy::widgets {

CameraFrameView::CameraFrameView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("cameraFrameView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CameraFrameView::setFrame(QImage frame, QList<Box> boxes) {
  frame_ = std::move(frame);
  boxes_ = std::move(boxes);
  update();
}

void CameraFrameView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(28, 30, 34));
  if (frame_.isNull()) return;
  const QSizeF shown = QSizeF(frame_.size()).scaled(size(), Qt::KeepAspectRatio);
  const QRectF target((width() - shown.width()) / 2, (height() - shown.height()) / 2, shown.width(), shown.height());
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(target, frame_);
  const double scale = shown.width() / frame_.width();
  painter.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics metrics(font());
  for (const Box& b : boxes_) {
    const QRectF r(target.left() + b.rect.left() * scale, target.top() + b.rect.top() * scale, b.rect.width() * scale,
                   b.rect.height() * scale);
    painter.setPen(QPen(QColor(255, 214, 10), 1.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(r);
    const QString text = QStringLiteral("%1 %2").arg(b.label).arg(b.score, 0, 'f', 2);
    const QRectF tag(r.left(), r.top() - metrics.height(), metrics.horizontalAdvance(text) + 6, metrics.height());
    painter.fillRect(tag, QColor(255, 214, 10));
    painter.setPen(Qt::black);
    painter.drawText(tag.adjusted(3, 0, -3, 0), Qt::AlignVCenter | Qt::AlignLeft, text);
  }
}

}  // namespace nesy::widgets
