#pragma once

// Reads the letter printed on a block's top face: the dark strokes inside the face,
// normalised (cropped to their bounding box, padded square, 32×32) and compared by
// normalised cross-correlation with A…Z rendered the same way in OpenCV's Hershey fonts —
// the fonts cv::putText draws, so the simulated renderer's letters and a printed label in
// a similar sans-serif both match. Unsure (low best score, or a runner-up too close) reads
// as "": a wrong letter would name the wrong block in the PDDL problem.

#include <opencv2/core.hpp>
#include <string>

namespace nesy::perception {

struct GlyphRead {
  bool has_glyph = false;  // dark strokes were found on the face
  std::string letter;      // "X"; "" for no glyph or unsure
  double score = 0;        // best correlation, −1…1
  double margin = 0;       // best − runner-up (another letter)
};

// `bgr` the frame's colour image, `face` its top-face mask (CV_8UC1, frame-sized).
[[nodiscard]] GlyphRead read_glyph(const cv::Mat& bgr, const cv::Mat& face);

}  // namespace nesy::perception
