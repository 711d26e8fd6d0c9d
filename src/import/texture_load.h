// Decoding material textures through dermis::image, and shaping them for their role. The only file of
// dermis::import that calls into dermis::image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "dermis/image.h"
#include "dermis/result.h"

namespace dermis::import::detail {

enum class TextureRole : uint8_t { BaseColor, Specular, Normal, BlurSize };

// ImageRead (Io) naming the path when the file does not exist; otherwise dermis::image's errors (ImageFormat
// for data it cannot decode). Then: base colour is marked sRGB; normal maps need two channels and are marked
// linear; specular and blur-size maps keep their first channel only, linear.
Result<image::Image> loadTextureFile(const std::filesystem::path& path, TextureRole role);
Result<image::Image> loadTextureBytes(std::span<const std::byte> bytes, std::string_view nameHint,
                                      TextureRole role);

}  // namespace dermis::import::detail
