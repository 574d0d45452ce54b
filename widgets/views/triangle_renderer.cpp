#include "widgets/views/triangle_renderer.h"

#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPainter>
#include <QTransform>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace nesy::widgets {

namespace {

using Eigen::Vector3f;

constexpr float kMinPixelArea = 0.08f;  // smaller faces cannot change a pixel visibly
constexpr float kDecalBias = 0.0015f;   // metres: text is painted just after its face
constexpr float kMinDecalArea = 40.f;   // text smaller than this on screen is not legible
constexpr qreal kSeamGrowth = 0.5;      // pixels each face grows by (see drawFace)

// One item of a painter's-algorithm list.
struct Item {
  float depth;
  int index;  // face or decal index
  bool isDecal;
};

// A face after projection: up to five corners once clipped at the near plane.
struct Projected {
  std::array<QPointF, 5> p;
  int count = 0;
  QRgb colour = 0;
};

QRgb scaled(QRgb c, float f) {
  auto ch = [f](int v) { return std::clamp(static_cast<int>(v * f + 0.5f), 0, 255); };
  return qRgb(ch(qRed(c)), ch(qGreen(c)), ch(qBlue(c)));
}

float signedArea(const std::array<QPointF, 5>& p, int n) {
  double a = 0;
  for (int i = 0; i < n; ++i) {
    const QPointF& u = p[i];
    const QPointF& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return static_cast<float>(a / 2);
}

// The convex polygon with every edge moved kSeamGrowth pixels outwards (mitred, the miter
// limited so that a sliver's sharp corner does not become a spike).
void grow(const std::array<QPointF, 5>& p, int n, std::array<QPointF, 5>& out) {
  QPointF centre(0, 0);
  for (int k = 0; k < n; ++k) centre += p[k];
  centre /= n;
  std::array<QPointF, 5> normal;
  for (int k = 0; k < n; ++k) {
    const QPointF d = p[(k + 1) % n] - p[k];
    const qreal length = std::hypot(d.x(), d.y());
    QPointF m = length > 1e-9 ? QPointF(d.y() / length, -d.x() / length) : QPointF(0, 0);
    if (QPointF::dotProduct(m, (p[k] + p[(k + 1) % n]) / 2 - centre) < 0) m = -m;
    normal[k] = m;
  }
  for (int k = 0; k < n; ++k) {
    const QPointF& a = normal[(k + n - 1) % n];
    const QPointF& b = normal[k];
    const QPointF sum = a + b;
    const qreal cosHalf = std::hypot(sum.x(), sum.y()) / 2;  // cos of half the turn between the edges
    if (cosHalf < 1e-6) {
      out[k] = p[k];
      continue;
    }
    const qreal scale = kSeamGrowth / std::max<qreal>(cosHalf, 0.35) / (2 * cosHalf);
    out[k] = p[k] + sum * scale;
  }
}

// Clips a polygon in view space at z = -near (Sutherland–Hodgman against one plane).
int clipNear(const std::array<Vector3f, 4>& in, int n, float near, std::array<Vector3f, 5>& out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vector3f& a = in[i];
    const Vector3f& b = in[(i + 1) % n];
    const bool aIn = -a.z() >= near, bIn = -b.z() >= near;
    if (aIn) out[m++] = a;
    if (aIn != bIn && m < 5) {
      const float t = (-near - a.z()) / (b.z() - a.z());
      out[m++] = a + t * (b - a);
    }
  }
  return m;
}

bool clipSegment(Vector3f& a, Vector3f& b, float near) {
  const bool aIn = -a.z() >= near, bIn = -b.z() >= near;
  if (!aIn && !bIn) return false;
  if (aIn && bIn) return true;
  const float t = (-near - a.z()) / (b.z() - a.z());
  const Vector3f cut = a + t * (b - a);
  (aIn ? b : a) = cut;
  return true;
}

}  // namespace

