#include "platform/png_encoder.h"

#include <png.h>

namespace nesy::platform {

std::string encode_png(const unsigned char* pixels, int width, int height, std::size_t stride, PixelOrder order) {
  const std::size_t channels = order == PixelOrder::Grey ? 1 : 3;
  if (pixels == nullptr || width <= 0 || height <= 0 || stride < static_cast<std::size_t>(width) * channels) return {};
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = order == PixelOrder::Grey  ? PNG_FORMAT_GRAY
                 : order == PixelOrder::Bgr ? PNG_FORMAT_BGR
                                            : PNG_FORMAT_RGB;
  // Camera frames are noisy and barely compress: libpng's default effort costs ~10× the
  // time for a few per cent. FAST keeps a 1280×720 frame around 10 ms.
  image.flags = PNG_IMAGE_FLAG_FAST;
  // The simplified API: no setjmp, errors in image.message. Size first, then the bytes; the
  // row stride is in components, which for 8-bit samples are bytes.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels, static_cast<png_int_32>(stride), nullptr))
    return {};
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, pixels, static_cast<png_int_32>(stride), nullptr))
    return {};
  out.resize(size);
  return out;
}

}  // namespace nesy::platform
