#include "create_validation.h"

#include <algorithm>
#include <bit>
#include <set>
#include <string>
#include <vector>

#include "dermis/rhi/validation/description_rules.h"
#include "mock_state.h"

namespace dermis::rhi::mock {
namespace {

Problem problem(MessageId id, const std::string& subject, const std::string& text) {
  return {id, subject + ": " + text};
}

// A pipeline's shader must be live and of the stage it is plugged into.
Check checkShaderSlot(const MockState& state, ShaderHandle shader, ShaderStage stage,
                      const std::string& subject) {
  const std::string role = std::string(shaderStageName(stage)) + " shader";
  switch (state.shaders.status(shader)) {
    case HandleStatus::Null:
      return problem(MessageId::HandleNull, subject, role + " is null");
    case HandleStatus::Destroyed:
      return problem(MessageId::HandleStale, subject,
                     role + " " + describe(state.ref(shader)) + " was destroyed");
    case HandleStatus::Foreign:
      return problem(MessageId::HandleStale, subject,
                     role + " " + describe(state.ref(shader)) + " was not created by this device");
    case HandleStatus::Live:
      break;
  }
  const ShaderStage actual = state.shaders.get(shader)->stage;
  if (actual != stage)
    return problem(MessageId::ShaderWrongStage, subject,
                   role + " " + describe(state.ref(shader)) + " is a " + shaderStageName(actual) + " shader");
  return std::nullopt;
}

// Binding numbers are shared by every type (one Vulkan descriptor set), so each may appear once.
Check checkBindings(const std::vector<BindingSlot>& bindings, const std::string& subject) {
  for (size_t i = 0; i < bindings.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (bindings[i].binding == bindings[j].binding)
        return problem(MessageId::PipelineBindingConflict, subject,
                       "binding " + std::to_string(bindings[i].binding) + " is declared twice (" +
                           bindingTypeName(bindings[j].type) + " and " + bindingTypeName(bindings[i].type) +
                           ")");
  return std::nullopt;
}

}  // namespace

std::string creationSubject(const char* call, const std::string& name) {
  return std::string(call) + (name.empty() ? std::string(" (unnamed)") : " '" + name + "'");
}

Check checkBufferDesc(const BufferDesc& desc, uint64_t initialDataSize) {
  const std::string subject = creationSubject("createBuffer", desc.debugName);
  if (desc.size == 0) return problem(MessageId::BufferZeroSize, subject, "size must be > 0");
  if (desc.usage == BufferUsage::None) return problem(MessageId::BufferNoUsage, subject, "usage is None");
  // Backends hand initial data straight to the allocation, which reads desc.size bytes.
  if (initialDataSize != 0 && initialDataSize != desc.size)
    return problem(MessageId::BufferInitialDataSize, subject,
                   "initial data is " + std::to_string(initialDataSize) + " bytes, the buffer " +
                       std::to_string(desc.size));
  return std::nullopt;
}

Check checkTextureDesc(const TextureDesc& desc, const DeviceInfo& info) {
  const std::string subject = creationSubject("createTexture", desc.debugName);
  const FormatInfo& format = formatInfo(desc.format);
  const std::string size = std::to_string(desc.width) + "x" + std::to_string(desc.height);
  if (desc.width == 0 || desc.height == 0)
    return problem(MessageId::TextureZeroSize, subject, "width and height must be > 0 (got " + size + ")");
  if (desc.usage == TextureUsage::None) return problem(MessageId::TextureNoUsage, subject, "usage is None");
  if (desc.format == Format::Undefined)
    return problem(MessageId::TextureUnsupportedFormat, subject, "format is Undefined");
  if (desc.format == Format::BC5 && !info.bc5)
    return problem(MessageId::TextureUnsupportedFormat, subject, "the device cannot sample BC5");
  if (desc.width > info.maxTextureSize || desc.height > info.maxTextureSize)
    return problem(MessageId::TextureTooLarge, subject,
                   size + " exceeds the device limit of " + std::to_string(info.maxTextureSize));
  const uint32_t fullChain = uint32_t(std::bit_width(std::max(desc.width, desc.height)));
  if (desc.mipLevels == 0 || desc.mipLevels > fullChain)
    return problem(
        MessageId::TextureBadMip, subject,
        std::to_string(desc.mipLevels) + " mip levels; " + size + " has 1 to " + std::to_string(fullChain));
  const std::string formatText = std::string("format ") + format.name;
  if (hasFlag(desc.usage, TextureUsage::Storage) && !format.canStorage)
    return problem(MessageId::TextureFormatUsage, subject, formatText + " cannot be a storage image");
  if (hasFlag(desc.usage, TextureUsage::RenderTarget) && (!format.canRender || format.isDepth))
    return problem(MessageId::TextureFormatUsage, subject, formatText + " cannot be a colour attachment");
  if (hasFlag(desc.usage, TextureUsage::DepthTarget) && !format.isDepth)
    return problem(MessageId::TextureFormatUsage, subject, formatText + " cannot be a depth attachment");
  if (Status blocks = checkTextureBlockAlignment(desc, subject); !blocks.ok())
    return Problem{MessageId(blocks.error().id), blocks.error().message};
  return std::nullopt;
}

Check checkSamplerDesc(const SamplerDesc& desc) {
  // Written so that NaN fails too.
  if (!(desc.maxAnisotropy >= 1.0f && desc.maxAnisotropy <= 16.0f))
    return problem(MessageId::SamplerInvalid, creationSubject("createSampler", desc.debugName),
                   "maxAnisotropy " + std::to_string(desc.maxAnisotropy) + " is outside [1, 16]");
  return std::nullopt;
}

Check checkShaderDesc(const ShaderDesc& desc) {
  // The mock compiles nothing, so either form will do.
  if (desc.glsl.empty() && desc.spirv.empty())
    return problem(MessageId::ShaderEmpty, creationSubject("createShader", desc.name),
                   "no GLSL text and no SPIR-V");
  return std::nullopt;
}

Check checkGraphicsPipelineDesc(const GraphicsPipelineDesc& desc, const MockState& state) {
  const std::string subject = creationSubject("createGraphicsPipeline", desc.debugName);
  if (Check c = checkShaderSlot(state, desc.vertexShader, ShaderStage::Vertex, subject)) return c;
  // A depth-only pipeline (shadow maps) has nothing for a fragment shader to write.
  if (!(desc.fragmentShader.isNull() && desc.colorFormats.empty()))
    if (Check c = checkShaderSlot(state, desc.fragmentShader, ShaderStage::Fragment, subject)) return c;
  for (Format format : desc.colorFormats) {
    const FormatInfo& info = formatInfo(format);
    if (!info.canRender || info.isDepth)
      return problem(MessageId::PipelineInvalid, subject,
                     std::string("colour format ") + info.name + " cannot be rendered to");
  }
  if (desc.depthFormat != Format::Undefined && !formatInfo(desc.depthFormat).isDepth)
    return problem(MessageId::PipelineInvalid, subject,
                   std::string("depth format ") + formatName(desc.depthFormat) + " is not a depth format");
  std::set<uint32_t> locations;
  for (const VertexAttribute& attribute : desc.vertexAttributes) {
    const std::string name = "vertex attribute at location " + std::to_string(attribute.location);
    if (attribute.bufferSlot >= desc.vertexBuffers.size())
      return problem(MessageId::PipelineInvalid, subject,
                     name + " reads buffer slot " + std::to_string(attribute.bufferSlot) + " of " +
                         std::to_string(desc.vertexBuffers.size()));
    if (!locations.insert(attribute.location).second)
      return problem(MessageId::PipelineInvalid, subject, name + " is declared twice");
  }
  return checkBindings(desc.bindings, subject);
}

Check checkComputePipelineDesc(const ComputePipelineDesc& desc, const MockState& state) {
  const std::string subject = creationSubject("createComputePipeline", desc.debugName);
  if (Check c = checkShaderSlot(state, desc.computeShader, ShaderStage::Compute, subject)) return c;
  return checkBindings(desc.bindings, subject);
}

Check checkTimestampPoolCount(uint32_t count) {
  if (count == 0) return Problem{MessageId::QueryPoolInvalid, "createTimestampPool: count must be > 0"};
  return std::nullopt;
}

}  // namespace dermis::rhi::mock
