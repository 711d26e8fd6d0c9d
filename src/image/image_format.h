// Which image format a file or buffer holds, decided before any decoder sees the data.
//
// OpenImageIO 2.4, asked to open data its first-choice reader refuses, tries every reader it has (TIFF,
// JPEG 2000, LibRaw, FFmpeg, ...): seconds per damaged input, and a damaged PNG parsed by decoders a texture
// importer has no use for. Dermis instead picks one format here and creates only that reader. The data's
// signature decides, whatever the name says; TGA, which has none, is recognised by a plausible header; only
// data with neither goes by its name's extension.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "dermis/foundation/result.h"
#include "dermis/image_message_id.h"

namespace dermis::image {

struct ReadableFormat {
  std::string_view label;       // for messages: "PNG", "OpenEXR", ...
  std::string_view oiioFormat;  // OpenImageIO's format name; creating a reader by it opens nothing
};

struct FormatChoice {
  const ReadableFormat* format = nullptr;
  // The data carries the format's signature, so a reader that refuses it has found damage, not a stranger.
  bool bySignature = false;
  // How it was chosen, for messages: "by its signature", "by its signature, although the name says JPEG",
  // "by its header" (TGA), "by the extension '.png' (no known signature)".
  std::string reason;
};

// How many leading bytes formatOf looks at (a TGA header's 18); fewer is fine for short data.
inline constexpr size_t kSignatureBytes = 18;

// The format of data whose first bytes are `head` (at least kSignatureBytes of it where the data has that
// many) and whose name is `name`: the signature's format when there is one, whatever the extension says;
// else TGA for a plausible TGA header; else the extension's format. ImageFormat error, naming the bytes seen
// and the extension, when none of these gives one of the formats Dermis reads: PNG, JPEG, OpenEXR,
// Radiance HDR, TIFF, DDS, BMP, GIF and TGA.
Result<FormatChoice> formatOf(std::span<const std::byte> head, std::string_view name);

// The extents a GIF or TGA header declares, checked before a reader allocates for them: ImageSize for a GIF
// screen outside 1..kMaxImageExtent, ImageRead for a TGA whose `dataSize` bytes cannot hold the pixels its
// header declares. Other formats pass (their readers or png_check/exr_check bound what they allocate).
Status checkDeclaredExtents(const FormatChoice& choice, std::span<const std::byte> head, uint64_t dataSize,
                            std::string_view name);

}  // namespace dermis::image
