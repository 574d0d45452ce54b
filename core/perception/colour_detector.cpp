#include "perception/colour_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "perception/camera_geometry.h"
#include "perception/colour_table.h"
#include "perception/detector_query.h"
#include "perception/glyph_reader.h"
#include "perception/lifting.h"

namespace nesy::perception {

namespace {

constexpr double kLevelTolerance = 0.006;  // metres: a top face is k blocks high ± this (depth noise, sides' top rows)
constexpr double kMinSquareness = 0.7;     // shorter / longer minAreaRect side
constexpr double kMinSolidity = 0.6;       // the colour's own pixels / the filled region (a letter takes ~20 %)
constexpr double kAreaLow = 0.5;           // region area / expected face area
constexpr double kAreaHigh = 1.6;
constexpr int kMinSideVotes = 6;            // pixels of a hidden level's side before its colour is read
constexpr double kMinSideOwn = 0.3;         // mean weight of the level's own colour in its unmixed pixels
constexpr double kSideMargin = 8;           // residual² per pixel the runner-up colour must be worse by
constexpr double kSideResidualCap = 900;    // residual² per pixel at most (a stray pixel is not a verdict)
constexpr double kNeighbourCost = 60;       // per pixel, × the weight the neighbours' colours take in it
const cv::Vec3d kTableGrey(120, 128, 134);  // the table, when too little of it shows to measure

// `o` as a convex mix of `parts` (up to 4 colours): the least-squares weights (≥ 0, sum 1)
// and the squared residual. Every subset's affine least-squares fit, the feasible best.
struct Mixture {
  std::array<double, 4> weights{};
  double residual = std::numeric_limits<double>::infinity();
};

Mixture convex_mix(const cv::Vec3d& o, const std::vector<cv::Vec3d>& parts) {
  Mixture best;
  const std::size_t n = std::min<std::size_t>(parts.size(), 4);
  for (unsigned subset = 1; subset < (1U << n); ++subset) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < n; ++i)
      if ((subset >> i) & 1U) idx.push_back(i);
    const std::size_t m = idx.size() - 1;  // free weights
    // o − p0 ≈ Σ w_i (p_i − p0), i ≥ 1.
    const cv::Vec3d y = o - parts[idx[0]];
    std::array<double, 3> w{};
    if (m > 0) {
      if (m > 3) continue;
      std::array<cv::Vec3d, 3> a;
      for (std::size_t i = 0; i < m; ++i) a[i] = parts[idx[i + 1]] - parts[idx[0]];
      cv::Matx33d ata = cv::Matx33d::eye();
      cv::Vec3d aty(0, 0, 0);
      for (std::size_t i = 0; i < m; ++i) {
        aty[static_cast<int>(i)] = a[i].dot(y);
        for (std::size_t k = 0; k < m; ++k) ata(static_cast<int>(i), static_cast<int>(k)) = a[i].dot(a[k]);
      }
      cv::Vec3d sol;
      if (!cv::solve(ata, aty, sol, cv::DECOMP_CHOLESKY))
        continue;  // singular: parts in line, a smaller subset covers it
      for (std::size_t i = 0; i < m; ++i) w[i] = sol[static_cast<int>(i)];
    }
    double sum = 0;
    bool feasible = true;
    for (std::size_t i = 0; i < m; ++i) {
      if (w[i] < -1e-9) feasible = false;
      sum += w[i];
    }
    if (!feasible || sum > 1 + 1e-9) continue;
    cv::Vec3d fit = parts[idx[0]];
    for (std::size_t i = 0; i < m; ++i) fit += w[i] * (parts[idx[i + 1]] - parts[idx[0]]);
    const cv::Vec3d e = o - fit;
    const double r = e.dot(e);
    if (r < best.residual) {
      best.residual = r;
      best.weights = {};
      best.weights[idx[0]] = 1 - sum;
      for (std::size_t i = 0; i < m; ++i) best.weights[idx[i + 1]] = w[i];
    }
  }
  return best;
}

