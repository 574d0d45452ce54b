#pragma once

#include <QLabel>
#include <QPainter>

namespace nesy::widgets {

// A one-line label that shows as much of its text as fits, ending in "…", instead of its
// first letters cut off. It asks for `minimumChars` average characters at least (0: none),
// so a long text never widens what it is in; its size hint is still the whole text, which it
// gets when there is room. Put the whole text in the tooltip when it matters.
class ElidedLabel : public QLabel {
 public:
  explicit ElidedLabel(QWidget* parent = nullptr, int minimumChars = 0) : QLabel(parent), minimumChars_(minimumChars) {}

  [[nodiscard]] QSize minimumSizeHint() const override {
    const QMargins m = contentsMargins();
    return {fontMetrics().averageCharWidth() * minimumChars_ + m.left() + m.right(),
            QLabel::minimumSizeHint().height()};
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    const QRect area = contentsRect();
    painter.setPen(palette().color(isEnabled() ? QPalette::Active : QPalette::Disabled, foregroundRole()));
    painter.drawText(area, Qt::AlignLeft | Qt::AlignVCenter,
                     fontMetrics().elidedText(text(), Qt::ElideRight, area.width()));
  }

 private:
  int minimumChars_ = 0;
};

}  // namespace nesy::widgets
