#pragma once

// The built-in detector (README "Layout" core/perception): colour and shape with OpenCV, no
// learned model. It knows blocks (5 cm cubes in the colours of colour_table.h, white ones
// carrying a letter) and the basket, and answers queries in that vocabulary
// (detector_query.h); anything else detects nothing.
//
// How it sees (the colour table and its fit to the renderer: colour_table.cpp):
//  - colour: every pixel classified by the HSV table (after a 3×3 median against sensor
//    noise); with depth, also by height above the table, so a top face is one colour at one
//    block level (k × block size, ± 6 mm);
//  - top faces: connected regions (opened, closed, holes filled so a letter stays inside)
//    of the expected area — the block size projected at the region's measured depth, or
//    without depth at the depths a face of 1…max_levels blocks could have — square
//    (minAreaRect sides within 30 %) and filling their rectangle;
//  - blocks under others: their top face is hidden, but the camera sees the side of a
//    tower that faces the image centre; with depth, each pixel of level j's thin side strip
//    is unmixed into a candidate colour at side shade, the table and the neighbouring
//    blocks, and the best-fitting candidate wins only by a clear margin (else no colour).
//    Such a detection has a lower score, the visible side as its mask and no letter (a
//    letter is only printed on top);
//  - the letter: glyph_reader.h on the face;
//  - the basket: its colour, an outline of its size, and with depth its rim height.

#include <string>
#include <vector>

#include "perception/detection.h"
#include "world/cell.h"
#include "world/world.h"

namespace nesy::perception {

struct ColourDetectorOptions {
  double table_height = 0.765;  // world z of the table surface (world::Cell::table_height)
  double block_size = world::kBlockSize;
  world::Vec3 basket_size{0.16, 0.16, 0.08};
  int max_levels = 8;  // the tallest tower it looks for
  static ColourDetectorOptions for_cell(const world::Cell& cell);
};

class ColourDetector : public Detector {
 public:
  explicit ColourDetector(ColourDetectorOptions options = {});

  std::vector<Detection> detect(const Frame& frame, const std::string& query) override;
  [[nodiscard]] std::string name() const override { return "colour"; }

  // Everything it sees, with its own labels ("blue block", "block X", "block" for a block
  // whose colour it could not read, "basket"): blocks by level from the top, then the basket.
  // Throws like detect().
  [[nodiscard]] std::vector<Detection> detect_all(const Frame& frame) const;

  [[nodiscard]] const ColourDetectorOptions& options() const { return options_; }

 private:
  ColourDetectorOptions options_;
};

}  // namespace nesy::perception
