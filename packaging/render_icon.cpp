// nesyplan-render-icon SVG PNG SIZE: renders the application icon at SIZE x SIZE for the
// hicolor theme's fixed-size folders, so the PNGs are built from the SVG and never drift.
// No QGuiApplication: painting paths into a QImage needs none (and no display, no runtime dir).
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <cstdio>
#include <cstdlib>

int main(int argc, char* argv[]) {
  if (argc != 4) {
    std::fputs("usage: nesyplan-render-icon IN.svg OUT.png SIZE\n", stderr);
    return 2;
  }
  const int size = std::atoi(argv[3]);
  if (size <= 0) {
    std::fprintf(stderr, "nesyplan-render-icon: bad size '%s'\n", argv[3]);
    return 2;
  }
  QSvgRenderer renderer(QString::fromLocal8Bit(argv[1]));
  if (!renderer.isValid()) {
    std::fprintf(stderr, "nesyplan-render-icon: cannot read %s\n", argv[1]);
    return 1;
  }
  QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  renderer.render(&painter, QRectF(0, 0, size, size));
  painter.end();
  if (!image.save(QString::fromLocal8Bit(argv[2]), "png")) {
    std::fprintf(stderr, "nesyplan-render-icon: cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
