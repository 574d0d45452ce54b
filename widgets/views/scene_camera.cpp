#include "widgets/views/scene_camera.h"

#include <algorithm>
#include <cmath>

namespace nesy::widgets {

namespace {

constexpr double kOrbitRadiansPerPixel = 0.008;
constexpr double kZoomPerStep = 0.88;  // one wheel notch: 12 % closer

}  // namespace

SceneCamera::SceneCamera() {
  update();
}

void SceneCamera::setHome(const Eigen::Vector3d& target, double yaw, double pitch, double distance) {
  homeTarget_ = target;
  homeYaw_ = yaw;
  homePitch_ = pitch;
  homeDistance_ = distance;
  reset();
}

void SceneCamera::reset() {
  setView(homeTarget_, homeYaw_, homePitch_, homeDistance_);
}

void SceneCamera::setView(const Eigen::Vector3d& target, double yaw, double pitch, double distance) {
  target_ = target;
  yaw_ = std::remainder(yaw, 2 * M_PI);
  pitch_ = std::clamp(pitch, kMinPitch, kMaxPitch);
  distance_ = std::clamp(distance, kMinDistance, kMaxDistance);
  update();
}

void SceneCamera::setViewport(QSize size) {
  viewport_ = size.isValid() && !size.isEmpty() ? size : QSize(1, 1);
  update();
}

Eigen::Vector3d SceneCamera::eye() const {
  const double c = std::cos(pitch_);
  return target_ + distance_ * Eigen::Vector3d(c * std::cos(yaw_), c * std::sin(yaw_), std::sin(pitch_));
}

Eigen::Vector3d SceneCamera::forward() const {
  return (target_ - eye()).normalized();
}

Eigen::Vector3d SceneCamera::right() const {
  // Horizontal whatever the pitch, so orbiting never rolls the picture.
  return Eigen::Vector3d(-std::sin(yaw_), std::cos(yaw_), 0);
}

Eigen::Vector3d SceneCamera::up() const {
  return right().cross(forward()).normalized();
}

void SceneCamera::update() {
  const Eigen::Vector3d r = right(), u = up(), f = forward(), e = eye();
  Eigen::Matrix3d rot;
  rot.row(0) = r.transpose();
  rot.row(1) = u.transpose();
  rot.row(2) = -f.transpose();
  rotation_ = rot.cast<float>();
  translation_ = (-(rot * e)).cast<float>();
  focal_ = static_cast<float>(viewport_.height() / (2 * std::tan(fovY_ / 2)));
  cx_ = static_cast<float>(viewport_.width()) / 2;
  cy_ = static_cast<float>(viewport_.height()) / 2;
}

bool SceneCamera::project(const Eigen::Vector3d& world, QPointF& pixel, double* depth) const {
  const Eigen::Vector3f v = toView(world.cast<float>());
  if (-v.z() < kNear) return false;
  pixel = toScreen(v);
  if (depth != nullptr) *depth = -v.z();
  return true;
}

void SceneCamera::orbit(QPointF delta) {
  // Dragging right turns the scene right under the cursor, dragging down tilts it towards the viewer.
  setView(target_, yaw_ - delta.x() * kOrbitRadiansPerPixel, pitch_ + delta.y() * kOrbitRadiansPerPixel, distance_);
}

void SceneCamera::pan(QPointF delta) {
  // Metres per pixel at the target's depth: the target point follows the cursor exactly.
  const double metresPerPixel = 2 * distance_ * std::tan(fovY_ / 2) / std::max(1, viewport_.height());
  const Eigen::Vector3d shift = (-delta.x() * right() + delta.y() * up()) * metresPerPixel;
  setView(target_ + shift, yaw_, pitch_, distance_);
}

void SceneCamera::zoom(double wheelSteps) {
  setView(target_, yaw_, pitch_, distance_ * std::pow(kZoomPerStep, wheelSteps));
}

void SceneCamera::beginDrag(QPointF pos, Qt::MouseButton button, Qt::KeyboardModifiers modifiers) {
  last_ = pos;
  if (button == Qt::MiddleButton || (button == Qt::LeftButton && (modifiers & Qt::ShiftModifier)))
    drag_ = Drag::Pan;
  else if (button == Qt::LeftButton)
    drag_ = Drag::Orbit;
  else
    drag_ = Drag::None;
}

bool SceneCamera::dragTo(QPointF pos) {
  const QPointF delta = pos - last_;
  last_ = pos;
  if (drag_ == Drag::None || delta.isNull()) return false;
  if (drag_ == Drag::Orbit)
    orbit(delta);
  else
    pan(delta);
  return true;
}

void SceneCamera::endDrag() {
  drag_ = Drag::None;
}

bool SceneCamera::wheel(QPoint angleDelta) {
  if (angleDelta.y() == 0) return false;
  zoom(angleDelta.y() / 120.0);  // 120 = one notch (QWheelEvent)
  return true;
}

}  // namespace nesy::widgets
