// Textures: immutable 2D storage (glTextureStorage2D) with whole-level uploads.
#include <algorithm>
#include <bit>
#include <string>

#include "formats.h"
#include "gl_device_impl.h"
#include "gl_util.h"

namespace dermis::rhi::gl {
namespace {

uint32_t fullMipChain(uint32_t width, uint32_t height) {
  return uint32_t(std::bit_width(std::max(width, height)));
}

// Usage the format cannot serve. GL would accept some of these and fail later (an sRGB image unit, a BC5
// framebuffer); the RHI rejects them at creation for every backend alike.
const char* usageProblem(const FormatInfo& info, TextureUsage usage) {
  if (hasFlag(usage, TextureUsage::Storage) && !info.canStorage) return "cannot be a storage image";
  if (hasFlag(usage, TextureUsage::RenderTarget) && (!info.canRender || info.isDepth))
    return "cannot be a colour render target";
  if (hasFlag(usage, TextureUsage::DepthTarget) && !info.isDepth) return "cannot be a depth target";
  return nullptr;
}

}  // namespace

Result<TextureHandle> GlDevice::createTexture(const TextureDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string name = "createTexture " + describe("texture", desc.debugName);
  const GlFormat format = glFormat(desc.format);
  const FormatInfo& info = formatInfo(desc.format);
  if (format.internalFormat == 0)
    return makeError(ErrorCode::UnsupportedFormat, MessageId::TextureUnsupportedFormat,
                     name + ": format " + info.name + " cannot be stored");
  if (desc.usage == TextureUsage::None)
    return makeError(ErrorCode::InvalidArgument, MessageId::TextureNoUsage, name + ": no usage");
  const std::string size = std::to_string(desc.width) + "x" + std::to_string(desc.height);
  if (desc.width == 0 || desc.height == 0)
    return makeError(ErrorCode::InvalidArgument, MessageId::TextureZeroSize,
                     name + ": width and height must be > 0 (got " + size + ")");
  if (desc.width > limits_.maxTextureSize || desc.height > limits_.maxTextureSize)
    return makeError(
        ErrorCode::InvalidArgument, MessageId::TextureTooLarge,
        name + ": " + size + " exceeds GL_MAX_TEXTURE_SIZE " + std::to_string(limits_.maxTextureSize));
  const uint32_t chain = fullMipChain(desc.width, desc.height);
  if (desc.mipLevels == 0 || desc.mipLevels > chain)
    return makeError(ErrorCode::InvalidArgument, MessageId::TextureBadMip,
                     name + ": " + std::to_string(desc.mipLevels) + " mip levels requested, a " + size +
                         " texture has 1 to " + std::to_string(chain));
  if (const char* problem = usageProblem(info, desc.usage))
    return makeError(ErrorCode::UnsupportedFormat, MessageId::TextureFormatUsage,
                     name + ": format " + info.name + " " + problem);
  if (info.isCompressed && (desc.width % info.blockSize || desc.height % info.blockSize))
    return makeError(ErrorCode::InvalidArgument, MessageId::TextureBlockAlignment,
                     name + ": " + info.name + " needs a size in whole " + std::to_string(info.blockSize) +
                         "x" + std::to_string(info.blockSize) + " blocks (got " + size + ")");

  GlTexture texture{0, desc, {}};
  gl_.CreateTextures(GL_TEXTURE_2D, 1, &texture.name);
  gl_.TextureStorage2D(texture.name, GLsizei(desc.mipLevels), format.internalFormat, GLsizei(desc.width),
                       GLsizei(desc.height));
  if (Status status = checkAllocation(gl_, "glTextureStorage2D for " + describe("texture", desc.debugName));
      !status) {
    gl_.DeleteTextures(1, &texture.name);
    return status.error();
  }
  labelObject(gl_, GL_TEXTURE, texture.name, desc.debugName);
  return textures_.insert(std::move(texture));
}

void GlDevice::destroy(TextureHandle handle) {
  if (handle.isNull() || lost_) return;
  GlTexture texture;
  if (!textures_.erase(handle, &texture)) return reportStale("texture", textures_.wasIssued(handle));
  framebuffers_.forget(gl_, texture.name);
  gl_.DeleteTextures(1, &texture.name);
}

Status GlDevice::writeTexture(TextureHandle handle, uint32_t mipLevel, std::span<const std::byte> data) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(GlTexture * texture, findObject(*this, handle, "texture", "writeTexture"));
  const TextureDesc& desc = texture->desc;
  const std::string name = "writeTexture " + describe("texture", desc.debugName);
  if (mipLevel >= desc.mipLevels)
    return makeError(
        ErrorCode::InvalidArgument, MessageId::TextureBadMip,
        name + ": mip level " + std::to_string(mipLevel) + " of " + std::to_string(desc.mipLevels));
  const uint32_t width = mipExtent(desc.width, mipLevel);
  const uint32_t height = mipExtent(desc.height, mipLevel);
  const uint64_t expected = textureLevelBytes(desc.format, width, height);
  if (data.size() != expected)
    return makeError(ErrorCode::InvalidArgument, MessageId::TextureUploadSize,
                     name + ": mip " + std::to_string(mipLevel) + " (" + std::to_string(width) + "x" +
                         std::to_string(height) + " " + formatName(desc.format) + ") takes " +
                         std::to_string(expected) + " bytes, got " + std::to_string(data.size()));

  const GlFormat format = glFormat(desc.format);
  PixelStoreScope unpack(gl_, PixelStoreScope::Direction::Unpack);
  if (formatInfo(desc.format).isCompressed)
    gl_.CompressedTextureSubImage2D(texture->name, GLint(mipLevel), 0, 0, GLsizei(width), GLsizei(height),
                                    format.internalFormat, GLsizei(data.size()), data.data());
  else
    gl_.TextureSubImage2D(texture->name, GLint(mipLevel), 0, 0, GLsizei(width), GLsizei(height),
                          format.pixelFormat, format.pixelType, data.data());
  return okStatus();
}

}  // namespace dermis::rhi::gl
