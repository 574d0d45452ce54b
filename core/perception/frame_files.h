#pragma once

// Reading the image files frame sources are made of: colour images (PNG, JPEG), depth
// images as RealSense tools save them (16-bit PNG, one unit = depth_scale metres, 1 mm by
// default, 0 = no reading), and numbered sequences of them in a directory. Every failure is
// a one-line std::runtime_error naming the file.

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace nesy::perception {

// RealSense's default depth unit: 1 mm.
inline constexpr double kMillimetreDepthScale = 0.001;

// CV_8UC3 BGR. Throws for a missing file or one no codec reads.
[[nodiscard]] cv::Mat read_colour_image(const std::filesystem::path& file);

// CV_32FC1 metres (0 stays 0). Throws for a missing or unreadable file, more than one
// channel, or another depth than 16-bit — an 8-bit "depth" is a visualisation, not a
// measurement.
[[nodiscard]] cv::Mat read_depth_image(const std::filesystem::path& file, double depth_scale = kMillimetreDepthScale);

// 16-bit depth units → metres, as read_depth_image does it (exposed for video depth too).
[[nodiscard]] cv::Mat depth_units_to_metres(const cv::Mat& depth16, double depth_scale);

// The last run of digits in a file's stem, or -1 when it has none ("frame_0012" → 12).
[[nodiscard]] long long file_number(const std::filesystem::path& file);

// The regular files in `directory` whose extension (lower-cased) is one of `extensions`,
// ordered by file_number (so 2 before 10), then by name. Throws when `directory` is not
// a readable directory.
[[nodiscard]] std::vector<std::filesystem::path> numbered_files(const std::filesystem::path& directory,
                                                                const std::vector<std::string>& extensions);

}  // namespace nesy::perception
