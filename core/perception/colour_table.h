#pragma once

// The colour words the built-in detector understands and the HSV ranges that define them
// (OpenCV's HSV: hue 0…179, saturation and value 0…255). One table, so the detector, the
// tests and docs/perception.md agree on what "blue" means.
//
// The table itself is in colour_table.cpp, next to the renderer colours it was fitted to.
//
// The ranges are wide on purpose: the renderer shades faces (side faces darker), jitters
// colours and blurs, and a real camera does worse. The value floors keep dark letters and
// shadows out; the saturation floors keep the grey table and the white blocks apart from
// the chromatic colours.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nesy::perception {

struct ColourRange {
  std::string name;  // the colour word, as world::Block::colour spells it
  int hue_min = 0;   // inclusive; hue_min > hue_max wraps through 0 (red)
  int hue_max = 179;
  int sat_min = 0;
  int sat_max = 255;
  int val_min = 0;
  int val_max = 255;
  [[nodiscard]] bool contains(int h, int s, int v) const;
};

// Every colour the detector knows, in a fixed order (index = class id − 1 in classify_colours).
[[nodiscard]] const std::vector<ColourRange>& colour_table();
// The entry for a colour word ("red"), or nullptr.
[[nodiscard]] const ColourRange* find_colour(std::string_view word);

// The BGR a block of that colour word shows lit straight on at table height (the centre of
// its range in colour_table(), the renderer's colour), or nullopt for a word not in the table.
// The detector unmixes thin, blurred side strips with it (colour_detector.cpp).
[[nodiscard]] std::optional<cv::Vec3d> reference_bgr(std::string_view word);

// The basket's colour: not a block colour word, so not in colour_table().
[[nodiscard]] const ColourRange& basket_colour();

// Per pixel of a BGR image: 1 + the index in colour_table() of the colour it falls in, or 0
// for none (CV_8UC1); the first matching entry wins. `shaded` admits white down to value
// 100 — a white block's side face — for pixels the caller knows are above the table.
[[nodiscard]] cv::Mat classify_colours(const cv::Mat& bgr, bool shaded = false);

}  // namespace nesy::perception
