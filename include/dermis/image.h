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

#include <glm/vec3.hpp>

#include "dermis/foundation/result.h"
#include "dermis/image_message_id.h"

namespace dermis::image {

// Pixels as 32-bit floats, `channels` interleaved per pixel, row 0 first (the top row as stored in the file).
// Values are as stored: colour in sRGB-encoded files stays sRGB-encoded (see `srgb`), 8-bit data maps to
// [0, 1], alpha stays straight (not premultiplied).
struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t channels = 0;
  // The file declared (or the format implies) sRGB-encoded colour. On reading it is true when OpenImageIO
  // reports oiio:ColorSpace "sRGB" (a PNG sRGB chunk or no colour chunk at all; every JPEG), when the file
  // declares a display gamma of 2.2 (PNG gAMA, TGA gamma), or when an 8-bit PNG/JPEG carries no colour-space
  // metadata. Anything else (EXR, HDR, PNG gAMA 1.0, TGA without gamma) reads as false. Note that JPEG normal
  // and height maps also read as sRGB: the format cannot say otherwise, so the caller decides what the data
  // means.
  bool srgb = false;
  std::vector<float> pixels;

  float& at(uint32_t x, uint32_t y, uint32_t c) { return pixels[(size_t(y) * width + x) * channels + c]; }
  float at(uint32_t x, uint32_t y, uint32_t c) const {
    return pixels[(size_t(y) * width + x) * channels + c];
  }
};

// Limits every reader enforces, so an absurd header cannot allocate gigabytes.
inline constexpr uint32_t kMaxImageExtent = 16384;
// Images with more channels (e.g. EXR render layers) are rejected rather than silently cut to RGBA.
inline constexpr uint32_t kMaxImageChannels = 4;

// Reads PNG, JPEG, OpenEXR, Radiance HDR, TIFF, DDS, BMP, GIF and TGA; the first subimage at full
// resolution. The data's signature picks the one decoder that reads it, whatever the name's extension says
// (a PNG named .jpg reads as PNG); TGA, which has no signature, is recognised by a plausible header, and
// only data with neither goes by the extension. Errors name the file and the problem: missing file
// (ImageRead), no supported format (ImageFormat, naming the first bytes and the extension), data the
// extension's decoder refuses (ImageFormat, with OpenImageIO's message), zero or absurd size (ImageSize),
// truncated or damaged data, including a damaged header behind a valid signature (ImageRead, naming the
// decoder and why it was chosen). OpenImageIO prints nothing and no exception escapes.
Result<Image> readImage(const std::filesystem::path& path);
// `nameHint` (e.g. "image.png") names the data in errors; it picks the decoder only for data without a
// signature (see readImage).
Result<Image> readImageFromMemory(std::span<const std::byte> data, std::string_view nameHint);

// Writes by extension: .png (8-bit, values clamped to [0,1]), .exr (half float), .jpg, .tga (both 8-bit,
// clamped). PNG records `srgb` (sRGB chunk, or gAMA 1.0 when false) and TGA records gamma 2.2 when it is set,
// so both read back with the same flag; EXR is always read as linear. JPEG stores 1 or 3 channels: two
// channels are written as RGB with blue 0, and alpha is dropped. Errors are ImageWrite.
Status writeImage(const std::filesystem::path& path, const Image& image);

// Converts to 8-bit RGBA (missing channels: 0 for G/B, 1 for alpha; grey replicated to RGB). Values are
// clamped to [0, 1] and rounded, NaN becomes 0; a two-channel image counts as RG. An image whose pixel buffer
// does not match its extents gives an empty vector.
std::vector<uint8_t> toRGBA8(const Image& image);

// Compresses the first two channels (values in [0, 1]) into BC5/RGTC2 blocks of 16 bytes, 4x4 texels each,
// rows of blocks top first; partial blocks at the edges repeat the last row/column. Requires width and
// height > 0 (else ImageSize, as for extents over kMaxImageExtent or a pixel buffer that does not match)
// and at least two channels (else ImageFormat).
Result<std::vector<std::byte>> compressBC5(const Image& image);

// Decodes BC5 blocks back to a two-channel image in [0, 1] (the CPU reference for tests). ImageSize when the
// extents are zero or too large or `blocks` is not exactly ceil(width/4) * ceil(height/4) * 16 bytes.
Result<Image> decompressBC5(std::span<const std::byte> blocks, uint32_t width, uint32_t height);

// Flips rows in place (for assets whose UV origin is bottom-left).
void flipVertically(Image& image);

// Compresses a tangent-space normal map for the shader: `tangentSpaceNormals` holds xyz in the first three
// channels with the usual [0, 1] encoding (n * 0.5 + 0.5). Each texel is renormalised to unit length (folded
// to z >= 0, since only x and y are stored), and x and y go into BC5's red and green. Errors as compressBC5,
// plus ImageFormat for fewer than three channels.
Result<std::vector<std::byte>> encodeNormalMapBC5(const Image& tangentSpaceNormals);

// Rebuilds a unit tangent-space normal from BC5's two channels in [0, 1]: x, y mapped to [-1, 1] and
// z = sqrt(max(0, 1 - x^2 - y^2)); the result is normalised, which only matters where block compression
// pushed (x, y) slightly outside the unit disc. The CPU reference for the shader's decode.
glm::vec3 reconstructNormal(float x, float y);

}  // namespace dermis::image
