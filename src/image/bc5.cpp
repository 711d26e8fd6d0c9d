// BC5 (RGTC2) compression through stb_dxt and the CPU reference decoder. A BC5 block is two BC4 blocks of 8
// bytes, red then green; each BC4 block holds two 8-bit endpoints and sixteen 3-bit palette indices.
#include <algorithm>
#include <array>
#include <string>

#include "dermis/image.h"
#include "image_shape.h"
#include "unorm8.h"

// Debian's libstb exports stb_compress_bc5_block too, but compiling the header's implementation here, static,
// keeps the encoder matched to the header it was declared by, adds no runtime library, and cannot clash with
// a host that links its own copy of stb_dxt.
#include <cstring>  // stb_dxt's implementation uses memcpy without including it
#define STB_DXT_STATIC
#define STB_DXT_IMPLEMENTATION
#include <stb/stb_dxt.h>

namespace dermis::image {
namespace {

constexpr size_t kBlockBytes = 16;

uint32_t blocksAcross(uint32_t extent) {
  return (extent + 3) / 4;
}

// One BC4 block to 16 values in [0, 1], row-major. The palette is the RGTC definition (D3D10 BC4_UNORM): with
// e0 > e1 six values interpolated between them, otherwise four plus 0 and 1. It is evaluated in float without
// rounding to 8 bits, as the specification's UNORM reconstruction and GPUs do.
void decodeBC4Block(const std::byte* block, float* out) {
  const float e0 = float(uint8_t(block[0]));
  const float e1 = float(uint8_t(block[1]));
  std::array<float, 8> palette{};
  palette[0] = e0 / 255.f;
  palette[1] = e1 / 255.f;
  if (e0 > e1) {
    for (int i = 1; i <= 6; ++i) palette[size_t(i) + 1] = (float(7 - i) * e0 + float(i) * e1) / (7.f * 255.f);
  } else {
    for (int i = 1; i <= 4; ++i) palette[size_t(i) + 1] = (float(5 - i) * e0 + float(i) * e1) / (5.f * 255.f);
    palette[6] = 0.f;
    palette[7] = 1.f;
  }
  uint64_t indices = 0;  // 48 bits, little-endian, texel 0 in the lowest three
  for (int i = 0; i < 6; ++i) indices |= uint64_t(uint8_t(block[2 + i])) << (8 * i);
  for (int t = 0; t < 16; ++t) out[t] = palette[(indices >> (3 * t)) & 7];
}

}  // namespace

Result<std::vector<std::byte>> compressBC5(const Image& image) {
  DERMIS_TRY(checkImageShape(image, MessageId::ImageSize, "compressBC5"));
  if (image.channels < 2)
    return makeError(
        ErrorCode::InvalidArgument, MessageId::ImageFormat,
        "compressBC5: image has " + std::to_string(image.channels) + " channel(s), needs two or more");

  const uint32_t bw = blocksAcross(image.width);
  const uint32_t bh = blocksAcross(image.height);
  std::vector<std::byte> blocks(size_t(bw) * bh * kBlockBytes);
  std::array<unsigned char, 32> texels{};  // 4x4 interleaved RG, as stb_compress_bc5_block takes them
  for (uint32_t by = 0; by < bh; ++by) {
    for (uint32_t bx = 0; bx < bw; ++bx) {
      for (uint32_t j = 0; j < 4; ++j) {
        const uint32_t y = std::min(by * 4 + j, image.height - 1);  // partial blocks repeat the last row
        for (uint32_t i = 0; i < 4; ++i) {
          const uint32_t x = std::min(bx * 4 + i, image.width - 1);  // ... and the last column
          texels[(j * 4 + i) * 2 + 0] = toUnorm8(image.at(x, y, 0));
          texels[(j * 4 + i) * 2 + 1] = toUnorm8(image.at(x, y, 1));
        }
      }
      auto* dest = reinterpret_cast<unsigned char*>(&blocks[(size_t(by) * bw + bx) * kBlockBytes]);
      stb_compress_bc5_block(dest, texels.data());
    }
  }
  return blocks;
}

Result<Image> decompressBC5(std::span<const std::byte> blocks, uint32_t width, uint32_t height) {
  const std::string extents = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0 || width > kMaxImageExtent || height > kMaxImageExtent)
    return makeError(
        ErrorCode::InvalidArgument, MessageId::ImageSize,
        "decompressBC5: " + extents + " must be between 1 and " + std::to_string(kMaxImageExtent));
  const uint32_t bw = blocksAcross(width);
  const uint32_t bh = blocksAcross(height);
  const size_t expected = size_t(bw) * bh * kBlockBytes;
  if (blocks.size() != expected)
    return makeError(ErrorCode::InvalidArgument, MessageId::ImageSize,
                     "decompressBC5: " + std::to_string(blocks.size()) + " bytes of blocks, " + extents +
                         " needs " + std::to_string(expected));

  Image image;
  image.width = width;
  image.height = height;
  image.channels = 2;
  image.pixels.resize(size_t(width) * height * 2);
  std::array<float, 16> red{};
  std::array<float, 16> green{};
  for (uint32_t by = 0; by < bh; ++by) {
    for (uint32_t bx = 0; bx < bw; ++bx) {
      const std::byte* block = &blocks[(size_t(by) * bw + bx) * kBlockBytes];
      decodeBC4Block(block, red.data());
      decodeBC4Block(block + 8, green.data());
      for (uint32_t j = 0; j < 4 && by * 4 + j < height; ++j) {
        for (uint32_t i = 0; i < 4 && bx * 4 + i < width; ++i) {
          image.at(bx * 4 + i, by * 4 + j, 0) = red[j * 4 + i];
          image.at(bx * 4 + i, by * 4 + j, 1) = green[j * 4 + i];
        }
      }
    }
  }
  return image;
}

}  // namespace dermis::image