cv::Mat kernel(int size) {
  return cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size));
}

Box2d box_of(const cv::Mat& mask) {
  const cv::Rect r = cv::boundingRect(mask);
  return {static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.x + r.width),
          static_cast<double>(r.y + r.height)};
}

std::string block_label(const std::string& colour, const std::string& letter) {
  if (!letter.empty()) return "block " + letter;
  if (!colour.empty()) return colour + " block";
  return "block";
}

// 1 at the ideal, falling linearly to 0 at the limit.
double closeness(double value, double ideal, double limit) {
  return std::clamp(1 - std::abs(value - ideal) / std::abs(limit - ideal), 0.0, 1.0);
}

// What the detector computed once per frame.
struct Views {
  cv::Mat classes;  // classify_colours of the median-filtered colour image
  cv::Mat points;   // world_points, or empty without depth
  cv::Mat height;   // CV_32FC1 metres above the table, NaN without a reading; empty without depth
  cv::Mat level;    // CV_8UC1: k where the height is k blocks ± tolerance, else 0; empty without depth
};

class Scan {
 public:
  Scan(const Frame& frame, const ColourDetectorOptions& options) : frame_(frame), o_(options) {
    cv::Mat smooth;
    cv::medianBlur(frame.colour, smooth, 3);
    v_.classes = classify_colours(smooth);
    has_depth_ = !frame.depth.empty();
    if (!has_depth_) return;
    v_.points = world_points(frame);
    v_.height.create(frame.depth.size(), CV_32FC1);
    v_.level = cv::Mat::zeros(frame.depth.size(), CV_8UC1);
    for (int r = 0; r < v_.points.rows; ++r) {
      const cv::Vec3f* p = v_.points.ptr<cv::Vec3f>(r);
      float* h = v_.height.ptr<float>(r);
      std::uint8_t* l = v_.level.ptr<std::uint8_t>(r);
      for (int c = 0; c < v_.points.cols; ++c) {
        h[c] = static_cast<float>(p[c][2] - o_.table_height);
        if (!std::isfinite(h[c])) continue;
        const double k = std::round(h[c] / o_.block_size);
        if (k >= 1 && k <= o_.max_levels && std::abs(h[c] - k * o_.block_size) <= kLevelTolerance) {
          l[c] = static_cast<std::uint8_t>(k);
        }
      }
    }
  }

  std::vector<Detection> run() {
    std::vector<Detection> out = top_faces();
    if (has_depth_) {
      const std::size_t visible = out.size();
      // A copy: hidden_below appends to `out`, which may move its elements.
      for (std::size_t i = 0; i < visible; ++i) {
        const Detection top = out[i];
        hidden_below(top, out);
      }
    }
    std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
    if (std::optional<Detection> basket = find_basket()) out.push_back(std::move(*basket));
    return out;
  }

 private:
  // Expected side of a block's top face in pixels at `depth` metres.
  [[nodiscard]] double face_pixels(double depth) const {
    return (frame_.intrinsics.fx + frame_.intrinsics.fy) / 2 * o_.block_size / depth;
  }

  // The depth a face at `level` blocks above the table has, for a camera looking down.
  [[nodiscard]] double depth_at_level(int level) const {
    const CameraGeometry camera(frame_.intrinsics, frame_.camera_pose);
    const world::Vec3 axis = camera.direction_to_world({0, 0, 1});
    const double above = camera.centre().z - (o_.table_height + level * o_.block_size);
    return above / std::max(0.1, -axis.z);
  }

  [[nodiscard]] double median_depth(const cv::Mat& mask) const {
    std::vector<float> d;
    for (int r = 0; r < mask.rows; ++r) {
      const std::uint8_t* m = mask.ptr<std::uint8_t>(r);
      const float* z = frame_.depth.ptr<float>(r);
      for (int c = 0; c < mask.cols; ++c) {
        if (m[c] != 0 && z[c] > 0 && std::isfinite(z[c])) d.push_back(z[c]);
      }
    }
    if (d.empty()) return 0;
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    return d[d.size() / 2];
  }

