#include "perception/sim_camera.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "perception/camera_geometry.h"
#include "world/table_box.h"

namespace nesy::perception {

namespace {

using world::Vec3;

// Saturated, well-separated hues (and white for the letter blocks); values stay below ~235
// so the height shading (a few % brighter per block of height) does not clip.
const std::array<ColourEntry, 10> kColourTable{{
    {"red", {40, 40, 210}},
    {"green", {60, 170, 40}},
    {"blue", {200, 90, 30}},
    {"yellow", {40, 210, 225}},
    {"orange", {30, 130, 235}},
    {"purple", {160, 50, 130}},
    {"white", {225, 225, 225}},
    {"pink", {180, 130, 235}},
    {"cyan", {210, 200, 40}},
    {"brown", {40, 75, 130}},
}};

// Top faces brighten by this fraction per metre above a block standing on the table: +3 %
// per 5 cm block, enough for a detector to tell stack levels apart, not enough to change a hue.
constexpr double kHeightShadePerMetre = 0.6;
constexpr double kMarkingHalfSize = 0.035;  // section outline: 7 cm square around the 5 cm footprint
constexpr double kBasketWall = 0.008;
constexpr double kBasketFloor = 0.002;  // above the table, so the floor never ties with it in depth
constexpr double kNearPlane = 0.01;     // metres in front of the camera; nearer geometry is clipped
constexpr int kCylinderSides = 16;
// Later faces win depth ties within this margin: faces are drawn bottom-up, so where a block's
// side meets the top of the block below it, the upper block is what shows.
constexpr float kDepthTieMargin = 1e-6F;

Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 operator*(double s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// A rigid transform from a pose, for placing shapes' corners in the world.
class Placement {
 public:
  explicit Placement(const world::Pose& pose) : geometry_({}, pose) {}
  [[nodiscard]] Vec3 point(Vec3 local) const { return geometry_.to_world(local); }
  [[nodiscard]] Vec3 direction(Vec3 local) const { return geometry_.direction_to_world(local); }

 private:
  CameraGeometry geometry_;  // its world ← local maths is exactly a pose's
};

struct Face {
  std::vector<Vec3> corners;  // world, planar and convex
  Vec3 normal;                // world, outward
  cv::Vec3b bgr;
  std::uint16_t instance = 0;  // for the instance image (top-only rule applied by the caller)
};

cv::Vec3b shaded(const cv::Scalar& bgr, double factor) {
  return {cv::saturate_cast<uchar>(bgr[0] * factor), cv::saturate_cast<uchar>(bgr[1] * factor),
          cv::saturate_cast<uchar>(bgr[2] * factor)};
}

// Flat shading: a top face is lit straight on (brighter with height when `height_shade`),
// walls are darker, x-facing ones a little less than y-facing ones so edges between them show.
cv::Vec3b face_colour(const cv::Scalar& bgr, Vec3 normal, double top_z, double reference_z, bool height_shade) {
  if (normal.z > 0.9) {
    const double lift = height_shade ? kHeightShadePerMetre * (top_z - reference_z) : 0;
    return shaded(bgr, std::clamp(1 + lift, 0.85, 1.15));
  }
  return shaded(bgr, 0.55 + 0.35 * std::max(0.0, normal.z) + 0.1 * std::abs(normal.x));
}

// Collects the faces of one render, in drawing order.
class FaceList {
 public:
  explicit FaceList(double reference_z) : reference_z_(reference_z) {}

  // An oriented box's six faces. `side_instance` is what walls write to the instance image.
  void box(const world::Pose& pose, Vec3 size, const cv::Scalar& bgr, std::uint16_t top_instance,
           std::uint16_t side_instance, bool height_shade, std::vector<Face>& out) const {
    const Placement at(pose);
    const Vec3 h = 0.5 * size;
    // Each face: outward local axis and two in-plane half-extents.
    const std::array<std::array<Vec3, 3>, 6> sides{{
        {Vec3{0, 0, h.z}, Vec3{h.x, 0, 0}, Vec3{0, h.y, 0}},
        {Vec3{0, 0, -h.z}, Vec3{h.x, 0, 0}, Vec3{0, h.y, 0}},
        {Vec3{h.x, 0, 0}, Vec3{0, h.y, 0}, Vec3{0, 0, h.z}},
        {Vec3{-h.x, 0, 0}, Vec3{0, h.y, 0}, Vec3{0, 0, h.z}},
        {Vec3{0, h.y, 0}, Vec3{h.x, 0, 0}, Vec3{0, 0, h.z}},
        {Vec3{0, -h.y, 0}, Vec3{h.x, 0, 0}, Vec3{0, 0, h.z}},
    }};
    const double top_z = at.point({0, 0, h.z}).z;
    // Walls first, then the top: with the tie rule the top face owns its edges.
    std::vector<Face> faces;
    for (const auto& [c, a, b] : sides) {
      Face f;
      f.corners = {at.point(c - a - b), at.point(c + a - b), at.point(c + a + b), at.point(c - a + b)};
      const double length = std::sqrt(dot(c, c));
      f.normal = length > 0 ? at.direction((1 / length) * c) : Vec3{0, 0, 1};
      const bool top = f.normal.z > 0.9;
      f.bgr = face_colour(bgr, f.normal, top_z, reference_z_, height_shade);
      f.instance = top ? top_instance : side_instance;
      faces.push_back(std::move(f));
    }
    std::stable_partition(faces.begin(), faces.end(), [](const Face& f) { return f.normal.z <= 0.9; });
    for (Face& f : faces) out.push_back(std::move(f));
  }

  // A cylinder as a prism of kCylinderSides sides, axis along its local z.
  void cylinder(const RenderShape& s, std::vector<Face>& out) const {
    const Placement at(s.pose);
    const double r = s.size.x / 2, hz = s.size.z / 2;
    const double top_z = at.point({0, 0, hz}).z;
    Face top, bottom;
    for (int i = 0; i < kCylinderSides; ++i) {
      const double a0 = 2 * std::numbers::pi * i / kCylinderSides;
      const double a1 = 2 * std::numbers::pi * (i + 1) / kCylinderSides;
      const Vec3 p0{r * std::cos(a0), r * std::sin(a0), 0}, p1{r * std::cos(a1), r * std::sin(a1), 0};
      Face wall;
      wall.corners = {at.point(p0 + Vec3{0, 0, -hz}), at.point(p1 + Vec3{0, 0, -hz}), at.point(p1 + Vec3{0, 0, hz}),
                      at.point(p0 + Vec3{0, 0, hz})};
      const double mid = (a0 + a1) / 2;
      wall.normal = at.direction({std::cos(mid), std::sin(mid), 0});
      wall.bgr = face_colour(s.bgr, wall.normal, top_z, reference_z_, true);
      wall.instance = kShapeInstance;
      out.push_back(std::move(wall));
      top.corners.push_back(at.point(p0 + Vec3{0, 0, hz}));
      bottom.corners.push_back(at.point(p0 + Vec3{0, 0, -hz}));
    }
    top.normal = at.direction({0, 0, 1});
    bottom.normal = at.direction({0, 0, -1});
    for (Face* f : {&bottom, &top}) {
      f->bgr = face_colour(s.bgr, f->normal, top_z, reference_z_, true);
      f->instance = kShapeInstance;
      out.push_back(std::move(*f));
    }
  }

 private:
  double reference_z_;
};

// The image buffers one render fills; the rasteriser writes a pixel when its face is nearer.
struct Buffers {
  cv::Mat colour;   // CV_8UC3
  cv::Mat depth;    // CV_32FC1, +inf = nothing yet
  cv::Mat surface;  // CV_32SC1, index into the face list, -1 = nothing
};

// A pixel coordinate as an int, clamped first: near-clipped corners can project far outside.
int ceil_pixel(double x) {
  return static_cast<int>(std::ceil(std::clamp(x, -1e6, 1e6)));
}
int floor_pixel(double x) {
  return static_cast<int>(std::floor(std::clamp(x, -1e6, 1e6)));
}

// Scan-converts one convex face with a z-test. Pixel centres are at integer coordinates
// (CameraGeometry's convention); depth is exact per pixel: the inverse depth of a plane is
// affine in the pixel coordinates.
void rasterise(const Face& face, int index, const CameraGeometry& camera, Buffers& b) {
  if (face.corners.size() < 3) return;
  // Back faces (and faces seen edge-on) cannot show.
  if (dot(camera.centre() - face.corners[0], face.normal) <= 0) return;

  // Into the optical frame, clipped to z ≥ near (Sutherland–Hodgman against one plane).
  std::vector<Vec3> in;
  in.reserve(face.corners.size());
  for (const Vec3& c : face.corners) in.push_back(camera.to_optical(c));
  std::vector<Vec3> poly;
  poly.reserve(in.size() + 2);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3& p = in[i];
    const Vec3& q = in[(i + 1) % in.size()];
    const bool p_in = p.z >= kNearPlane, q_in = q.z >= kNearPlane;
    if (p_in) poly.push_back(p);
    if (p_in != q_in) poly.push_back(p + ((kNearPlane - p.z) / (q.z - p.z)) * (q - p));
  }
  if (poly.size() < 3) return;

  const world::CameraIntrinsics& k = camera.intrinsics();
  std::vector<cv::Point2d> px;
  px.reserve(poly.size());
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (const Vec3& p : poly) {
    px.emplace_back(k.fx * p.x / p.z + k.cx, k.fy * p.y / p.z + k.cy);
    y_min = std::min(y_min, px.back().y);
    y_max = std::max(y_max, px.back().y);
  }
  const int row_first = std::max(0, ceil_pixel(y_min));
  const int row_last = std::min(k.height - 1, floor_pixel(y_max));
  if (row_first > row_last) return;

  // Plane n·X = d in optical coordinates; along the ray X = t·(xn, yn, 1): t = d / (n·(xn, yn, 1)).
  const Vec3 n = camera.direction_to_optical(face.normal);
  const double d = dot(n, poly[0]);
  const double per_u = n.x / k.fx;
  const double base = n.z - n.x * k.cx / k.fx;

  for (int v = row_first; v <= row_last; ++v) {
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
    for (std::size_t i = 0; i < px.size(); ++i) {
      const cv::Point2d& p = px[i];
      const cv::Point2d& q = px[(i + 1) % px.size()];
      if ((p.y <= v && q.y >= v) || (q.y <= v && p.y >= v)) {
        if (p.y == q.y) {
          x_lo = std::min({x_lo, p.x, q.x});
          x_hi = std::max({x_hi, p.x, q.x});
        } else {
          const double x = p.x + (v - p.y) / (q.y - p.y) * (q.x - p.x);
          x_lo = std::min(x_lo, x);
          x_hi = std::max(x_hi, x);
        }
      }
    }
    const int u_first = std::max(0, ceil_pixel(x_lo));
    const int u_last = std::min(k.width - 1, floor_pixel(x_hi));
    if (u_first > u_last) continue;
    const double row_base = base + n.y * (v - k.cy) / k.fy;
    auto* colour = b.colour.ptr<cv::Vec3b>(v);
    auto* depth = b.depth.ptr<float>(v);
    auto* surface = b.surface.ptr<int>(v);
    for (int u = u_first; u <= u_last; ++u) {
      const double denominator = row_base + per_u * u;
      if (denominator == 0) continue;
      const float t = static_cast<float>(d / denominator);
      if (!(t > 0) || t > depth[u] + kDepthTieMargin) continue;
      depth[u] = t;
      colour[u] = face.bgr;
      surface[u] = index;
    }
  }
}

world::Pose at(double x, double y, double z) {
  return {{x, y, z}, {}};
}

// The basket as four walls and a floor, axis-aligned (its pose's orientation is the
// gripper's over it, not the basket's).
void basket_faces(const world::Cell& cell, const FaceList& list, std::vector<Face>& out) {
  const world::Basket& basket = cell.basket;
  const double floor_z = basket.pose.position.z - world::kBlockSize / 2;
  const Vec3 c{basket.pose.position.x, basket.pose.position.y, floor_z};
  const Vec3 s = basket.size;
  const double wall_z = floor_z + s.z / 2;
  const cv::Scalar floor_bgr = 0.8 * kBasketColour;
  list.box(at(c.x, c.y, floor_z + kBasketFloor / 2), {s.x - 2 * kBasketWall, s.y - 2 * kBasketWall, kBasketFloor},
           floor_bgr, kBasketInstance, kBasketInstance, false, out);
  for (double side : {-1.0, 1.0}) {
    list.box(at(c.x + side * (s.x - kBasketWall) / 2, c.y, wall_z), {kBasketWall, s.y, s.z}, kBasketColour,
             kBasketInstance, kBasketInstance, false, out);
    list.box(at(c.x, c.y + side * (s.y - kBasketWall) / 2, wall_z), {s.x - 2 * kBasketWall, kBasketWall, s.z},
             kBasketColour, kBasketInstance, kBasketInstance, false, out);
  }
}

// Section outlines (and ids) painted on the table top, before anything stands on it.
void draw_markings(const world::Cell& cell, const CameraGeometry& camera, bool ids, cv::Mat& colour) {
  const double scale = camera.intrinsics().width / 1280.0;
  const int thickness = std::max(1, static_cast<int>(std::lround(2 * scale)));
  const double z = cell.table_height;
  for (const world::TableSection& s : cell.sections) {
    const double x = s.pose.position.x, y = s.pose.position.y, h = kMarkingHalfSize;
    std::vector<cv::Point> outline;
    for (const Vec3& corner :
         {Vec3{x - h, y - h, z}, Vec3{x + h, y - h, z}, Vec3{x + h, y + h, z}, Vec3{x - h, y + h, z}}) {
      const std::optional<PixelDepth> p = camera.project(corner);
      if (!p) break;
      outline.emplace_back(static_cast<int>(std::lround(p->pixel.x)), static_cast<int>(std::lround(p->pixel.y)));
    }
    if (outline.size() != 4) continue;
    cv::polylines(colour, outline, true, kMarkingColour, thickness, cv::LINE_8);
    if (!ids) continue;
    // The id just outside the outline's image-bottom-left corner, clear of any block on it.
    const cv::Rect box = cv::boundingRect(outline);
    const double font = std::max(0.5, 1.0 * scale);
    cv::putText(colour, s.id, {box.x, box.y + box.height + static_cast<int>(14 * font)}, cv::FONT_HERSHEY_PLAIN, font,
                kMarkingColour, 1, cv::LINE_8);
  }
}

// A block's letter on its top face: Hershey glyphs sized to the face, drawn only where that
// face is the visible surface (an arm or another block over it hides the letter too).
void draw_letter(const std::string& letter, const std::vector<Vec3>& top, int top_index, const CameraGeometry& camera,
                 Buffers& b) {
  std::vector<cv::Point2d> px;
  cv::Point2d centre{0, 0};
  for (const Vec3& c : top) {
    const std::optional<PixelDepth> p = camera.project(c);
    if (!p) return;
    px.push_back(p->pixel);
    centre += p->pixel;
  }
  centre *= 1.0 / static_cast<double>(px.size());
  double side = 0;
  for (std::size_t i = 0; i < px.size(); ++i) side = std::max(side, cv::norm(px[i] - px[(i + 1) % px.size()]));
  if (side < 6) return;  // too small to write legibly

  constexpr int kFont = cv::FONT_HERSHEY_DUPLEX;
  const int thickness = std::max(1, static_cast<int>(std::lround(side / 14)));
  int baseline = 0;
  const cv::Size unit = cv::getTextSize(letter, kFont, 1.0, thickness, &baseline);
  const double font_scale = 0.55 * side / std::max(1, std::max(unit.height, unit.width));
  const cv::Size text = cv::getTextSize(letter, kFont, font_scale, thickness, &baseline);

  const cv::Rect image(0, 0, b.colour.cols, b.colour.rows);
  const cv::Rect roi = cv::Rect(static_cast<int>(centre.x - side), static_cast<int>(centre.y - side),
                                static_cast<int>(2 * side) + 1, static_cast<int>(2 * side) + 1) &
                       image;
  if (roi.empty()) return;
  cv::Mat glyph = cv::Mat::zeros(roi.size(), CV_8UC1);
  const cv::Point origin(static_cast<int>(std::lround(centre.x - text.width / 2.0)) - roi.x,
                         static_cast<int>(std::lround(centre.y + text.height / 2.0)) - roi.y);
  cv::putText(glyph, letter, origin, kFont, font_scale, 255, thickness, cv::LINE_8);
  const cv::Vec3b ink(static_cast<uchar>(kLetterColour[0]), static_cast<uchar>(kLetterColour[1]),
                      static_cast<uchar>(kLetterColour[2]));
  for (int v = 0; v < roi.height; ++v) {
    const uchar* g = glyph.ptr<uchar>(v);
    const int* surface = b.surface.ptr<int>(v + roi.y) + roi.x;
    cv::Vec3b* colour = b.colour.ptr<cv::Vec3b>(v + roi.y) + roi.x;
    for (int u = 0; u < roi.width; ++u) {
      if (g[u] != 0 && surface[u] == top_index) colour[u] = ink;
    }
  }
}

// A fast approximately Gaussian draw: the sum of four uniform bytes of one cv::RNG word
// (Irwin–Hall), centred and scaled to unit variance. cv::RNG::fill(NORMAL) costs ~10 ns a
// value, too slow for 2.8 M colour values a frame at 30 fps; this is ~1 ns, and its tails end
// at ±3.5σ — no wild outliers, which suits a sensor model.
float unit_normal(cv::RNG& rng) {
  const unsigned r = rng.next();
  const unsigned sum = (r & 0xFFU) + ((r >> 8) & 0xFFU) + ((r >> 16) & 0xFFU) + (r >> 24);
  constexpr float kMean = 510.0F;                  // 4 × 127.5
  constexpr float kInverseStd = 1.0F / 147.8005F;  // 1 / sqrt(4 × (256² − 1) / 12)
  return (static_cast<float>(sum) - kMean) * kInverseStd;
}

void add_noise(const CameraNoise& noise, cv::RNG& rng, cv::Mat& colour, cv::Mat& depth) {
  if (noise.blur_kernel >= 3) {
    const int k = noise.blur_kernel | 1;  // OpenCV wants an odd kernel
    cv::GaussianBlur(colour, colour, {k, k}, 0);
  }
  if (noise.colour_sigma > 0) {
    const auto sigma = static_cast<float>(noise.colour_sigma);
    for (int v = 0; v < colour.rows; ++v) {
      uchar* p = colour.ptr<uchar>(v);
      for (int i = 0; i < colour.cols * 3; ++i) p[i] = cv::saturate_cast<uchar>(p[i] + sigma * unit_normal(rng));
    }
  }
  if (noise.depth_sigma > 0 || noise.depth_dropout > 0) {
    const auto sigma = static_cast<float>(noise.depth_sigma);
    // Compared with a 32-bit draw; 2³² × fraction, so dropout = 1 drops every reading.
    const double cut = std::clamp(noise.depth_dropout, 0.0, 1.0) * 4294967296.0;
    for (int v = 0; v < depth.rows; ++v) {
      float* d = depth.ptr<float>(v);
      for (int u = 0; u < depth.cols; ++u) {
        if (!(d[u] > 0)) continue;  // noise never invents a reading
        if (sigma > 0) d[u] = std::max(0.0F, d[u] + sigma * unit_normal(rng));
        if (cut > 0 && rng.next() < cut) d[u] = 0;
      }
    }
  }
}

// The buffer `m` again if nobody else holds it and it fits, else a new one (the old one stays
// with whoever holds it).
cv::Mat reusable(cv::Mat& m, const world::CameraIntrinsics& size, int type) {
  const bool fits = m.rows == size.height && m.cols == size.width && m.type() == type;
  if (!fits || m.u == nullptr || m.u->refcount > 1) {
    m.release();
    m.create(size.height, size.width, type);
  }
  return m;
}

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

}  // namespace

std::span<const ColourEntry> block_colour_table() {
  return kColourTable;
}

std::optional<cv::Scalar> block_colour_bgr(std::string_view word) {
  for (const ColourEntry& e : kColourTable) {
    if (e.word.size() == word.size() &&
        std::equal(word.begin(), word.end(), e.word.begin(), [](char a, char b) { return lower(a) == b; })) {
      return e.bgr;
    }
  }
  return std::nullopt;
}

cv::Scalar render_colour(std::string_view word) {
  return block_colour_bgr(word).value_or(kUnknownBlockColour);
}

SimulatedCamera::SimulatedCamera(SimulatedCameraOptions options) : options_(options), rng_(options.noise.seed) {}

void SimulatedCamera::reseed(std::uint64_t seed) {
  rng_ = cv::RNG(seed);
}

RenderedFrame SimulatedCamera::render(const world::World& world, const RenderRequest& request) {
  const world::Cell& cell = world.cell;
  world::CameraIntrinsics intrinsics = cell.camera.intrinsics;
  if (options_.width > 0 && options_.height > 0) {
    intrinsics = scaled_intrinsics(intrinsics, options_.width, options_.height);
  }
  const CameraGeometry camera(intrinsics, cell.camera.pose);
  const double reference_z = cell.table_height + world::kBlockSize;  // a block on the table: shade 1
  const FaceList list(reference_z);

  std::vector<Face> faces;
  // The floor (world z = 0) under everything, then the table as a slab.
  {
    const Vec3 c = cell.camera.pose.position;
    constexpr double kFloorHalf = 20;
    Face floor;
    floor.corners = {{c.x - kFloorHalf, c.y - kFloorHalf, 0},
                     {c.x + kFloorHalf, c.y - kFloorHalf, 0},
                     {c.x + kFloorHalf, c.y + kFloorHalf, 0},
                     {c.x - kFloorHalf, c.y + kFloorHalf, 0}};
    floor.normal = {0, 0, 1};
    floor.bgr = shaded(kFloorColour, 1);
    faces.push_back(std::move(floor));
  }
  // The table the collision world checks motion against (world::table_box), so that an
  // image shows table only where the robot has one.
  const world::TableBox table = world::table_box(cell);
  list.box(world::Pose{table.centre(), {}}, table.size(), kTableColour, 0, 0, false, faces);
  const std::size_t first_object = faces.size();

  // Objects bottom-up by their top (the painter's order the tie rule relies on).
  struct Item {
    double top;
    std::vector<Face> faces;
    int block = -1;  // index into world.blocks
  };
  std::vector<Item> items;
  {
    Item basket{cell.basket.pose.position.z - world::kBlockSize / 2 + cell.basket.size.z, {}};
    basket_faces(cell, list, basket.faces);
    items.push_back(std::move(basket));
  }
  for (std::size_t i = 0; i < world.blocks.size(); ++i) {
    const world::Block& block = world.blocks[i];
    std::optional<world::Pose> pose = world::pose_of(world, block.id);
    if (!pose) {
      const auto held = request.held.find(block.id);
      if (held == request.held.end()) continue;
      pose = held->second;
    }
    const auto id = static_cast<std::uint16_t>(std::min<std::size_t>(i + 1, kShapeInstance - 1));
    Item item{pose->position.z + block.size / 2, {}, static_cast<int>(i)};
    list.box(*pose, {block.size, block.size, block.size}, render_colour(block.colour), id,
             options_.instance_sides ? id : std::uint16_t{0}, true, item.faces);
    items.push_back(std::move(item));
  }
  for (const RenderShape& s : request.shapes) {
    Item item{s.pose.position.z + std::max({s.size.x, s.size.y, s.size.z}) / 2, {}};
    if (s.kind == RenderShape::Kind::Cylinder) {
      list.cylinder(s, item.faces);
    } else {
      list.box(s.pose, s.size, s.bgr, kShapeInstance, kShapeInstance, true, item.faces);
    }
    items.push_back(std::move(item));
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.top < b.top; });

