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
  const QPixmap pixmap = window.grab();
  if (pixmap.isNull()) return QStringLiteral("could not grab the window");

  QImageWriter writer(path, "png");
  if (!writer.write(pixmap.toImage())) {
    return QStringLiteral("cannot save the screenshot to %1: %2").arg(path, writer.errorString());
  }
  return {};
}

}  // namespace nesy::app
