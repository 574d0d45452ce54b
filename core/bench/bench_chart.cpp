// summary_chart (bench_report.h): two 0–100 % stacked bars, drawn with OpenCV so the
// headless core can write the PNG without Qt.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "bench/bench_report.h"
#include "bench/bench_tally.h"

namespace nesy::pipeline {

namespace {

constexpr int kWidth = 900, kHeight = 500;
constexpr int kLeft = 60, kRight = 40;  // margins; the bars span the rest
constexpr int kBarHeight = 64;
constexpr int kBar1Top = 150, kBar2Top = 276;
constexpr int kAxisY = 360;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kTitleFont = cv::FONT_HERSHEY_DUPLEX;

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrey(110, 110, 110);
const cv::Scalar kWhite(255, 255, 255);

// Okabe & Ito's palette (distinct under the common colour-vision deficiencies), BGR.
const std::array<cv::Vec3b, 5> kColours = {{
    {115, 158, 0},    // success: bluish green
    {0, 159, 230},    // syntax: orange
    {167, 121, 204},  // semantic: reddish purple
    {178, 114, 0},    // program: blue
    {150, 150, 150},  // other: grey
}};

cv::Scalar scalar(const cv::Vec3b& c) {
  return {double(c[0]), double(c[1]), double(c[2])};
}

// Black or white text, whichever contrasts more with the segment (WCAG relative luminance).
cv::Scalar text_on(const cv::Vec3b& bgr) {
  const auto linear = [](double v) {
    v /= 255;
    return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double l = 0.2126 * linear(bgr[2]) + 0.7152 * linear(bgr[1]) + 0.0722 * linear(bgr[0]);
  return (l + 0.05) / 0.05 >= 1.05 / (l + 0.05) ? cv::Scalar(25, 25, 25) : kWhite;
}

cv::Size text_size(const std::string& text, int font, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, font, scale, thickness, &baseline);
}

void put(cv::Mat& img, const std::string& text, cv::Point origin, int font, double scale, const cv::Scalar& colour,
         int thickness = 1) {
  cv::putText(img, text, origin, font, scale, colour, thickness, cv::LINE_AA);
}

// The largest scale ≤ preferred at which `text` fits `width`, not below minimum; past that
// the text is cut with "..." (a long replay:FILE path must not run off the image).
std::pair<std::string, double> fit(std::string text, int width, int font, double preferred, double minimum,
                                   int thickness) {
  double scale = preferred;
  while (scale > minimum && text_size(text, font, scale, thickness).width > width) scale -= 0.05;
  scale = std::max(scale, minimum);
  while (text.size() > 4 && text_size(text, font, scale, thickness).width > width) {
    text = text.substr(0, text.size() - 4) + "...";
  }
  return {text, scale};
}

// Share above the middle row, count below, so the middle row stays one colour per segment.
// A narrow segment gets a smaller share, or only its count, or nothing.
void draw_segment_text(cv::Mat& img, const cv::Rect& segment, int count, int runs, const cv::Scalar& ink) {
  const int mid = segment.y + segment.height / 2;
  const std::string counted = fmt::format("({})", count);
  const cv::Size c = text_size(counted, kFont, 0.48, 1);
  if (c.width + 6 > segment.width) return;
  put(img, counted, {segment.x + (segment.width - c.width) / 2, mid + 8 + c.height}, kFont, 0.48, ink);
  const std::string share = fmt::format("{:.1f} %", 100.0 * count / runs);
  for (const auto& [scale, pad] : {std::pair{0.55, 12}, std::pair{0.42, 6}}) {
    const cv::Size s = text_size(share, kFont, scale, 1);
    if (s.width + pad > segment.width) continue;
    put(img, share, {segment.x + (segment.width - s.width) / 2, mid - 8}, kFont, scale, ink);
    return;
  }
}

void draw_bar(cv::Mat& img, const cv::Rect& bar, const Tally& t, const std::string& label) {
  put(img, label, {bar.x, bar.y - 12}, kFont, 0.62, kInk);
  const std::string solved = fmt::format("{} of {} solved", t.counts[kSuccess], t.runs);
  const cv::Size solved_size = text_size(solved, kFont, 0.5, 1);
  put(img, solved, {bar.x + bar.width - solved_size.width, bar.y - 12}, kFont, 0.5, kGrey);
  if (t.runs == 0) {
    cv::rectangle(img, bar, kGrey, 1);
    const cv::Size s = text_size("no runs", kFont, 0.55, 1);
    put(img, "no runs", {bar.x + (bar.width - s.width) / 2, bar.y + (bar.height + s.height) / 2}, kFont, 0.55, kGrey);
    return;
  }
  int cumulative = 0;
  int x0 = bar.x;
  bool first = true;
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    if (t.counts[c] == 0) continue;
    cumulative += t.counts[c];
    // Edges from the cumulative count, rounded once: the segments tile the bar exactly.
    const int x1 = bar.x + (2 * cumulative * bar.width + t.runs) / (2 * t.runs);
    const cv::Rect segment(x0, bar.y, x1 - x0, bar.height);
    cv::rectangle(img, segment, scalar(kColours[c]), cv::FILLED);
    if (!first) cv::line(img, {x0, bar.y}, {x0, bar.y + bar.height - 1}, kWhite, 1);  // a hairline between segments
    first = false;
    draw_segment_text(img, segment, t.counts[c], t.runs, text_on(kColours[c]));
    x0 = x1;
  }
}

void draw_axis(cv::Mat& img, const cv::Rect& top, int right) {
  cv::line(img, {top.x, kAxisY}, {right, kAxisY}, kGrey, 1);
  for (int pct = 0; pct <= 100; pct += 25) {
    const int x = top.x + (right - top.x) * pct / 100;
    cv::line(img, {x, kAxisY}, {x, kAxisY + 6}, kGrey, 1);
    const std::string label = fmt::format("{} %", pct);
    const cv::Size s = text_size(label, kFont, 0.48, 1);
    put(img, label, {x - s.width / 2, kAxisY + 12 + s.height}, kFont, 0.48, kGrey);
  }
  const std::string caption = "share of problems";
  const cv::Size s = text_size(caption, kFont, 0.48, 1);
  put(img, caption, {top.x + (right - top.x - s.width) / 2, kAxisY + 50}, kFont, 0.48, kGrey);
}

void draw_legend(cv::Mat& img, bool other) {
  constexpr int kSwatch = 14, kGap = 8;
  std::vector<std::size_t> entries = {0, 1, 2, 3};
  if (other) entries.push_back(kOther);
  // One centred row; with "other" too it is set a little tighter to stay within the margins.
  for (const auto& [scale, spacing] : {std::pair{0.5, 30}, std::pair{0.46, 22}, std::pair{0.42, 16}}) {
    int width = -spacing;
    for (const std::size_t c : entries) {
      width += spacing + kSwatch + kGap + text_size(std::string(kColumnTitles[c]), kFont, scale, 1).width;
    }
    if (width > kWidth - kLeft - kRight && scale > 0.42) continue;
    int x = (kWidth - width) / 2;
    const int y = 458;
    for (const std::size_t c : entries) {
      const std::string title(kColumnTitles[c]);
      cv::rectangle(img, cv::Rect(x, y - kSwatch + 2, kSwatch, kSwatch), scalar(kColours[c]), cv::FILLED);
      put(img, title, {x + kSwatch + kGap, y}, kFont, scale, kInk);
      x += kSwatch + kGap + text_size(title, kFont, scale, 1).width + spacing;
    }
    return;
  }
}

}  // namespace

