// Texture and vertex formats, and what each one needs.
#pragma once

#include <cstdint>

namespace dermis::rhi {

enum class Format : uint8_t {
  Undefined,
  RGBA8,       // unorm
  RGBA8_SRGB,  // sRGB-encoded colour, decoded on sampling
  RG8,         // unorm
  RGBA16F,
  R16F,
  R32F,
  RGBA32F,
  D32F,  // depth
  BC5,   // RGTC2 / BC5 unorm: two channels in 4x4 blocks of 16 bytes
};

struct FormatInfo {
  const char* name;
  uint32_t bytesPerBlock;  // per texel for uncompressed formats
  uint32_t blockSize;      // 1 for uncompressed, 4 for block-compressed
  uint32_t channels;
  bool isDepth;
  bool isCompressed;
  bool isSrgb;
  bool canRender;   // usable as a colour or depth attachment
  bool canStorage;  // usable as a storage image in compute
};

const FormatInfo& formatInfo(Format format);
inline const char* formatName(Format format) {
  return formatInfo(format).name;
}

// Bytes of one mip level of width x height, tightly packed (whole blocks for compressed formats).
uint64_t textureLevelBytes(Format format, uint32_t width, uint32_t height);

// Extent of mip `level` of a base extent (never below 1).
inline uint32_t mipExtent(uint32_t base, uint32_t level) {
  uint32_t e = base >> level;
  return e ? e : 1u;
}

enum class VertexFormat : uint8_t { Float1, Float2, Float3, Float4, UInt4, UShort4, UByte4Norm };

uint32_t vertexFormatBytes(VertexFormat format);

enum class IndexType : uint8_t { UInt16, UInt32 };

}  // namespace dermis::rhi
