#pragma once

#include <QWidget>

namespace nesy::widgets {

// Stands where the 3D view of both arms, the table, the blocks and the planned trajectories
// will be (issues 6 and 9): a still, QPainter-drawn sketch of the cell — floor grid, the table
// with sections t1…t6 and the two arm bases. QPainter only, so it renders under
// -platform offscreen (QOpenGLWidget does not; see PLATFORM.md).
class SceneViewPlaceholder : public QWidget {
  Q_OBJECT

 public:
  explicit SceneViewPlaceholder(QWidget* parent = nullptr);

  [[nodiscard]] QSize sizeHint() const override { return {640, 480}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {240, 180}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
};

}  // namespace nesy::widgets
