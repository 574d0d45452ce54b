#include "widgets/views/placeholder_view.h"

#include <QPainter>

namespace nesy::widgets {

PlaceholderView::PlaceholderView(const QString& headline, const QString& hint, Tone tone, QWidget* parent)
    : QWidget(parent), headline_(headline), hint_(hint), tone_(tone) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

QSize PlaceholderView::sizeHint() const {
  return {320, 200};
}

QSize PlaceholderView::minimumSizeHint() const {
  return {160, 80};
}

void PlaceholderView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const bool dark = tone_ == Tone::Dark;
  const QColor background = dark ? QColor(0x1c, 0x1f, 0x23) : palette().color(QPalette::Base);
  const QColor frame = dark ? QColor(0x3a, 0x40, 0x47) : palette().color(QPalette::Mid);
  const QColor headlineColour = dark ? QColor(0xc8, 0xcd, 0xd2) : palette().color(QPalette::Text);
  const QColor hintColour = dark ? QColor(0x80, 0x88, 0x90) : palette().color(QPalette::PlaceholderText);

  painter.fillRect(rect(), background);
  painter.setPen(QPen(frame, 1.0, Qt::DashLine));
  painter.setBrush(Qt::NoBrush);
  painter.drawRoundedRect(QRectF(rect()).adjusted(6.5, 6.5, -6.5, -6.5), 4, 4);

  const QRect inner = rect().adjusted(20, 16, -20, -16);
  QFont headlineFont = font();
  headlineFont.setPointSizeF(headlineFont.pointSizeF() * 1.1);
  headlineFont.setBold(true);
  const int headlineHeight = QFontMetrics(headlineFont).height();
  const QRect hintBox = inner.adjusted(0, inner.height() / 2 + 4, 0, 0);
  const QRect headlineBox(inner.left(), inner.top() + inner.height() / 2 - headlineHeight, inner.width(),
                          headlineHeight);

  painter.setFont(headlineFont);
  painter.setPen(headlineColour);
  painter.drawText(headlineBox, Qt::AlignHCenter | Qt::AlignBottom | Qt::TextSingleLine, headline_);
  painter.setFont(font());
  painter.setPen(hintColour);
  painter.drawText(hintBox, Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, hint_);
}

}  // namespace nesy::widgets
