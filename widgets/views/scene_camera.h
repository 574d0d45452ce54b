#pragma once

#include <Eigen/Geometry>
#include <QPointF>
#include <QSize>
#include <Qt>

namespace nesy::widgets {

// The 3D view's orbit camera: it looks at `target` from `distance` metres away, `yaw` radians
// around the world's vertical (0 = from +x, π = from -x, where the operator stands) and `pitch`
// radians above the horizontal. World frame: z up, metres. Perspective projection onto a
// viewport of pixels (y down); view space looks along -z, depth is the distance in front.
//
// Mouse: left drag orbits, middle drag or Shift+left drag pans (the point under the cursor
// follows it), the wheel zooms towards the target. reset() returns to the home view.
class SceneCamera {
 public:
  SceneCamera();

  // The home view; reset() goes there. Also makes it the current view.
  void setHome(const Eigen::Vector3d& target, double yaw, double pitch, double distance);
  void reset();

  void setViewport(QSize size);
  [[nodiscard]] QSize viewport() const { return viewport_; }

  [[nodiscard]] double yaw() const { return yaw_; }
  [[nodiscard]] double pitch() const { return pitch_; }
  [[nodiscard]] double distance() const { return distance_; }
  [[nodiscard]] const Eigen::Vector3d& target() const { return target_; }
  [[nodiscard]] double verticalFov() const { return fovY_; }  // radians
  void setView(const Eigen::Vector3d& target, double yaw, double pitch, double distance);

  [[nodiscard]] Eigen::Vector3d eye() const;
  [[nodiscard]] Eigen::Vector3d forward() const;  // unit, eye → target
  [[nodiscard]] Eigen::Vector3d right() const;    // unit, screen x
  [[nodiscard]] Eigen::Vector3d up() const;       // unit, screen -y

  // Rotation rows (right, up, -forward) and translation: world → view space.
  [[nodiscard]] const Eigen::Matrix3f& viewRotation() const { return rotation_; }
  [[nodiscard]] const Eigen::Vector3f& viewTranslation() const { return translation_; }
  [[nodiscard]] Eigen::Vector3f toView(const Eigen::Vector3f& world) const { return rotation_ * world + translation_; }
  // View space → pixels; only for points in front of the near plane.
  [[nodiscard]] QPointF toScreen(const Eigen::Vector3f& view) const {
    const float inv = 1.f / -view.z();
    return {cx_ + focal_ * view.x() * inv, cy_ - focal_ * view.y() * inv};
  }
  // World → pixels; false when the point is behind the near plane.
  bool project(const Eigen::Vector3d& world, QPointF& pixel, double* depth = nullptr) const;
  [[nodiscard]] float nearPlane() const { return kNear; }
  [[nodiscard]] float focalPixels() const { return focal_; }

  // Interaction; dragTo and wheel return whether the view changed.
  void orbit(QPointF deltaPixels);
  void pan(QPointF deltaPixels);
  void zoom(double wheelSteps);  // > 0 towards the target
  void beginDrag(QPointF pos, Qt::MouseButton button, Qt::KeyboardModifiers modifiers);
  bool dragTo(QPointF pos);
  void endDrag();
  [[nodiscard]] bool dragging() const { return drag_ != Drag::None; }
  bool wheel(QPoint angleDelta);

  static constexpr double kMinPitch = -0.17;  // a little below the horizon
  static constexpr double kMaxPitch = 1.55;   // nearly straight down
  static constexpr double kMinDistance = 0.25;
  static constexpr double kMaxDistance = 12.0;

 private:
  enum class Drag { None, Orbit, Pan };
  static constexpr float kNear = 0.02f;
  void update();

  Eigen::Vector3d homeTarget_ = Eigen::Vector3d::Zero();
  double homeYaw_ = 0, homePitch_ = 0.6, homeDistance_ = 2.5;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double yaw_ = 0, pitch_ = 0.6, distance_ = 2.5;
  double fovY_ = 0.70;  // ~40°
  QSize viewport_{640, 480};

  Eigen::Matrix3f rotation_ = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation_ = Eigen::Vector3f::Zero();
  float focal_ = 1, cx_ = 0, cy_ = 0;

  Drag drag_ = Drag::None;
  QPointF last_;
};

}  // namespace nesy::widgets
