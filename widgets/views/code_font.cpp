#include "widgets/views/code_font.h"

#include <QFontDatabase>

namespace nesy::widgets {

QFont codeFont() {
  QFont font = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  font.setStyleHint(QFont::Monospace);
  return font;
}

}  // namespace nesy::widgets
