#include "llm/image_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace nesy::llm {
namespace {

std::string bytes_text(std::size_t bytes) {
  return bytes >= (std::size_t{1} << 20) ? fmt::format("{:.1f} MB", static_cast<double>(bytes) / (1 << 20))
                                         : fmt::format("{} kB", (bytes + 1023) / 1024);
}

bool encode(const cv::Mat& pixels, bool jpeg, int quality, std::string& out) {
  std::vector<uchar> bytes;
  const std::vector<int> params =
      jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, quality} : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 6};
  try {
    if (!cv::imencode(jpeg ? ".jpg" : ".png", pixels, bytes, params)) return false;
  } catch (const cv::Exception&) {
    return false;
  }
  out.assign(bytes.begin(), bytes.end());
  return true;
}

}  // namespace

FittedImage fit_image(const Image& image, const ImageLimits& limits) {
  FittedImage fitted;
  cv::Mat pixels;
  try {
    const cv::Mat raw(1, static_cast<int>(image.bytes.size()), CV_8UC1,
                      const_cast<char*>(image.bytes.data()));  // read only: imdecode copies
    pixels = cv::imdecode(raw, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    pixels.release();
  }
  if (pixels.empty() && image.bytes.size() <= limits.max_bytes) {
    // Not a format this build decodes (or not an image at all): within the size limit it is
    // the server's to judge, as it would be without this step.
    fitted.image = image;
    return fitted;
  }
  if (pixels.empty()) {
    fitted.error = fmt::format("the image ({}, {}) cannot be decoded", image.mime_type, bytes_text(image.bytes.size()));
    return fitted;
  }
  const int edge = std::max(pixels.cols, pixels.rows);
  if (edge <= limits.max_edge && image.bytes.size() <= limits.max_bytes) {
    fitted.image = image;
    return fitted;
  }
  double scale = std::min(1.0, static_cast<double>(limits.max_edge) / edge);
  for (int tries = 0; tries < 8; ++tries, scale *= 0.7) {
    cv::Mat scaled = pixels;
    if (scale < 1.0) {
      const cv::Size size(std::max(1, static_cast<int>(std::lround(pixels.cols * scale))),
                          std::max(1, static_cast<int>(std::lround(pixels.rows * scale))));
      cv::resize(pixels, scaled, size, 0, 0, cv::INTER_AREA);
    }
    std::string bytes;
    std::string mime = "image/png";
    if (!encode(scaled, false, 0, bytes) || bytes.size() > limits.max_bytes) {
      mime = "image/jpeg";
      if (!encode(scaled, true, 85, bytes) || bytes.size() > limits.max_bytes) continue;
    }
    fitted.image = Image{mime, std::move(bytes)};
    fitted.note = fmt::format(
        "an image of {}x{} ({}) was sent as {}x{} {} ({}) to fit the provider's limit of {} "
        "pixels and {}",
        pixels.cols, pixels.rows, bytes_text(image.bytes.size()), scaled.cols, scaled.rows,
        mime == "image/png" ? "PNG" : "JPEG", bytes_text(fitted.image.bytes.size()), limits.max_edge,
        bytes_text(limits.max_bytes));
    return fitted;
  }
  fitted.error = fmt::format("the image ({}x{}) cannot be made smaller than {}", pixels.cols, pixels.rows,
                             bytes_text(limits.max_bytes));
  return fitted;
}

}  // namespace nesy::llm
