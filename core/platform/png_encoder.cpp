#include "platform/png_encoder.h"

#include <png.h>

#include <vector>

namespace nesy::platform {

std::string encode_png(const unsigned char* pixels, int width, int height, std::size_t stride, PixelOrder order) {
  if (pixels == nullptr || width <= 0 || height <= 0) return {};
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = order == PixelOrder::Grey  ? PNG_FORMAT_GRAY
                 : order == PixelOrder::Bgr ? PNG_FORMAT_BGR
                                            : PNG_FORMAT_RGB;
  const auto row_stride = static_cast<png_int_32>(stride);
  png_alloc_size_t size = 0;
  // First the size, then the bytes (libpng's simplified API, 1.6.29 and later).
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels, row_stride, nullptr)) return {};
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, pixels, row_stride, nullptr)) {
    png_image_free(&image);
    return {};
  }
  out.resize(size);
  return out;
}

}  // namespace nesy::platform
