#include "app/operator/screenshot.h"

#include <QCoreApplication>
#include <QImageWriter>
#include <QPixmap>
#include <QWidget>

namespace nesy::app {

QString saveScreenshot(QWidget& window, const QSize& size, const QString& path) {
  window.resize(size);
  window.show();
  // Layout and dock sizing run in posted events; a few rounds let them settle.
  for (int i = 0; i < 4; ++i) {
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
  }
  // The picture proves the window works at `size`: a window whose minimum size is larger
  // would be grabbed larger, with what the screen would cut off.
  if (window.size() != size) {
    return QStringLiteral("the window cannot be made %1x%2: it is %3x%4 (its minimum size)")
        .arg(size.width())
        .arg(size.height())
        .arg(window.width())
        .arg(window.height());
  }
  const QPixmap pixmap = window.grab();
  if (pixmap.isNull()) return QStringLiteral("could not grab the window");

  QImageWriter writer(path, "png");
  if (!writer.write(pixmap.toImage())) {
    return QStringLiteral("cannot save the screenshot to %1: %2").arg(path, writer.errorString());
  }
  return {};
}

}  // namespace nesy::app