RenderStyle RenderStyle::forPalette(const QPalette& palette) {
  RenderStyle s;
  const bool dark = palette.color(QPalette::Window).lightness() < 128;
  if (dark) {
    s.skyTop = QColor(0x34, 0x3c, 0x46);
    s.skyBottom = QColor(0x17, 0x1a, 0x1e);
    s.labelText = QColor(0xe8, 0xec, 0xf0);
    s.labelBackground = QColor(0x10, 0x12, 0x15, 170);
  } else {
    s.skyTop = QColor(0xf2, 0xf4, 0xf7);
    s.skyBottom = QColor(0xc9, 0xd0, 0xd8);
    s.labelText = QColor(0x1d, 0x22, 0x28);
    s.labelBackground = QColor(0xff, 0xff, 0xff, 190);
  }
  s.markerColour = palette.color(QPalette::Highlight);
  // From above, in front of the operator (who stands at -x) and to their left (+y).
  s.keyLight = Vector3f(-0.45f, 0.35f, 1.0f).normalized();
  return s;
}

float TriangleRenderer::shade(const Vector3f& n, const Vector3f& toEye) const {
  const float sky = style_.ambient * (0.8f + 0.2f * n.z());
  const float key = style_.key * std::max(0.f, n.dot(style_.keyLight));
  const float fill = style_.fill * std::max(0.f, n.dot(toEye));
  return std::min(1.08f, sky + key + fill);
}

