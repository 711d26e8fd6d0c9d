#include "dermis/rhi/common/description_checks.h"

#include <algorithm>
#include <bit>
#include <string>

#include "dermis/rhi/common/object_lookup.h"
#include "dermis/rhi/format.h"
#include "dermis/rhi/validation/description_rules.h"
#include "dermis/rhi/validation/error_codes.h"

namespace dermis::rhi::common {
namespace {

Error invalidPipeline(const std::string& name, const std::string& problem) {
  return validationError(MessageId::PipelineInvalid, name + ": " + problem);
}

uint32_t fullMipChain(uint32_t width, uint32_t height) {
  return uint32_t(std::bit_width(std::max(width, height)));
}

uint32_t bindingLimit(const DeviceLimits& limits, BindingType type) {
  switch (type) {
    case BindingType::UniformBuffer:
      return limits.maxUniformBindings;
    case BindingType::StorageBuffer:
      return limits.maxStorageBindings;
    case BindingType::SampledTexture:
      return limits.maxTextureUnits;
    case BindingType::StorageTexture:
      return limits.maxImageUnits;
  }
  return 0;
}

}  // namespace

const char* usageProblem(const FormatInfo& info, TextureUsage usage) {
  if (hasFlag(usage, TextureUsage::Storage) && !info.canStorage) return "cannot be a storage image";
  if (hasFlag(usage, TextureUsage::RenderTarget) && (!info.canRender || info.isDepth))
    return "cannot be a colour render target";
  if (hasFlag(usage, TextureUsage::DepthTarget) && !info.isDepth) return "cannot be a depth target";
  return nullptr;
}

Status checkBufferDesc(const BufferDesc& desc, std::span<const std::byte> initialData) {
  const std::string name = describe("buffer", desc.debugName);
  if (desc.size == 0)
    return validationError(MessageId::BufferZeroSize, "createBuffer " + name + ": size is 0");
  if (desc.usage == BufferUsage::None)
    return validationError(MessageId::BufferNoUsage, "createBuffer " + name + ": no usage");
  if (!initialData.empty() && initialData.size() != desc.size)
    return validationError(MessageId::BufferInitialDataSize, "createBuffer " + name + ": initial data has " +
                                                                 std::to_string(initialData.size()) +
                                                                 " bytes, the buffer " +
                                                                 std::to_string(desc.size));
  return okStatus();
}

Status checkBufferRange(const BufferDesc& desc, uint64_t offset, uint64_t size, const char* call) {
  if (offset <= desc.size && size <= desc.size - offset) return okStatus();
  return validationError(MessageId::BufferOutOfRange,
                         std::string(call) + " " + describe("buffer", desc.debugName) + ": bytes [" +
                             std::to_string(offset) + ", " + std::to_string(offset + size) +
                             ") are outside its " + std::to_string(desc.size) + " bytes");
}

Status checkTextureDesc(const TextureDesc& desc, bool storable, const DeviceLimits& limits,
                        const LimitNames& names, const std::string& name) {
  const FormatInfo& info = formatInfo(desc.format);
  if (!storable)
    return validationError(MessageId::TextureUnsupportedFormat,
                           name + ": format " + info.name + " cannot be stored");
  if (desc.usage == TextureUsage::None)
    return validationError(MessageId::TextureNoUsage, name + ": no usage");
  const std::string size = std::to_string(desc.width) + "x" + std::to_string(desc.height);
  if (desc.width == 0 || desc.height == 0)
    return validationError(MessageId::TextureZeroSize,
                           name + ": width and height must be > 0 (got " + size + ")");
  if (desc.width > limits.maxTextureSize || desc.height > limits.maxTextureSize)
    return validationError(MessageId::TextureTooLarge, name + ": " + size + " exceeds " +
                                                           names.maxTextureSize + " " +
                                                           std::to_string(limits.maxTextureSize));
  const uint32_t chain = fullMipChain(desc.width, desc.height);
  if (desc.mipLevels == 0 || desc.mipLevels > chain)
    return validationError(MessageId::TextureBadMip, name + ": " + std::to_string(desc.mipLevels) +
                                                         " mip levels requested, a " + size +
                                                         " texture has 1 to " + std::to_string(chain));
  if (const char* problem = usageProblem(info, desc.usage))
    return validationError(MessageId::TextureFormatUsage, name + ": format " + info.name + " " + problem);
  return checkTextureBlockAlignment(desc, name);
}

Status checkTextureUpload(const TextureDesc& desc, uint32_t mipLevel, uint64_t bytes,
                          const std::string& name) {
  if (mipLevel >= desc.mipLevels)
    return validationError(MessageId::TextureBadMip, name + ": mip level " + std::to_string(mipLevel) +
                                                         " of " + std::to_string(desc.mipLevels));
  const uint32_t width = mipExtent(desc.width, mipLevel);
  const uint32_t height = mipExtent(desc.height, mipLevel);
  const uint64_t expected = textureLevelBytes(desc.format, width, height);
  if (bytes != expected)
    return validationError(MessageId::TextureUploadSize,
                           name + ": mip " + std::to_string(mipLevel) + " (" + std::to_string(width) + "x" +
                               std::to_string(height) + " " + formatName(desc.format) + ") takes " +
                               std::to_string(expected) + " bytes, got " + std::to_string(bytes));
  return okStatus();
}

Status checkPipelineBindings(const std::vector<BindingSlot>& bindings, const DeviceLimits& limits,
                             const LimitNames& names, const std::string& name) {
  for (size_t i = 0; i < bindings.size(); ++i) {
    const BindingSlot& slot = bindings[i];
    for (size_t j = 0; j < i; ++j)
      if (bindings[j].binding == slot.binding)
        return validationError(MessageId::PipelineBindingConflict,
                               name + ": binding " + std::to_string(slot.binding) + " is declared twice (" +
                                   bindingTypeName(bindings[j].type) + " and " + bindingTypeName(slot.type) +
                                   ")");
    const uint32_t limit = bindingLimit(limits, slot.type);
    if (slot.binding >= limit)
      return invalidPipeline(name, std::string(bindingTypeName(slot.type)) + " binding " +
                                       std::to_string(slot.binding) + " is beyond the " + names.owner +
                                       "'s " + std::to_string(limit) + " binding points");
  }
  return okStatus();
}

Status checkVertexInput(const GraphicsPipelineDesc& desc, const DeviceLimits& limits, const LimitNames& names,
                        const std::string& name) {
  if (desc.vertexBuffers.size() > limits.maxVertexBindings)
    return invalidPipeline(name, std::to_string(desc.vertexBuffers.size()) + " vertex buffers, the " +
                                     names.owner + " has " + std::to_string(limits.maxVertexBindings) +
                                     " binding slots");
  for (const VertexBufferLayout& layout : desc.vertexBuffers)
    if (layout.stride > limits.maxVertexStride)
      return invalidPipeline(
          name, "vertex stride " + std::to_string(layout.stride) + " exceeds " + names.maxVertexStride);
  for (size_t i = 0; i < desc.vertexAttributes.size(); ++i) {
    const VertexAttribute& a = desc.vertexAttributes[i];
    const std::string which = "vertex attribute at location " + std::to_string(a.location);
    if (a.location >= limits.maxVertexAttribs)
      return invalidPipeline(name, which + " is beyond " + names.maxVertexAttribs);
    if (a.bufferSlot >= desc.vertexBuffers.size())
      return invalidPipeline(name, which + " reads buffer slot " + std::to_string(a.bufferSlot) +
                                       ", but only " + std::to_string(desc.vertexBuffers.size()) +
                                       " vertex buffers are declared");
    if (a.offset > limits.maxVertexOffset)
      return invalidPipeline(name, which + " has offset " + std::to_string(a.offset) + ", beyond the " +
                                       names.owner + "'s limit");
    for (size_t j = 0; j < i; ++j)
      if (desc.vertexAttributes[j].location == a.location)
        return invalidPipeline(name, which + " is declared twice");
  }
  return okStatus();
}

Status checkAttachmentFormats(const GraphicsPipelineDesc& desc, const DeviceLimits& limits,
                              const LimitNames& names, const std::string& name) {
  if (desc.colorFormats.size() > limits.maxDrawBuffers)
    return invalidPipeline(name, std::to_string(desc.colorFormats.size()) + " colour targets, the " +
                                     names.owner + " draws to " + std::to_string(limits.maxDrawBuffers));
  for (Format format : desc.colorFormats) {
    const FormatInfo& info = formatInfo(format);
    if (!info.canRender || info.isDepth)
      return invalidPipeline(name, std::string("colour format ") + info.name + " cannot be rendered to");
  }
  if (desc.depthFormat != Format::Undefined && !formatInfo(desc.depthFormat).isDepth)
    return invalidPipeline(
        name, std::string("depth format ") + formatName(desc.depthFormat) + " is not a depth format");
  return okStatus();
}

}  // namespace dermis::rhi::common
