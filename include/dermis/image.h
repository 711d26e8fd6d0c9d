// CPU images: reading and writing through OpenImageIO, and the conversions the plugin's textures need
// (sRGB base colour, two-channel BC5 normal maps, single-channel maps). Part of dermis::image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/result.h"

namespace dermis::image {

// Pixels as 32-bit floats, `channels` interleaved per pixel, row 0 first (the top row as stored in the file).
// Values are as stored: colour in sRGB-encoded files stays sRGB-encoded (see `srgb`), 8-bit data maps to [0, 1].
struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t channels = 0;
  bool srgb = false;  // the file declared (or the format implies) sRGB-encoded colour
  std::vector<float> pixels;

  float& at(uint32_t x, uint32_t y, uint32_t c) { return pixels[(size_t(y) * width + x) * channels + c]; }
  float at(uint32_t x, uint32_t y, uint32_t c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

// Limits every reader enforces, so an absurd header cannot allocate gigabytes.
inline constexpr uint32_t kMaxImageExtent = 16384;

// Reads PNG, JPEG, EXR, TGA, ... (whatever OpenImageIO supports). Errors name the file and the problem:
// missing file, unsupported type, zero or absurd size, truncated data.
Result<Image> readImage(const std::filesystem::path& path);
// `nameHint` (e.g. "image.png") names the data in errors and helps pick the decoder.
Result<Image> readImageFromMemory(std::span<const std::byte> data, std::string_view nameHint);

// Writes by extension: .png (8-bit, values clamped to [0,1]), .exr (half float), .jpg, .tga.
Status writeImage(const std::filesystem::path& path, const Image& image);

// Converts to 8-bit RGBA (missing channels: 0 for G/B, 1 for alpha; grey replicated to RGB).
std::vector<uint8_t> toRGBA8(const Image& image);

// Compresses the first two channels (values in [0, 1]) into BC5/RGTC2 blocks of 16 bytes, 4x4 texels each,
// rows of blocks top first; partial blocks at the edges repeat the last row/column. Requires width, height > 0.
Result<std::vector<std::byte>> compressBC5(const Image& image);

// Decodes BC5 blocks back to a two-channel image in [0, 1] (the CPU reference for tests).
Result<Image> decompressBC5(std::span<const std::byte> blocks, uint32_t width, uint32_t height);

// Flips rows in place (for assets whose UV origin is bottom-left).
void flipVertically(Image& image);

}  // namespace dermis::image
