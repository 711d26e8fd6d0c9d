// toRGBA8 and flipVertically.
#include <algorithm>

#include "dermis/image.h"
#include "image_shape.h"
#include "unorm8.h"

namespace dermis::image {

std::vector<uint8_t> toRGBA8(const Image& image) {
  if (!hasConsistentPixels(image) || image.channels == 0) return {};
  const size_t texels = size_t(image.width) * image.height;
  std::vector<uint8_t> rgba(texels * 4);
  for (size_t t = 0; t < texels; ++t) {
    const float* src = &image.pixels[t * image.channels];
    uint8_t* dst = &rgba[t * 4];
    if (image.channels == 1) {
      dst[0] = dst[1] = dst[2] = toUnorm8(src[0]);
      dst[3] = 255;
      continue;
    }
    for (uint32_t c = 0; c < 3; ++c) dst[c] = c < image.channels ? toUnorm8(src[c]) : 0;
    dst[3] = image.channels >= 4 ? toUnorm8(src[3]) : 255;
  }
  return rgba;
}

void flipVertically(Image& image) {
  if (!hasConsistentPixels(image) || image.height < 2) return;
  const size_t rowFloats = size_t(image.width) * image.channels;
  for (uint32_t top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(image.pixels.begin() + std::ptrdiff_t(top * rowFloats),
                     image.pixels.begin() + std::ptrdiff_t((top + 1) * rowFloats),
                     image.pixels.begin() + std::ptrdiff_t(bottom * rowFloats));
}

}  // namespace dermis::image
