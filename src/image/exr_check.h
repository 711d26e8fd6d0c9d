// A structural check of an OpenEXR header before OpenImageIO opens it.
//
// OpenEXR 3.1 (Debian 12) allocates each header attribute's value at the size the file declares before
// reading it, so a few hundred bytes that declare a 2 GB attribute make the reader allocate 2 GB (found by
// tests/fuzz/image_decode_fuzzer). This check walks the attribute list of every part's header and refuses an
// attribute, name or header that runs past the end of the data.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "dermis/foundation/result.h"
#include "dermis/image_message_id.h"

namespace dermis::image {

bool hasExrSignature(std::span<const std::byte> data);

// ImageRead for a header that is truncated or declares an attribute larger than the data that follows it.
// `name` names the data in messages.
Status checkExrHeader(std::span<const std::byte> data, std::string_view name);

}  // namespace dermis::image