  // Connected regions of one colour (at one level, with depth) that look like a top face.
  std::vector<Detection> top_faces() {
    std::vector<Detection> out;
    const std::vector<ColourRange>& table = colour_table();
    for (std::size_t k = 0; k < table.size(); ++k) {
      const cv::Mat colour = v_.classes == static_cast<int>(k + 1);
      if (cv::countNonZero(colour) == 0) continue;
      for (int level = has_depth_ ? 1 : 0; level <= (has_depth_ ? o_.max_levels : 0); ++level) {
        cv::Mat region = has_depth_ ? (colour & (v_.level == level)) : colour.clone();
        if (cv::countNonZero(region) < 8) continue;
        cv::morphologyEx(region, region, cv::MORPH_OPEN, kernel(3));
        cv::morphologyEx(region, region, cv::MORPH_CLOSE, kernel(3));
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        for (const std::vector<cv::Point>& contour : contours) {
          if (std::optional<Detection> d = face(contour, colour, level, table[k].name)) out.push_back(std::move(*d));
        }
      }
    }
    return out;
  }

  std::optional<Detection> face(const std::vector<cv::Point>& contour, const cv::Mat& colour, int level,
                                const std::string& name) {
    const double area = cv::contourArea(contour);
    if (area < 12) return std::nullopt;
    cv::Mat filled = cv::Mat::zeros(colour.size(), CV_8UC1);
    cv::drawContours(filled, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255), cv::FILLED);
    const double filled_area = cv::countNonZero(filled);
    const double solidity = cv::countNonZero(filled & colour) / std::max(1.0, filled_area);
    if (solidity < kMinSolidity) return std::nullopt;  // a ring of blurred edge pixels round another colour
    // The expected size: at the measured depth, or anywhere a face could be without depth.
    double expected_low = 0;
    double expected_high = 0;
    double expected = 0;
    if (has_depth_) {
      const double d = median_depth(filled);
      if (d <= 0) return std::nullopt;
      expected = expected_low = expected_high = face_pixels(d) * face_pixels(d);
    } else {
      expected_low = std::pow(face_pixels(depth_at_level(1)), 2);
      expected_high = std::pow(face_pixels(depth_at_level(o_.max_levels)), 2);
      expected = std::clamp(filled_area, expected_low, expected_high);
    }
    if (filled_area < kAreaLow * expected_low || filled_area > kAreaHigh * expected_high) return std::nullopt;
    const cv::RotatedRect rect = cv::minAreaRect(contour);
    const double longer = std::max(rect.size.width, rect.size.height);
    const double squareness = std::min(rect.size.width, rect.size.height) / std::max(1.0F, static_cast<float>(longer));
    if (squareness < kMinSquareness) return std::nullopt;
    const double rect_fill = filled_area / std::max(1.0, static_cast<double>(rect.size.area()));
    if (rect_fill < 0.75) return std::nullopt;

    Detection d;
    d.colour = name;
    d.mask = filled;
    if (has_depth_) {
      // Depth is not blurred: the face is the pixels at its level near the colour region,
      // which gives back the edge pixels the blur mixed with the table.
      cv::Mat near;
      cv::dilate(filled, near, kernel(5));
      cv::Mat refined = near & (v_.level == level);
      cv::morphologyEx(refined, refined, cv::MORPH_CLOSE, kernel(3));
      std::vector<std::vector<cv::Point>> outer;
      cv::findContours(refined.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
      if (!outer.empty()) {
        const auto largest = std::max_element(outer.begin(), outer.end(), [](const auto& a, const auto& b) {
          return cv::contourArea(a) < cv::contourArea(b);
        });
        d.mask = cv::Mat::zeros(colour.size(), CV_8UC1);
        cv::drawContours(d.mask, outer, static_cast<int>(largest - outer.begin()), cv::Scalar(255), cv::FILLED);
      }
    }
    d.box = box_of(d.mask);
    const GlyphRead glyph = read_glyph(frame_.colour, d.mask);
    d.letter = glyph.letter;
    const double shape =
        std::min({closeness(squareness, 1, kMinSquareness), closeness(solidity, 1, kMinSolidity),
                  closeness(filled_area / expected, 1, filled_area > expected ? kAreaHigh : kAreaLow)});
    d.score = 0.6 + 0.4 * shape;
    if (glyph.has_glyph && glyph.letter.empty()) d.score *= 0.8;  // a letter it could not read
    d.label = block_label(d.colour, d.letter);
    if (has_depth_) d.box3d = lift_top_face(frame_, d.mask, o_.block_size);
    return d;
  }

