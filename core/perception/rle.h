#pragma once

// COCO run-length masks (pycocotools' format), decoded into the frame-sized CV_8UC1 masks
// of Detection. Servers send them because a 1280×720 mask is ~1 MB raw and a few hundred
// bytes as runs. The input is untrusted (it comes off the network): every inconsistency is
// a std::runtime_error saying what was wrong, never a crash or a huge allocation.
//
// The format: runs alternate background, foreground, background, … starting with
// background (a mask that starts inside has a first run of 0), over the pixels in
// column-major order (down the first column, then the second, …), and sum to h × w.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string_view>
#include <vector>

namespace nesy::perception {

// Uncompressed counts → a h × w CV_8UC1 mask, 255 inside. Throws when a count is negative,
// the counts do not sum to exactly h × w, or h × w is not positive.
[[nodiscard]] cv::Mat decode_rle(int height, int width, const std::vector<std::int64_t>& counts);

// pycocotools' compressed counts string (what `mask.encode` returns, LEB128-like, 5 bits per
// character from '0', runs after the second as differences to the run two before) →
// uncompressed counts. Throws on a character outside the alphabet, a truncated run, a
// negative run, a run longer than `max_pixels` (h × w) or more than h × w + 1 runs — the
// bounds also keep the running differences from overflowing.
[[nodiscard]] std::vector<std::int64_t> decompress_rle_counts(std::string_view text, std::int64_t max_pixels);

}  // namespace nesy::perception
