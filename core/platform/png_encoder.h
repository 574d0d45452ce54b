#pragma once

// PNG encoding with libpng alone. OpenCV's imgcodecs would do it too, but on Debian it
// brings GDAL and with it libcurl and GnuTLS into every process that links it (~20 ms at
// start and a network stack in a CLI that needs none; tst_planner_cli guards that).

#include <cstddef>
#include <string>

namespace nesy::platform {

enum class PixelOrder { Bgr, Rgb, Grey };

// 8-bit pixels, rows `stride` bytes apart. The PNG file's bytes, or "" when libpng fails.
[[nodiscard]] std::string encode_png(const unsigned char* pixels, int width, int height, std::size_t stride,
                                     PixelOrder order);

}  // namespace nesy::platform