  // The blocks under a visible top face: their own tops are covered, but the tower's side
  // facing the image centre shows. Pixels inside the column's footprint at level j's
  // heights are level j's side; its colour is read by unmixing them (side_colour).
  void hidden_below(const Detection& top, std::vector<Detection>& out) {
    if (!top.box3d) return;
    const Box3d& box = *top.box3d;
    const int top_level =
        static_cast<int>(std::lround((box.pose.position.z + box.size.z / 2 - o_.table_height) / o_.block_size));
    if (top_level < 2) return;
    const double yaw = yaw_of(box.pose);
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    const double half = o_.block_size / 2 + 0.003;
    // The tower's side lies between its top face and the image centre, at most a tower's
    // projected height away.
    const double side_px = face_pixels(std::max(0.1, median_depth(top.mask)));
    const int reach = static_cast<int>(std::ceil(side_px * top_level));
    const cv::Rect image(0, 0, frame_.colour.cols, frame_.colour.rows);
    const cv::Rect area = cv::Rect(static_cast<int>(top.box.x_min) - reach, static_cast<int>(top.box.y_min) - reach,
                                   static_cast<int>(top.box.x_max - top.box.x_min) + 2 * reach,
                                   static_cast<int>(top.box.y_max - top.box.y_min) + 2 * reach) &
                          image;
    // level_pixels[j − 1]: where level j's side shows.
    std::vector<std::vector<cv::Point>> level_pixels(static_cast<std::size_t>(top_level));
    for (int r = area.y; r < area.y + area.height; ++r) {
      const cv::Vec3f* p = v_.points.ptr<cv::Vec3f>(r);
      const float* h = v_.height.ptr<float>(r);
      for (int c = area.x; c < area.x + area.width; ++c) {
        if (!std::isfinite(h[c])) continue;
        const double dx = p[c][0] - box.pose.position.x, dy = p[c][1] - box.pose.position.y;
        if (std::abs(cy * dx + sy * dy) > half || std::abs(-sy * dx + cy * dy) > half) continue;
        // Level j spans heights ((j−1)·s, j·s); its top rows belong to the block above.
        const double in_blocks = h[c] / o_.block_size;
        const int j = static_cast<int>(std::floor(in_blocks)) + 1;
        if (j < 1 || j >= top_level) continue;
        const double within = in_blocks - (j - 1);
        if (within < 0.06 || within > 0.94) continue;  // the seam between two blocks
        level_pixels[static_cast<std::size_t>(j - 1)].emplace_back(c, r);
      }
    }
    // The level's colour. A side near the image centre is a strip of a few pixels, every one
    // of them blurred with its neighbours: the table (or the side of the block below) on one
    // side, the side of the block above on the other. Its pixels do not fall in the top-face
    // ranges (orange reads brown, purple pink), so each pixel is unmixed instead: explained as
    // a convex mix of a candidate colour at side shade and the neighbours' colours, and the
    // candidate that explains the level best wins, if clearly.
    const cv::Vec3d table = table_colour(area);
    std::vector<std::string> colour_of(static_cast<std::size_t>(top_level) + 1);  // by level, "" unknown
    colour_of[static_cast<std::size_t>(top_level)] = top.colour;
    // Top-down first (the block above known), then again with the block below known too.
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = top_level - 1; j >= 1; --j) {
        const std::string below = j == 1 ? std::string() : colour_of[static_cast<std::size_t>(j - 1)];
        colour_of[static_cast<std::size_t>(j)] =
            side_colour(level_pixels[static_cast<std::size_t>(j - 1)], table,
                        colour_of[static_cast<std::size_t>(j + 1)], pass == 0 ? std::string() : below);
      }
    }
    for (int j = top_level - 1; j >= 1; --j) {
      const std::vector<cv::Point>& level = level_pixels[static_cast<std::size_t>(j - 1)];
      Detection d;
      d.mask = cv::Mat::zeros(frame_.colour.size(), CV_8UC1);
      d.colour = colour_of[static_cast<std::size_t>(j)];
      if (!d.colour.empty()) {
        for (const cv::Point& px : level) d.mask.at<std::uint8_t>(px) = 255;
        d.box = box_of(d.mask);
        d.score = 0.45 + 0.3 * std::min(1.0, static_cast<double>(level.size()) / 40);
      } else {
        d.box = top.box;  // nothing of it shows clearly: it is where the tower is
        d.score = 0.3;
      }
      d.label = block_label(d.colour, "");
      Box3d b = box;
      b.pose.position.z = o_.table_height + (j - 0.5) * o_.block_size;
      d.box3d = b;
      out.push_back(std::move(d));
    }
  }

  // The bare table's colour around a tower: the median of the pixels at table height.
  [[nodiscard]] cv::Vec3d table_colour(const cv::Rect& area) const {
    std::array<std::vector<int>, 3> channels;
    for (int r = area.y; r < area.y + area.height; ++r) {
      const float* h = v_.height.ptr<float>(r);
      const cv::Vec3b* bgr = frame_.colour.ptr<cv::Vec3b>(r);
      for (int c = area.x; c < area.x + area.width; ++c) {
        if (!std::isfinite(h[c]) || std::abs(h[c]) > 0.004) continue;
        for (int k = 0; k < 3; ++k) channels[static_cast<std::size_t>(k)].push_back(bgr[c][k]);
      }
    }
    if (channels[0].size() < 20) return kTableGrey;
    cv::Vec3d out;
    for (int k = 0; k < 3; ++k) {
      std::vector<int>& v = channels[static_cast<std::size_t>(k)];
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      out[k] = v[v.size() / 2];
    }
    return out;
  }

  // The colour word of a side strip's pixels, or "" when too few or no candidate explains them
  // clearly better than its runner-up. `above` / `below`: the neighbouring levels' colours
  // ("" unknown; below "" at the bottom means the table is the other neighbour).
  [[nodiscard]] std::string side_colour(const std::vector<cv::Point>& level, const cv::Vec3d& table,
                                        const std::string& above, const std::string& below) const {
    if (static_cast<int>(level.size()) < kMinSideVotes) return "";
    const std::optional<cv::Vec3d> up = above.empty() ? std::nullopt : reference_bgr(above);
    const std::optional<cv::Vec3d> down = below.empty() ? std::nullopt : reference_bgr(below);
    std::vector<cv::Vec3d> observed;
    observed.reserve(level.size());
    for (const cv::Point& px : level) observed.push_back(cv::Vec3d(frame_.colour.at<cv::Vec3b>(px)));
    struct Fit {
      double residual = std::numeric_limits<double>::infinity();
      double own = 0;
    };
    const std::vector<ColourRange>& table_words = colour_table();
    std::vector<Fit> fits(table_words.size());
    for (std::size_t k = 0; k < table_words.size(); ++k) {
      const std::optional<cv::Vec3d> ref = reference_bgr(table_words[k].name);
      if (!ref) continue;
      for (const double shade : {0.55, 0.6, 0.65}) {
        std::vector<cv::Vec3d> parts{*ref * shade, table};
        if (up) parts.push_back(*up * shade);
        if (down) parts.push_back(*down * shade);
        Fit f;
        f.residual = 0;
        for (const cv::Vec3d& o : observed) {
          const Mixture m = convex_mix(o, parts);
          f.residual += std::min(m.residual, kSideResidualCap);
          f.own += m.weights[0];
        }
        // What the neighbours have to explain costs too: a candidate that needs half of every
        // pixel from the block above (red under yellow passing for orange) is less likely
        // than one that explains the strip by itself.
        f.residual += kNeighbourCost * (static_cast<double>(observed.size()) - f.own);
        f.own /= static_cast<double>(observed.size());
        if (f.residual < fits[k].residual) fits[k] = f;
      }
    }
    std::size_t best = 0;
    for (std::size_t k = 1; k < fits.size(); ++k)
      if (fits[k].residual < fits[best].residual) best = k;
    double second = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < fits.size(); ++k)
      if (k != best) second = std::min(second, fits[k].residual);
    const double n = static_cast<double>(observed.size());
    if (fits[best].own < kMinSideOwn) return "";
    if (second - fits[best].residual < kSideMargin * n) return "";
    return table_words[best].name;
  }

  std::optional<Detection> find_basket() {
    cv::Mat smooth;
    cv::medianBlur(frame_.colour, smooth, 3);
    cv::Mat hsv;
    cv::cvtColor(smooth, hsv, cv::COLOR_BGR2HSV);
    const ColourRange& brown = basket_colour();
    cv::Mat mask;
    if (brown.hue_min <= brown.hue_max) {
      cv::inRange(hsv, cv::Scalar(brown.hue_min, brown.sat_min, brown.val_min),
                  cv::Scalar(brown.hue_max, brown.sat_max, brown.val_max), mask);
    }
    if (has_depth_) {
      // Walls and floor stand between the table and the rim.
      const cv::Mat inside = (v_.height > 0.001) & (v_.height < o_.basket_size.z + kLevelTolerance);
      mask &= inside;
    }
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernel(5));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    const double f = (frame_.intrinsics.fx + frame_.intrinsics.fy) / 2;
    std::optional<Detection> best;
    for (const std::vector<cv::Point>& contour : contours) {
      const cv::RotatedRect rect = cv::minAreaRect(contour);
      const double longer = std::max(rect.size.width, rect.size.height);
      const double shorter = std::min(rect.size.width, rect.size.height);
      if (longer < 8 || shorter / longer < kMinSquareness) continue;
      cv::Mat filled = cv::Mat::zeros(mask.size(), CV_8UC1);
      cv::drawContours(filled, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255), cv::FILLED);
      // Its outline's expected size: at the rim's depth, or between the rim's and the
      // floor's without depth.
      const double rim_depth = has_depth_
                                   ? median_depth(filled & (cv::abs(v_.height - o_.basket_size.z) < kLevelTolerance))
                                   : depth_at_level(0) - o_.basket_size.z;
      if (rim_depth <= 0) continue;
      const double expected = f * o_.basket_size.x / rim_depth;
      const double size = (longer + shorter) / 2;
      const double low = has_depth_ ? 0.8 : 0.7, high = has_depth_ ? 1.2 : 1.3;
      if (size < low * expected || size > high * expected) continue;
      Detection d;
      d.label = "basket";
      d.mask = filled & mask;
      d.box = box_of(filled);
      d.score =
          0.6 + 0.4 * std::min(closeness(shorter / longer, 1, kMinSquareness), closeness(size / expected, 1, high));
      if (has_depth_) {
        const cv::Mat rim = filled & (cv::abs(v_.height - o_.basket_size.z) < kLevelTolerance);
        std::optional<Box3d> b = lift_top_face(frame_, rim, o_.basket_size.z);
        if (b) {
          d.box3d = complete_at_border(*b, filled, o_.basket_size);
          if (d.box3d->size.x != b->size.x || d.box3d->size.y != b->size.y) d.score *= 0.9;
        }
      }
      if (!best || d.score > best->score) best = std::move(d);
    }
    return best;
  }

  // A box cut by the image border (the paper's basket sits at the bottom edge of the
  // view) measures short on the cut side: grow it back to the known size, away from the
  // border, so its centre is where the object's is.
  [[nodiscard]] Box3d complete_at_border(Box3d box, const cv::Mat& mask, const world::Vec3& known) const {
    const cv::Rect r = cv::boundingRect(mask);
    const int w = mask.cols, h = mask.rows;
    cv::Point2d toward(0, 0);  // image direction of the cut
    if (r.x <= 0) toward.x -= 1;
    if (r.x + r.width >= w) toward.x += 1;
    if (r.y <= 0) toward.y -= 1;
    if (r.y + r.height >= h) toward.y += 1;
    if (toward == cv::Point2d(0, 0)) return box;
    // That image direction in the world, on the table plane.
    const CameraGeometry camera(frame_.intrinsics, frame_.camera_pose);
    const std::optional<PixelDepth> at = camera.project(box.pose.position);
    if (!at) return box;
    const world::Vec3 a = camera.deproject(at->pixel, at->depth);
    const world::Vec3 b = camera.deproject(at->pixel + toward, at->depth);
    double dx = b.x - a.x, dy = b.y - a.y;
    const double n = std::hypot(dx, dy);
    if (n <= 0) return box;
    dx /= n;
    dy /= n;
    const double yaw = yaw_of(box.pose);
    const double ux = std::cos(yaw), uy = std::sin(yaw);
    // Along the box's own x and y axes: how much is missing, and which way the cut faces.
    const double along_x = dx * ux + dy * uy, along_y = -dx * uy + dy * ux;
    const double missing_x = std::abs(along_x) > 0.3 ? std::max(0.0, known.x - box.size.x) : 0;
    const double missing_y = std::abs(along_y) > 0.3 ? std::max(0.0, known.y - box.size.y) : 0;
    const double shift_x = (along_x > 0 ? 1 : -1) * missing_x / 2, shift_y = (along_y > 0 ? 1 : -1) * missing_y / 2;
    box.pose.position.x += shift_x * ux - shift_y * uy;
    box.pose.position.y += shift_x * uy + shift_y * ux;
    box.size.x += missing_x;
    box.size.y += missing_y;
    return box;
  }

  const Frame& frame_;
  const ColourDetectorOptions& o_;
  Views v_;
  bool has_depth_ = false;
};

