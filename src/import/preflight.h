// Structural checks on the raw glTF JSON that must happen before tinygltf reads it: tinygltf trusts
// bufferView ranges when it hands embedded images to the image loader, decodes base64 leniently and opens
// external files with terse errors. Everything later (accessors, nodes, skins, animations) is checked on
// tinygltf's model.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>

#include "dermis/result.h"

namespace dermis::import::detail {

struct PreflightInput {
  std::span<const std::byte> json;
  bool binary = false;                           // from a GLB container
  std::optional<uint64_t> binChunkSize;          // GLB BIN chunk size, when there is one
  std::optional<std::filesystem::path> baseDir;  // where external files resolve; none: read no files
};

// Checks: JSON nesting within kMaxJsonDepth (json_depth.h), well-formed JSON with an object root and
// asset.version 2.x; no extensionsRequired; every buffer's byteLength matches its data (GLB chunk, strict
// base64 data: URI or an existing external file); every bufferView lies inside its buffer.
Status preflight(const PreflightInput& input);

}  // namespace dermis::import::detail
