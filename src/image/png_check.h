// Structural checks of a PNG stream before OpenImageIO decodes it.
//
// OIIO 2.4's PNG reader installs a libpng error callback that records the message and returns instead of
// leaving through longjmp, so libpng carries on into its default handler, which prints "libpng error: ..." to
// stderr. Every libpng error on a damaged file therefore reaches the host's terminal. This check finds the
// errors libpng would raise for truncated or damaged files (short chunks, CRC mismatches in critical chunks,
// a missing IEND, invalid IHDR fields) and the extents kMaxImageExtent forbids, before libpng runs. What it
// cannot see without decoding is a deflate stream that is corrupt under a valid CRC; libpng still prints one
// line for that.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "dermis/foundation/result.h"
#include "dermis/image_message_id.h"

namespace dermis::image {

bool hasPngSignature(std::span<const std::byte> data);

// Errors: ImageRead for truncated or corrupt data, ImageSize for zero or too large extents, ImageFormat for a
// stream that breaks the PNG structure (first chunk not IHDR, invalid IHDR fields, unknown critical chunk,
// ...). `name` names the data in messages.
Status checkPngStream(std::span<const std::byte> data, std::string_view name);

}  // namespace dermis::image
