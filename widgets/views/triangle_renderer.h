#pragma once

#include <Eigen/Core>
#include <QColor>
#include <QPalette>
#include <QRect>

#include "widgets/views/scene_camera.h"
#include "widgets/views/scene_geometry.h"

class QPainter;

namespace nesy::widgets {

// How a frame looks: the background, the light and the label colours.
struct RenderStyle {
  QColor skyTop;
  QColor skyBottom;
  QColor labelText;
  QColor labelBackground;
  QColor markerColour;
  Eigen::Vector3f keyLight;  // unit, towards the light
  float ambient = 0.34f;     // scaled by how much a face looks up (a sky-and-ground ambient)
  float key = 0.62f;         // Lambert term of the key light
  float fill = 0.14f;        // a weak light from the eye, so faces turned from the key still read
  bool antialias = true;

  // Dark or light from the palette's window colour.
  static RenderStyle forPalette(const QPalette& palette);
};

struct RenderStats {
  int faces = 0;   // in the frame
  int drawn = 0;   // after culling
  int culled = 0;  // back-facing, behind the eye or smaller than a pixel
  int decals = 0;
};

// The 3D view's software renderer over QPainter (QOpenGLWidget does not run under
// -platform offscreen, PLATFORM.md): faces are transformed by the camera, clipped at its near
// plane, culled by their winding on screen, flat-shaded (ambient + one key light + a little
// fill) and painted back to front — per SceneLayer, so the big table top never sorts in
// front of what stands on it. Text on faces is painted through the face's perspective
// transform; labels face the viewer. Seams between neighbouring triangles are covered by a
// hairline of the face's own colour.
class TriangleRenderer {
 public:
  void setStyle(const RenderStyle& style) { style_ = style; }
  [[nodiscard]] const RenderStyle& style() const { return style_; }

  // Paints the frame into `area` (the camera's viewport must have area's size).
  RenderStats render(QPainter& painter, const QRect& area, const SceneCamera& camera, const SceneFrame& frame) const;

  // The shading factor of a face with this normal seen from `toEye` (both unit): what its
  // colour is multiplied with.
  [[nodiscard]] float shade(const Eigen::Vector3f& normal, const Eigen::Vector3f& toEye) const;

 private:
  RenderStyle style_ = RenderStyle::forPalette(QPalette());
};

}  // namespace nesy::widgets
