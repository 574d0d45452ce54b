#include "perception/rle.h"

#include <fmt/format.h>

#include <stdexcept>

namespace nesy::perception {

cv::Mat decode_rle(int height, int width, const std::vector<std::int64_t>& counts) {
  if (height <= 0 || width <= 0) throw std::runtime_error(fmt::format("RLE size {}x{} is empty", height, width));
  const std::int64_t total = std::int64_t{height} * width;
  // Checked before writing anything: a huge run must not walk off the mask.
  std::int64_t sum = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] < 0) throw std::runtime_error(fmt::format("RLE count {} is negative ({})", i, counts[i]));
    if (counts[i] > total - sum)
      throw std::runtime_error(fmt::format("RLE counts exceed h*w = {} at count {} ({})", total, i, counts[i]));
    sum += counts[i];
  }
  if (sum != total) throw std::runtime_error(fmt::format("RLE counts sum to {}, not h*w = {}", sum, total));

  // Filled transposed (w rows of h), so column-major runs are contiguous, then turned round.
  cv::Mat transposed(width, height, CV_8UC1, cv::Scalar(0));
  std::uint8_t* pixels = transposed.ptr<std::uint8_t>();  // continuous: freshly allocated
  std::int64_t at = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (i % 2 == 1) std::fill(pixels + at, pixels + at + counts[i], std::uint8_t{255});
    at += counts[i];
  }
  cv::Mat mask;
  cv::transpose(transposed, mask);
  return mask;
}

std::vector<std::int64_t> decompress_rle_counts(std::string_view text, std::int64_t max_pixels) {
  std::vector<std::int64_t> counts;
  std::size_t p = 0;
  while (p < text.size()) {
    if (static_cast<std::int64_t>(counts.size()) > max_pixels)
      throw std::runtime_error(fmt::format("compressed RLE has more than h*w + 1 = {} runs", max_pixels + 1));
    std::int64_t x = 0;
    int shift = 0;
    bool more = true;
    while (more) {
      if (p >= text.size()) throw std::runtime_error("compressed RLE ends inside a run");
      const int c = static_cast<unsigned char>(text[p]) - 48;
      if (c < 0 || c > 63)
        throw std::runtime_error(fmt::format("compressed RLE has an invalid character at offset {}", p));
      // 5 bits a character; 12 characters already exceed any real mask's pixel count.
      if (shift > 55) throw std::runtime_error(fmt::format("compressed RLE run {} overflows", counts.size()));
      x |= static_cast<std::int64_t>(c & 0x1f) << shift;
      more = (c & 0x20) != 0;
      shift += 5;
      ++p;
      if (!more && (c & 0x10) != 0) x |= static_cast<std::int64_t>(~std::uint64_t{0} << shift);  // sign-extend
    }
    if (counts.size() > 2) x += counts[counts.size() - 2];
    if (x < 0) throw std::runtime_error(fmt::format("compressed RLE run {} is negative ({})", counts.size(), x));
    if (x > max_pixels)
      throw std::runtime_error(
          fmt::format("compressed RLE run {} ({}) exceeds h*w = {}", counts.size(), x, max_pixels));
    counts.push_back(x);
  }
  return counts;
}

}  // namespace nesy::perception
