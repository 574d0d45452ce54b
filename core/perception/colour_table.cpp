#include "perception/colour_table.h"

#include <opencv2/imgproc.hpp>

namespace nesy::perception {

bool ColourRange::contains(int h, int s, int v) const {
  const bool hue_in = hue_min <= hue_max ? (h >= hue_min && h <= hue_max) : (h >= hue_min || h <= hue_max);
  return hue_in && s >= sat_min && s <= sat_max && v >= val_min && v <= val_max;
}

const std::vector<ColourRange>& colour_table() {
  // Fitted to the simulated camera's table (sim_camera.cpp, kColourTable), whose hues in
  // OpenCV units are red 0, brown 12, orange 15, yellow 28, green 65, cyan 92, blue 109,
  // purple 142, pink 166, white unsaturated. Hue bands split halfway between neighbours, so
  // ±5 units of jitter still land right. Saturation does not change when a face is shaded
  // darker (all channels scale together), so it is what tells neighbours of one hue apart:
  // red 206 / pink 114, orange 222 / brown 177 / the basket 107. Value floors of 40 admit
  // side faces shaded to 0.55 of their colour and keep the dark letters, the markings and
  // shadows out; white needs value ≥ 165, above the grey table (V 134, S 27), so its
  // shaded sides (V ≈ 125…145) only count where depth puts them above the table
  // (classify_colours' `shaded`).
  //                                     name     hue       sat       val
  static const std::vector<ColourRange> table = {
      {"red", 170, 5, 130, 255, 40, 255},       //
      {"brown", 6, 19, 140, 199, 40, 255},      //
      {"orange", 6, 20, 200, 255, 40, 255},     //
      {"yellow", 21, 34, 110, 255, 40, 255},    //
      {"green", 35, 79, 80, 255, 40, 255},      //
      {"cyan", 80, 100, 100, 255, 40, 255},     //
      {"blue", 101, 128, 100, 255, 40, 255},    //
      {"purple", 129, 155, 130, 255, 40, 255},  //
      {"pink", 150, 179, 60, 129, 40, 255},     //
      {"white", 0, 179, 0, 45, 165, 255},       //
  };
  return table;
}

const ColourRange& basket_colour() {
  // The basket's greyish brown (sim_camera's kBasketColour, BGR 70 80 92: hue 14, saturation
  // 61, value 92; inner walls shaded to 0.55, the floor 0.8): more saturated than the table
  // (27), far less than a brown block (177), darker than the table and any lit top face.
  static const ColourRange basket{"basket", 6, 24, 40, 120, 30, 128};
  return basket;
}

std::optional<cv::Vec3d> reference_bgr(std::string_view word) {
  // sim_camera.cpp's kColourTable (docs/perception.md "Block colours"), B, G, R.
  static const std::vector<std::pair<std::string_view, cv::Vec3d>> references = {
      {"red", {40, 40, 210}},     {"green", {60, 170, 40}},   {"blue", {200, 90, 30}},    {"yellow", {40, 210, 225}},
      {"orange", {30, 130, 235}}, {"purple", {160, 50, 130}}, {"white", {225, 225, 225}}, {"pink", {180, 130, 235}},
      {"cyan", {210, 200, 40}},   {"brown", {40, 75, 130}},
  };
  for (const auto& [name, bgr] : references) {
    if (name == word) return bgr;
  }
  return std::nullopt;
}

const ColourRange* find_colour(std::string_view word) {
  for (const ColourRange& c : colour_table()) {
    if (c.name == word) return &c;
  }
  return nullptr;
}

cv::Mat classify_colours(const cv::Mat& bgr, bool shaded) {
  ColourRange white_side = *find_colour("white");
  white_side.val_min = 100;
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat out(bgr.size(), CV_8UC1, cv::Scalar(0));
  const std::vector<ColourRange>& table = colour_table();
  for (int r = 0; r < hsv.rows; ++r) {
    const cv::Vec3b* in = hsv.ptr<cv::Vec3b>(r);
    std::uint8_t* o = out.ptr<std::uint8_t>(r);
    for (int c = 0; c < hsv.cols; ++c) {
      for (std::size_t k = 0; k < table.size(); ++k) {
        const ColourRange& range = shaded && table[k].name == "white" ? white_side : table[k];
        if (range.contains(in[c][0], in[c][1], in[c][2])) {
          o[c] = static_cast<std::uint8_t>(k + 1);
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace nesy::perception
