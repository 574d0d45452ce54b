#include "perception/frame_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <system_error>

namespace nesy::perception {
namespace {

namespace fs = std::filesystem;

void require_file(const fs::path& file, const char* what) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw std::runtime_error(
        fmt::format("{} {}: {}", what, file.string(), fs::exists(file, ec) ? "not a file" : "no such file"));
}

// imread returns an empty Mat for most bad files, but throws for some corrupt ones.
cv::Mat read(const fs::path& file, int flags) {
  try {
    return cv::imread(file.string(), flags);
  } catch (const cv::Exception&) {
    return {};
  }
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

cv::Mat read_colour_image(const fs::path& file) {
  require_file(file, "colour image");
  cv::Mat image = read(file, cv::IMREAD_COLOR);  // grey and 16-bit files become 8-bit BGR
  if (image.empty()) throw std::runtime_error(fmt::format("colour image {}: not a readable image", file.string()));
  return image;
}

cv::Mat read_depth_image(const fs::path& file, double depth_scale) {
  require_file(file, "depth image");
  const cv::Mat raw = read(file, cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw std::runtime_error(fmt::format("depth image {}: not a readable image", file.string()));
  if (raw.channels() != 1)
    throw std::runtime_error(
        fmt::format("depth image {}: {} channels; expected one 16-bit channel", file.string(), raw.channels()));
  if (raw.depth() != CV_16U)
    throw std::runtime_error(fmt::format("depth image {}: {}; expected 16-bit depth units (millimetres)", file.string(),
                                         raw.depth() == CV_8U ? "8-bit" : "not 16-bit"));
  return depth_units_to_metres(raw, depth_scale);
}

cv::Mat depth_units_to_metres(const cv::Mat& depth16, double depth_scale) {
  CV_Assert(depth16.type() == CV_16UC1);
  cv::Mat metres(depth16.size(), CV_32FC1);
  // By hand, in double, so the value of a unit does not depend on OpenCV's SIMD path.
  for (int r = 0; r < depth16.rows; ++r) {
    const auto* in = depth16.ptr<std::uint16_t>(r);
    auto* out = metres.ptr<float>(r);
    for (int c = 0; c < depth16.cols; ++c) out[c] = static_cast<float>(in[c] * depth_scale);
  }
  return metres;
}

long long file_number(const fs::path& file) {
  const std::string stem = file.stem().string();
  auto end = stem.find_last_of("0123456789");
  if (end == std::string::npos) return -1;
  auto begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  const std::string digits = stem.substr(begin, std::min<std::size_t>(end + 1 - begin, 18));  // fits long long
  return std::stoll(digits);
}

std::vector<fs::path> numbered_files(const fs::path& directory, const std::vector<std::string>& extensions) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec))
    throw std::runtime_error(fmt::format("image directory {}: {}", directory.string(),
                                         fs::exists(directory, ec) ? "not a directory" : "no such directory"));
  std::vector<fs::path> files;
  fs::directory_iterator it(directory, ec);
  if (ec) throw std::runtime_error(fmt::format("image directory {}: {}", directory.string(), ec.message()));
  for (const fs::directory_entry& entry : it) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string ext = lower(entry.path().extension().string());
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    const long long na = file_number(a), nb = file_number(b);
    return na != nb ? na < nb : a.filename() < b.filename();
  });
  return files;
}

}  // namespace nesy::perception
