#include "image_shape.h"

#include <string>

namespace dermis::image {

bool hasConsistentPixels(const Image& image) {
  return image.pixels.size() == size_t(image.width) * image.height * image.channels;
}

Status checkImageShape(const Image& image, MessageId id, std::string_view context) {
  const std::string where(context);
  const std::string extents = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (image.width == 0 || image.height == 0)
    return makeError(ErrorCode::InvalidArgument, id,
                     where + ": image is " + extents + ", width and height must be > 0");
  if (image.width > kMaxImageExtent || image.height > kMaxImageExtent)
    return makeError(
        ErrorCode::InvalidArgument, id,
        where + ": image is " + extents + ", above the limit of " + std::to_string(kMaxImageExtent));
  if (!hasConsistentPixels(image))
    return makeError(ErrorCode::InvalidArgument, id,
                     where + ": pixel buffer holds " + std::to_string(image.pixels.size()) + " floats, " +
                         extents + "x" + std::to_string(image.channels) + " needs " +
                         std::to_string(size_t(image.width) * image.height * image.channels));
  return okStatus();
}

}  // namespace dermis::image
