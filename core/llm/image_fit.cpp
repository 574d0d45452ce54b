#include "llm/image_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "platform/png_decoder.h"
#include "platform/png_encoder.h"

namespace nesy::llm {
namespace {

std::string bytes_text(std::size_t bytes) {
  return bytes >= (std::size_t{1} << 20) ? fmt::format("{:.1f} MB", static_cast<double>(bytes) / (1 << 20))
                                         : fmt::format("{} kB", (bytes + 1023) / 1024);
}

}  // namespace

FittedImage fit_image(const Image& image, const ImageLimits& limits) {
  FittedImage fitted;
  // PNG only, decoded by libpng: OpenCV's imgcodecs would link libcurl into every process
  // (platform/png_encoder.h). The camera's frames are PNG; another format is sent as it is.
  const platform::DecodedPng png = platform::decode_png(image.bytes);
  if (!png.error.empty() && image.bytes.size() <= limits.max_bytes) {
    // Not a PNG (a JPEG given to `nesyplan llm --image`, or not an image at all): within the
    // size limit it is the server's to judge, as it would be without this step.
    fitted.image = image;
    return fitted;
  }
  if (!png.error.empty()) {
    fitted.error =
        fmt::format("the image ({}, {}) is over the provider's {} and cannot be made smaller: {}", image.mime_type,
                    bytes_text(image.bytes.size()), bytes_text(limits.max_bytes), png.error);
    return fitted;
  }
  const int edge = std::max(png.width, png.height);
  if (edge <= limits.max_edge && image.bytes.size() <= limits.max_bytes) {
    fitted.image = image;
    return fitted;
  }
  const cv::Mat pixels(png.height, png.width, CV_8UC3, const_cast<std::uint8_t*>(png.rgb.data()));
  double scale = std::min(1.0, static_cast<double>(limits.max_edge) / edge);
  for (int tries = 0; tries < 12; ++tries, scale *= 0.7) {
    cv::Mat scaled = pixels;
    if (scale < 1.0) {
      const cv::Size size(std::max(1, static_cast<int>(std::lround(pixels.cols * scale))),
                          std::max(1, static_cast<int>(std::lround(pixels.rows * scale))));
      cv::resize(pixels, scaled, size, 0, 0, cv::INTER_AREA);
    }
    // Too many bytes at this size (noise does not compress): smaller still.
    std::string bytes =
        platform::encode_png(scaled.data, scaled.cols, scaled.rows, scaled.step[0], platform::PixelOrder::Rgb);
    if (bytes.empty() || bytes.size() > limits.max_bytes) continue;
    fitted.image = Image{"image/png", std::move(bytes)};
    fitted.note = fmt::format(
        "an image of {}x{} ({}) was sent as {}x{} ({}) to fit the provider's limit of {} "
        "pixels and {}",
        png.width, png.height, bytes_text(image.bytes.size()), scaled.cols, scaled.rows,
        bytes_text(fitted.image.bytes.size()), limits.max_edge, bytes_text(limits.max_bytes));
    return fitted;
  }
  fitted.error = fmt::format("the image ({}x{}) cannot be made smaller than {}", png.width, png.height,
                             bytes_text(limits.max_bytes));
  return fitted;
}

}  // namespace nesy::llm
