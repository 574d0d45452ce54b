#pragma once

// PNG decoding with libpng alone, for the same reason as platform/png_encoder.h: OpenCV's
// imgcodecs would bring GDAL, libcurl and GnuTLS into every process that links it.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace nesy::platform {

struct DecodedPng {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 8-bit RGB, rows packed (width * 3 bytes)
  std::string error;              // "" when decoded
};

// Any PNG libpng reads (palette, grey, 16-bit, alpha composited on black) as 8-bit RGB.
// Refuses images over `max_pixels` before allocating them (a small file can claim a huge size).
[[nodiscard]] DecodedPng decode_png(std::string_view bytes, std::uint64_t max_pixels = 100'000'000);

}  // namespace nesy::platform