bool answers(const Detection& d, const DetectorQuery& q) {
  if (q.kind == DetectorQuery::Kind::Basket) return d.label == "basket";
  if (d.label == "basket") return false;
  if (!q.colour.empty() && d.colour != q.colour) return false;
  if (!q.letter.empty() && d.letter != q.letter) return false;
  return true;
}

}  // namespace

ColourDetectorOptions ColourDetectorOptions::for_cell(const world::Cell& cell) {
  ColourDetectorOptions o;
  o.table_height = cell.table_height;
  o.basket_size = cell.basket.size;
  return o;
}

ColourDetector::ColourDetector(ColourDetectorOptions options) : options_(options) {}

std::vector<Detection> ColourDetector::detect_all(const Frame& frame) const {
  if (const std::optional<std::string> bad = check_frame(frame, false)) throw std::runtime_error(*bad);
  // Depth is optional, but depth that is there must be usable.
  if (!frame.depth.empty()) {
    if (const std::optional<std::string> bad = check_frame(frame, true)) throw std::runtime_error(*bad);
  }
  return Scan(frame, options_).run();
}

std::vector<Detection> ColourDetector::detect(const Frame& frame, const std::string& query) {
  std::vector<Detection> all = detect_all(frame);  // a bad frame throws whatever the query
  const std::optional<DetectorQuery> q = parse_detector_query(query);
  std::vector<Detection> out;
  if (!q) return out;
  for (Detection& d : all) {
    if (!answers(d, *q)) continue;
    d.label = query;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace nesy::perception
