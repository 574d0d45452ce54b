#pragma once

#include <QImage>
#include <QList>
#include <QRectF>
#include <QString>
#include <QWidget>

namespace nesy::widgets {

// The camera frame as the pipeline captured it, scaled to fit (aspect kept), with each
// detection's box and "label score" drawn over it. Painted with QPainter, so it renders
// under -platform offscreen.
class CameraFrameView : public QWidget {
  Q_OBJECT

 public:
  struct Box {
    QRectF rect;  // image pixels
    QString label;
    double score = 0;
  };

  explicit CameraFrameView(QWidget* parent = nullptr);

  void setFrame(QImage frame, QList<Box> boxes);
  [[nodiscard]] const QImage& frame() const { return frame_; }
  [[nodiscard]] const QList<Box>& boxes() const { return boxes_; }
  [[nodiscard]] QSize sizeHint() const override { return {320, 180}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage frame_;
  QList<Box> boxes_;
};

}  // namespace nesy::widgets
