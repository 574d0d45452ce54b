#include "widgets/views/highlight_format.h"

#include <QFont>
#include <QGuiApplication>
#include <QPalette>

namespace nesy::widgets {

QTextCharFormat highlightFormat(const QColor& light, const QColor& dark, bool bold, bool italic) {
  const bool darkTheme = QGuiApplication::palette().color(QPalette::Base).lightness() < 128;
  QTextCharFormat f;
  f.setForeground(darkTheme ? dark : light);
  if (bold) f.setFontWeight(QFont::Bold);
  f.setFontItalic(italic);
  return f;
}

}  // namespace nesy::widgets
