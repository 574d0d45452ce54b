#include "platform/png_decoder.h"

#include <png.h>

namespace nesy::platform {

DecodedPng decode_png(std::string_view bytes, std::uint64_t max_pixels) {
  DecodedPng out;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    out.error = std::string("not a PNG: ") + image.message;
    return out;
  }
  if (static_cast<std::uint64_t>(image.width) * image.height > max_pixels) {
    png_image_free(&image);
    out.error = "the PNG claims " + std::to_string(image.width) + "x" + std::to_string(image.height) + " pixels";
    return out;
  }
  image.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    out.error = std::string("a damaged PNG: ") + image.message;
    out.rgb.clear();
    png_image_free(&image);
  }
  return out;
}

}  // namespace nesy::platform
