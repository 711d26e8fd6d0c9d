// The binary glTF container: a 12-byte header, a JSON chunk and an optional BIN chunk.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "dermis/result.h"

namespace dermis::import::detail {

struct GlbChunks {
  std::span<const std::byte> json;
  std::optional<std::span<const std::byte>> bin;
};

// True when the data starts with the GLB magic "glTF"; anything else is treated as glTF JSON text.
bool hasGlbMagic(std::span<const std::byte> data);

// Checks the header and chunk layout (so truncated files fail here, with how many bytes were missing, before
// tinygltf reads them) and returns the chunks.
Result<GlbChunks> splitGlb(std::span<const std::byte> data);

}  // namespace dermis::import::detail