RenderStats TriangleRenderer::render(QPainter& painter, const QRect& area, const SceneCamera& camera,
                                     const SceneFrame& frame) const {
  RenderStats stats;
  stats.faces = static_cast<int>(frame.faces.size());
  painter.save();
  painter.setClipRect(area);
  painter.translate(area.topLeft());
  painter.setRenderHint(QPainter::Antialiasing, style_.antialias);
  painter.setRenderHint(QPainter::TextAntialiasing, true);

  QLinearGradient sky(0, 0, 0, area.height());
  sky.setColorAt(0, style_.skyTop);
  sky.setColorAt(1, style_.skyBottom);
  painter.fillRect(QRect(QPoint(0, 0), area.size()), sky);

  const float near = camera.nearPlane();
  const Vector3f eye = camera.eye().cast<float>();
  // Whether the eye is above the table top (the highest Table-layer point): then the layers
  // can be painted in order.
  float tableTop = std::numeric_limits<float>::lowest();
  for (const SceneFace& f : frame.faces)
    if (f.layer == SceneLayer::Table)
      for (int i = 0; i < f.count; ++i) tableTop = std::max(tableTop, f.v[i].z());
  const bool fromAbove = eye.z() > tableTop;

  // Project, clip, cull and shade every face once.
  std::vector<Projected> projected(frame.faces.size());
  std::vector<float> depth(frame.faces.size(), -1.f);
  for (std::size_t i = 0; i < frame.faces.size(); ++i) {
    const SceneFace& f = frame.faces[i];
    std::array<Vector3f, 4> view;
    bool allIn = true, anyIn = false;
    float sum = 0;
    for (int k = 0; k < f.count; ++k) {
      view[k] = camera.toView(f.v[k]);
      const bool in = -view[k].z() >= near;
      allIn = allIn && in;
      anyIn = anyIn || in;
      sum += -view[k].z();
    }
    if (!anyIn) {
      ++stats.culled;
      continue;
    }
    Projected& p = projected[i];
    if (allIn) {
      p.count = f.count;
      for (int k = 0; k < f.count; ++k) p.p[k] = camera.toScreen(view[k]);
    } else {
      std::array<Vector3f, 5> clipped;
      p.count = clipNear(view, f.count, near, clipped);
      for (int k = 0; k < p.count; ++k) p.p[k] = camera.toScreen(clipped[k]);
    }
    // Screen y points down: a face wound counter-clockwise towards the eye has negative area.
    const float a = signedArea(p.p, p.count);
    if (p.count < 3 || a > -kMinPixelArea) {
      p.count = 0;
      ++stats.culled;
      continue;
    }
    const Vector3f centre = (f.v[0] + f.v[1] + f.v[2]) / 3.f;
    p.colour = scaled(f.colour, shade(f.normal, (eye - centre).normalized()));
    depth[i] = sum / f.count;
    ++stats.drawn;
  }

  auto drawFace = [&](std::size_t i) {
    const Projected& p = projected[i];
    if (p.count == 0) return;
    const QColor c = QColor::fromRgb(p.colour);
    painter.setBrush(c);
    if (frame.faces[i].outline) {
      painter.setPen(QPen(c.darker(135), 1.0));
      painter.drawPolygon(p.p.data(), p.count);
      return;
    }
    // Antialiased neighbours each cover about half of the pixels on their shared edge, which
    // shows as a faint seam; grown by a little over half a pixel they overlap instead. (A
    // hairline pen in the face's colour does the same at twice the cost.)
    painter.setPen(Qt::NoPen);
    std::array<QPointF, 5> grown;
    grow(p.p, p.count, grown);
    painter.drawPolygon(grown.data(), p.count);
  };

  auto drawDecal = [&](const SceneDecal& d) {
    if (d.normal.dot(eye - d.corners[0]) <= 0) return;  // seen from behind
    std::array<QPointF, 4> q;
    for (int k = 0; k < 4; ++k) {
      const Vector3f v = camera.toView(d.corners[k]);
      if (-v.z() < near) return;
      q[k] = camera.toScreen(v);
    }
    std::array<QPointF, 5> poly{q[0], q[1], q[2], q[3], q[3]};
    if (std::abs(signedArea(poly, 4)) < kMinDecalArea) return;
    const float w = (d.corners[1] - d.corners[0]).norm(), h = (d.corners[3] - d.corners[0]).norm();
    if (w <= 0 || h <= 0) return;
    const qreal W = 100, H = 100 * h / w;
    QTransform t;
    // Text space (0,0)-(W,H), y down: top-left, top-right, bottom-right, bottom-left.
    if (!QTransform::quadToQuad(QPolygonF({QPointF(0, 0), QPointF(W, 0), QPointF(W, H), QPointF(0, H)}),
                                QPolygonF({q[3], q[2], q[1], q[0]}), t))
      return;
    QFont font = painter.font();
    font.setBold(d.bold);
    font.setPixelSize(100);
    const qreal advance = std::max<qreal>(1, QFontMetricsF(font).horizontalAdvance(d.text));
    font.setPixelSize(std::max(1, static_cast<int>(std::min(H * 0.78, W * 0.9 * 100 / advance))));
    painter.save();
    painter.setTransform(t, true);
    painter.setFont(font);
    const Vector3f centre = (d.corners[0] + d.corners[2]) / 2.f;
    painter.setPen(QColor::fromRgb(scaled(d.ink, shade(d.normal, (eye - centre).normalized()))));
    painter.drawText(QRectF(0, 0, W, H), Qt::AlignCenter, d.text);
    painter.restore();
    ++stats.decals;
  };

  auto drawLine = [&](const ScenePolyline& line) {
    if (line.points.size() < 2) return;
    QPen pen(line.colour, line.width, line.dashed ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    painter.setBrush(Qt::NoBrush);
    if (line.fadeRadius <= 0 && !line.dashed) {
      // One polyline while nothing is clipped; clipped stretches are drawn one by one.
      QPolygonF poly;
      poly.reserve(static_cast<int>(line.points.size()));
      bool clipped = false;
      for (const Vector3f& p : line.points) {
        const Vector3f v = camera.toView(p);
        if (-v.z() < near) {
          clipped = true;
          break;
        }
        poly << camera.toScreen(v);
      }
      if (!clipped) {
        painter.setPen(pen);
        painter.drawPolyline(poly);
        return;
      }
    }
    painter.setPen(pen);
    for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
      Vector3f a = camera.toView(line.points[k]), b = camera.toView(line.points[k + 1]);
      if (!clipSegment(a, b, near)) continue;
      if (line.fadeRadius > 0) {
        const float r = ((line.points[k] + line.points[k + 1]) / 2.f - line.fadeCentre).norm() / line.fadeRadius;
        const float fade = std::clamp(1.f - r * r, 0.f, 1.f);
        if (fade <= 0.02f) continue;
        QColor c = line.colour;
        c.setAlphaF(line.colour.alphaF() * fade);
        pen.setColor(c);
        painter.setPen(pen);
      }
      painter.drawLine(camera.toScreen(a), camera.toScreen(b));
    }
  };

  auto sorted = [&](std::initializer_list<SceneLayer> layers, bool withDecals) {
    std::vector<Item> items;
    items.reserve(frame.faces.size());
    auto in = [&](SceneLayer l) { return std::find(layers.begin(), layers.end(), l) != layers.end(); };
    for (std::size_t i = 0; i < frame.faces.size(); ++i)
      if (depth[i] >= 0 && in(frame.faces[i].layer)) items.push_back(Item{depth[i], static_cast<int>(i), false});
    if (withDecals) {
      for (std::size_t i = 0; i < frame.decals.size(); ++i) {
        const SceneDecal& d = frame.decals[i];
        if (!in(d.layer)) continue;
        const Vector3f c = camera.toView((d.corners[0] + d.corners[2]) / 2.f);
        items.push_back(Item{-c.z() - kDecalBias, static_cast<int>(i), true});
      }
    }
    std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth > b.depth; });
    for (const Item& it : items) {
      if (it.isDecal)
        drawDecal(frame.decals[it.index]);
      else
        drawFace(static_cast<std::size_t>(it.index));
    }
  };

  // Floor grid, then the layers.
  for (const ScenePolyline& l : frame.lines)
    if (l.layer == SceneLayer::Ground) drawLine(l);
  if (fromAbove) {
    sorted({SceneLayer::Ground}, false);
    for (std::size_t i = 0; i < frame.faces.size(); ++i)
      if (frame.faces[i].layer == SceneLayer::Table) drawFace(i);
    for (std::size_t i = 0; i < frame.faces.size(); ++i)
      if (frame.faces[i].layer == SceneLayer::TableTop) drawFace(i);
    for (const ScenePolyline& l : frame.lines)
      if (l.layer == SceneLayer::TableTop) drawLine(l);
    for (const SceneDecal& d : frame.decals)
      if (d.layer == SceneLayer::TableTop) drawDecal(d);
    sorted({SceneLayer::Above}, true);
  } else {
    // From below the table top everything competes in one list; the top's markings are hidden.
    sorted({SceneLayer::Ground, SceneLayer::Table, SceneLayer::Above}, true);
  }
  for (const ScenePolyline& l : frame.lines)
    if (l.layer == SceneLayer::Overlay || l.layer == SceneLayer::Above) drawLine(l);

  // Labels facing the viewer: arm names under their bases, object names above them, markers.
  QFont labelFont = painter.font();
  labelFont.setPointSizeF(labelFont.pointSizeF() * 0.9);
  painter.setFont(labelFont);
  const QFontMetricsF metrics(labelFont);
  for (const SceneLabel& label : frame.labels) {
    const Vector3f v = camera.toView(label.at);
    if (-v.z() < near) continue;
    const QPointF at = camera.toScreen(v);
    if (label.kind == SceneLabel::Kind::Marker) {
      painter.setPen(QPen(style_.labelBackground, 3));
      painter.setBrush(style_.markerColour);
      painter.drawEllipse(at, 4.5, 4.5);
      continue;
    }
    const qreal w = metrics.horizontalAdvance(label.text) + 10, h = metrics.height() + 4;
    const QRectF box(at.x() - w / 2, label.kind == SceneLabel::Kind::Arm ? at.y() + 10 : at.y() - h - 4, w, h);
    painter.setPen(Qt::NoPen);
    painter.setBrush(style_.labelBackground);
    painter.drawRoundedRect(box, 4, 4);
    painter.setPen(style_.labelText);
    painter.drawText(box, Qt::AlignCenter, label.text);
  }
  painter.restore();
  return stats;
}

}  // namespace nesy::widgets
