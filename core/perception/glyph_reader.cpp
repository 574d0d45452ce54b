#include "perception/glyph_reader.h"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace nesy::perception {

namespace {

constexpr int kSide = 32;              // normalised glyph size
constexpr double kMinScore = 0.55;     // below: not one of our letters
constexpr double kMinMargin = 0.04;    // closer runner-up: ambiguous (O/Q, M/N at low resolution)
constexpr double kMinInkShare = 0.02;  // of the face's inner area: less is a blank face

// Binary strokes (255) → the normalised float glyph: bounding box, padded to a centred
// square (keeps I narrow and W wide), resized with area averaging, zero mean.
cv::Mat normalise(const cv::Mat& strokes) {
  const cv::Rect box = cv::boundingRect(strokes);
  if (box.area() == 0) return {};
  const int side = std::max(box.width, box.height);
  cv::Mat square(side, side, CV_8UC1, cv::Scalar(0));
  strokes(box).copyTo(square(cv::Rect((side - box.width) / 2, (side - box.height) / 2, box.width, box.height)));
  cv::Mat out;
  cv::resize(square, out, cv::Size(kSide, kSide), 0, 0, cv::INTER_AREA);
  out.convertTo(out, CV_32F, 1.0 / 255);
  return out;
}

double correlation(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat r;
  cv::matchTemplate(a, b, r, cv::TM_CCOEFF_NORMED);
  return r.at<float>(0, 0);
}

// A…Z at the observed stroke height in each Hershey font and a few stroke widths:
// matching at the observed size reproduces how strokes thicken relative to the glyph.
std::array<std::vector<cv::Mat>, 26> templates(int glyph_height) {
  static const int fonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_COMPLEX,
                              cv::FONT_HERSHEY_TRIPLEX, cv::FONT_HERSHEY_PLAIN};
  std::array<std::vector<cv::Mat>, 26> out;
  for (const int font : fonts) {
    int base = 0;
    const cv::Size unit = cv::getTextSize("H", font, 1.0, 1, &base);
    const double scale = std::max(0.2, glyph_height / static_cast<double>(std::max(1, unit.height)));
    for (const int thickness : {1, 2, 3, 4}) {
      if (thickness > 1 && thickness * 3 > glyph_height) continue;  // a blob, not a letter
      for (int k = 0; k < 26; ++k) {
        const std::string text(1, static_cast<char>('A' + k));
        const int pad = 4 + thickness;
        const cv::Size size = cv::getTextSize(text, font, scale, thickness, &base);
        cv::Mat canvas(size.height + base + 2 * pad, size.width + 2 * pad, CV_8UC1, cv::Scalar(0));
        cv::putText(canvas, text, cv::Point(pad, pad + size.height), font, scale, cv::Scalar(255), thickness,
                    cv::LINE_AA);
        cv::Mat strokes = canvas > 127;
        cv::Mat n = normalise(strokes);
        if (!n.empty()) out[static_cast<std::size_t>(k)].push_back(n);
      }
    }
  }
  return out;
}

}  // namespace

GlyphRead read_glyph(const cv::Mat& bgr, const cv::Mat& face) {
  GlyphRead read;
  const cv::Rect box = cv::boundingRect(face);
  if (box.width < 8 || box.height < 8) return read;
  // The face's inside, away from the blurred edge.
  cv::Mat inner;
  const int margin = std::max(1, std::min(box.width, box.height) / 10);
  cv::erode(face(box), inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * margin + 1, 2 * margin + 1)));
  const int inner_area = cv::countNonZero(inner);
  if (inner_area < 16) return read;
  cv::Mat grey;
  cv::cvtColor(bgr(box), grey, cv::COLOR_BGR2GRAY);
  // Ink = clearly darker than the face's own brightness (its median over the inside).
  std::vector<std::uint8_t> values;
  for (int r = 0; r < grey.rows; ++r) {
    for (int c = 0; c < grey.cols; ++c) {
      if (inner.at<std::uint8_t>(r, c) != 0) values.push_back(grey.at<std::uint8_t>(r, c));
    }
  }
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
  const double paper = values[values.size() / 2];
  cv::Mat ink = (grey < paper * 0.6) & inner;
  if (cv::countNonZero(ink) < kMinInkShare * inner_area) return read;
  read.has_glyph = true;
  const cv::Mat glyph = normalise(ink);
  const std::array<std::vector<cv::Mat>, 26> all = templates(cv::boundingRect(ink).height);
  std::array<double, 26> best{};
  best.fill(-1);
  for (std::size_t k = 0; k < all.size(); ++k) {
    for (const cv::Mat& t : all[k]) best[k] = std::max(best[k], correlation(glyph, t));
  }
  std::array<std::size_t, 26> order{};
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return best[a] > best[b]; });
  read.score = best[order[0]];
  read.margin = best[order[0]] - best[order[1]];
  if (read.score >= kMinScore && read.margin >= kMinMargin)
    read.letter = std::string(1, static_cast<char>('A' + order[0]));
  return read;
}

}  // namespace nesy::perception