  // Where each lettered block's top face lands in the face list.
  struct LetterAt {
    const world::Block* block;
    int top_face;
  };
  std::vector<LetterAt> letters;
  for (Item& item : items) {
    for (Face& f : item.faces) {
      if (item.block >= 0 && f.normal.z > 0.9 && !world.blocks[static_cast<std::size_t>(item.block)].letter.empty()) {
        letters.push_back({&world.blocks[static_cast<std::size_t>(item.block)], static_cast<int>(faces.size())});
      }
      faces.push_back(std::move(f));
    }
  }

  Buffers b{reusable(colour_, intrinsics, CV_8UC3), reusable(depth_, intrinsics, CV_32FC1),
            reusable(surface_, intrinsics, CV_32SC1)};
  b.colour.setTo(cv::Scalar(0, 0, 0));
  b.depth.setTo(std::numeric_limits<float>::infinity());
  b.surface.setTo(-1);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (i == first_object) draw_markings(cell, camera, options_.section_ids, b.colour);
    rasterise(faces[i], static_cast<int>(i), camera, b);
  }
  if (faces.size() == first_object) draw_markings(cell, camera, options_.section_ids, b.colour);
  for (const LetterAt& l : letters) {
    draw_letter(l.block->letter, faces[static_cast<std::size_t>(l.top_face)].corners, l.top_face, camera, b);
  }

  RenderedFrame out;
  out.instances = reusable(instances_, intrinsics, CV_16UC1);
  for (int v = 0; v < b.surface.rows; ++v) {
    const int* s = b.surface.ptr<int>(v);
    auto* o = out.instances.ptr<std::uint16_t>(v);
    float* d = b.depth.ptr<float>(v);
    for (int u = 0; u < b.surface.cols; ++u) {
      if (s[u] < 0) {
        o[u] = 0;
        d[u] = 0;  // nothing there: no reading
      } else {
        o[u] = faces[static_cast<std::size_t>(s[u])].instance;
      }
    }
  }
  if (options_.noise.any()) add_noise(options_.noise, rng_, b.colour, b.depth);

  out.frame.colour = b.colour;
  out.frame.depth = b.depth;
  out.frame.intrinsics = intrinsics;
  out.frame.camera_pose = cell.camera.pose;
  out.frame.timestamp = request.timestamp;
  out.frame.simulated = true;
  out.frame.source = "simulated";
  return out;
}

double measure_render_fps(const world::World& world, int width, int height, int frames, const CameraNoise& noise) {
  SimulatedCameraOptions options;
  options.width = width;
  options.height = height;
  options.noise = noise;
  SimulatedCamera camera(options);
  (void)camera.render(world);  // warm-up: first-touch allocations, font tables
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) (void)camera.render(world);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return seconds > 0 ? frames / seconds : 0;
}

}  // namespace nesy::perception
