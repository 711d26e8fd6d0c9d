#include "dermis/readback.h"

#include <cstring>

#include <glm/gtc/packing.hpp>

#include "dermis/rhi/owned.h"

namespace dermis {
namespace {

void convert(rhi::Format format, const std::vector<std::byte>& bytes, std::vector<float>& out) {
  const size_t count = out.size();
  switch (format) {
    case rhi::Format::RGBA8:
    case rhi::Format::RGBA8_SRGB:
    case rhi::Format::RG8:
      for (size_t i = 0; i < count; ++i) out[i] = float(uint8_t(bytes[i])) / 255.0f;
      break;
    case rhi::Format::RGBA16F:
    case rhi::Format::R16F:
      for (size_t i = 0; i < count; ++i) {
        uint16_t half;
        std::memcpy(&half, bytes.data() + 2 * i, 2);
        out[i] = glm::unpackHalf1x16(half);
      }
      break;
    default:  // 32-bit float formats
      std::memcpy(out.data(), bytes.data(), count * sizeof(float));
      break;
  }
}

}  // namespace

Result<TexturePixels> readTexture(rhi::Device& device, rhi::TextureHandle texture, uint32_t width,
                                  uint32_t height, rhi::Format format, rhi::ResourceState state) {
  const rhi::FormatInfo& info = rhi::formatInfo(format);
  if (info.isCompressed || format == rhi::Format::Undefined)
    return makeError(ErrorCode::UnsupportedFormat, MessageId::RendererResource,
                     std::string("readTexture: cannot read back ") + info.name + " textures");
  const uint64_t bytes = rhi::textureLevelBytes(format, width, height);
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedBuffer buffer,
      rhi::own(device, device.createBuffer({bytes, rhi::BufferUsage::Readback | rhi::BufferUsage::CopyDst,
                                            "dermis.readback"})));
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
  list->transition(texture, rhi::ResourceState::CopySrc);
  list->transition(buffer.get(), rhi::ResourceState::CopyDst);
  list->copyTextureToBuffer(texture, 0, buffer.get(), 0);
  list->transition(texture, state);
  DERMIS_TRY(device.submit(*list));
  DERMIS_TRY(device.waitIdle());
  std::vector<std::byte> raw(bytes);
  DERMIS_TRY(device.readBuffer(buffer.get(), 0, raw));

  TexturePixels pixels;
  pixels.width = width;
  pixels.height = height;
  pixels.channels = info.channels;
  pixels.values.resize(size_t(width) * height * info.channels);
  convert(format, raw, pixels.values);
  return pixels;
}

}  // namespace dermis
