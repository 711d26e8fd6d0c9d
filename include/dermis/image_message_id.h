// Stable message ids of the image library (who owns which numbers: dermis/foundation/message_id.h).
#pragma once

#include <cstdint>

#include "dermis/foundation/message_id.h"

namespace dermis::image {

// X(name, number, dotted.identifier)
#define DERMIS_IMAGE_MESSAGE_IDS(X)    \
  /* 3200-3203, 3206-3299 */           \
  X(ImageRead, 3200, "image.read")     \
  X(ImageFormat, 3201, "image.format") \
  X(ImageSize, 3202, "image.size")     \
  X(ImageWrite, 3203, "image.write")

DERMIS_DECLARE_MESSAGE_IDS(DERMIS_IMAGE_MESSAGE_IDS);

}  // namespace dermis::image
