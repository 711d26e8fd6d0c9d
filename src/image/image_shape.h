// Validation of an Image handed to the library by a caller, before any code indexes its pixels.
#pragma once

#include <string_view>

#include "dermis/image.h"

namespace dermis::image {

// An error with `id` when the extents are zero or above kMaxImageExtent, or the pixel buffer does not hold
// width * height * channels floats. `context` starts the message (e.g. "compressBC5"). Channel counts are
// each caller's own business.
Status checkImageShape(const Image& image, MessageId id, std::string_view context);

// True when the pixel buffer matches the extents and channel count (for the functions without an error
// channel).
bool hasConsistentPixels(const Image& image);

}  // namespace dermis::image
