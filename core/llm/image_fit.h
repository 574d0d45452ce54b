#pragma once

// An image made to fit a provider's limits before it is sent (docs/llm.md "Images"): the
// longer side at most `max_edge` pixels (512 for detail "low", the size the model sees
// then anyway), the encoded file at most `max_bytes`. An image already within both is
// sent as it is; a larger PNG is scaled down (area averaging) and re-encoded, smaller
// still while its bytes are over the limit. The image is untrusted bytes: one that is not
// a PNG (or does not decode) is sent as it is when it is small enough (the server judges
// it), else an error.

#include <cstddef>
#include <string>

#include "llm/chat.h"

namespace nesy::llm {

struct ImageLimits {
  int max_edge = 2048;
  std::size_t max_bytes = std::size_t{20} << 20;
};

struct FittedImage {
  Image image;
  std::string note;   // what was done, "" when the image was sent as it is
  std::string error;  // why it cannot be sent, "" when it can
};

[[nodiscard]] FittedImage fit_image(const Image& image, const ImageLimits& limits);

}  // namespace nesy::llm
