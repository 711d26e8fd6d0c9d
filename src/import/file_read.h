// Reading the files an import names (the asset, its external buffers and images, a material sidecar): only
// regular files, and at most a size limit, so a FIFO, a directory or a device can neither block the import
// nor make it read without end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/result.h"

namespace dermis::import::detail {

// glTF loaders take sizes as 32-bit values.
inline constexpr uint64_t kMaxGltfFileBytes = std::numeric_limits<uint32_t>::max();
// A material description is a handful of keys.
inline constexpr uint64_t kMaxSidecarBytes = uint64_t(1) << 20;

// "a directory", "a FIFO (named pipe)", ... for what `path` is when it exists and is not a regular file
// (symbolic links followed); empty for a regular file or a path that does not exist.
std::string nonRegularFileKind(const std::filesystem::path& path);

// The whole file. GltfFile errors (ErrorCode::Io) name `what` and the path: not found, not a regular file
// (and what it is), larger than `maxBytes`, or unreadable.
Result<std::vector<std::byte>> readRegularFile(const std::filesystem::path& path, uint64_t maxBytes,
                                               std::string_view what);

}  // namespace dermis::import::detail