BenchChartLayout bench_chart_layout() {
  const int w = kWidth - kLeft - kRight;
  return {{kWidth, kHeight}, {kLeft, kBar1Top, w, kBarHeight}, {kLeft, kBar2Top, w, kBarHeight}};
}

cv::Vec3b bench_chart_colour(const std::string& column) {
  return kColours[column_index(column)];
}

cv::Mat summary_chart(const ReplanBenchResult& r) {
  const BenchChartLayout layout = bench_chart_layout();
  cv::Mat img(layout.size, CV_8UC3, kWhite);
  const Tally without = tally(r.without_replanning, r.seconds_without);
  const Tally with = tally(r.with_replanning, r.seconds_with);
  const int right = layout.bar_without.x + layout.bar_without.width;

  // The "simulated LLM" badge first: the title gets the width that is left.
  int title_width = right - kLeft;
  if (r.simulated) {
    const std::string badge = "simulated LLM";
    const cv::Size s = text_size(badge, kFont, 0.5, 1);
    const cv::Rect box(right - s.width - 20, 28, s.width + 20, s.height + 16);
    cv::rectangle(img, box, cv::Scalar(232, 244, 253), cv::FILLED);
    cv::rectangle(img, box, cv::Scalar(0, 120, 200), 1);
    put(img, badge, {box.x + 10, box.y + 8 + s.height}, kFont, 0.5, cv::Scalar(0, 80, 150));
    title_width = box.x - kLeft - 20;
  }
  std::string title = fmt::format("{} problems, seed {}", r.problems, r.seed);
  if (!r.domain.empty()) title = domain_title(r.domain) + ": " + title;
  title[0] = char(std::toupper(static_cast<unsigned char>(title[0])));
  const auto [title_text, title_scale] = fit(title, title_width, kTitleFont, 0.85, 0.5, 1);
  put(img, title_text, {kLeft, 52}, kTitleFont, title_scale, kInk);
  // The LLM last: a long replay:FILE path is what gets cut.
  std::string subtitle = fmt::format("Table 1 outcome of each problem, up to {} replans", r.max_replans);
  if (!r.llm.empty()) subtitle += "; LLM " + r.llm;
  const auto [sub_text, sub_scale] = fit(subtitle, right - kLeft, kFont, 0.5, 0.45, 1);
  put(img, sub_text, {kLeft, 82}, kFont, sub_scale, kGrey);

  draw_bar(img, layout.bar_without, without, "Without replanning");
  draw_bar(img, layout.bar_with, with, fmt::format("With replanning (up to {})", r.max_replans));
  draw_axis(img, layout.bar_without, right);
  draw_legend(img, without.counts[kOther] + with.counts[kOther] > 0);
  return img;
}

}  // namespace nesy::pipeline
