#include "dermis/rhi/format.h"

namespace dermis::rhi {

const FormatInfo& formatInfo(Format format) {
  //                                name          bytes block ch  depth  compr  srgb   render storage
  static const FormatInfo kUndefined{"Undefined", 0, 1, 0, false, false, false, false, false};
  static const FormatInfo kRGBA8{"RGBA8", 4, 1, 4, false, false, false, true, true};
  static const FormatInfo kRGBA8Srgb{"RGBA8_SRGB", 4, 1, 4, false, false, true, true, false};
  static const FormatInfo kRG8{"RG8", 2, 1, 2, false, false, false, true, true};
  static const FormatInfo kRGBA16F{"RGBA16F", 8, 1, 4, false, false, false, true, true};
  static const FormatInfo kR16F{"R16F", 2, 1, 1, false, false, false, true, true};
  static const FormatInfo kR32F{"R32F", 4, 1, 1, false, false, false, true, true};
  static const FormatInfo kRGBA32F{"RGBA32F", 16, 1, 4, false, false, false, true, true};
  static const FormatInfo kD32F{"D32F", 4, 1, 1, true, false, false, true, false};
  static const FormatInfo kBC5{"BC5", 16, 4, 2, false, true, false, false, false};
  switch (format) {
    case Format::Undefined:
      return kUndefined;
    case Format::RGBA8:
      return kRGBA8;
    case Format::RGBA8_SRGB:
      return kRGBA8Srgb;
    case Format::RG8:
      return kRG8;
    case Format::RGBA16F:
      return kRGBA16F;
    case Format::R16F:
      return kR16F;
    case Format::R32F:
      return kR32F;
    case Format::RGBA32F:
      return kRGBA32F;
    case Format::D32F:
      return kD32F;
    case Format::BC5:
      return kBC5;
  }
  return kUndefined;
}

uint64_t textureLevelBytes(Format format, uint32_t width, uint32_t height) {
  const FormatInfo& info = formatInfo(format);
  const uint64_t blocksX = (uint64_t(width) + info.blockSize - 1) / info.blockSize;
  const uint64_t blocksY = (uint64_t(height) + info.blockSize - 1) / info.blockSize;
  return blocksX * blocksY * info.bytesPerBlock;
}

uint32_t vertexFormatBytes(VertexFormat format) {
  switch (format) {
    case VertexFormat::Float1:
      return 4;
    case VertexFormat::Float2:
      return 8;
    case VertexFormat::Float3:
      return 12;
    case VertexFormat::Float4:
      return 16;
    case VertexFormat::UInt4:
      return 16;
    case VertexFormat::UShort4:
      return 8;
    case VertexFormat::UByte4Norm:
      return 4;
  }
  return 0;
}

}  // namespace dermis::rhi
