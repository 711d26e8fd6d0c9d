// The text form of recorded calls. Tests compare whole dumps, so every line here is part of the mock's
// contract: change a format only together with the tests that pin it.
#include "dermis/rhi/mock/recorded_calls.h"

#include <cstdio>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>

#include "dermis/rhi/format.h"

namespace dermis::rhi::mock {
namespace {

template <class H>
constexpr const char* refPrefix() {
  if constexpr (std::is_same_v<H, BufferHandle>) return "buffer#";
  if constexpr (std::is_same_v<H, TextureHandle>) return "texture#";
  if constexpr (std::is_same_v<H, SamplerHandle>) return "sampler#";
  if constexpr (std::is_same_v<H, ShaderHandle>) return "shader#";
  if constexpr (std::is_same_v<H, PipelineHandle>) return "pipeline#";
  if constexpr (std::is_same_v<H, QueryPoolHandle>) return "timestamps#";
}

template <class H>
std::string str(const Ref<H>& ref) {
  if (!ref.name.empty()) return "\"" + ref.name + "\"";
  if (ref.handle.isNull()) return "null";
  return refPrefix<H>() + std::to_string(ref.handle.index);
}

std::string num(uint64_t value) {
  return std::to_string(value);
}

// Shortest round-tripping form of the small constants (0, 0.5, 1) that clear values and viewports hold.
std::string fnum(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(value));
  return text;
}

template <class Flags>
std::string flagString(Flags set, std::initializer_list<std::pair<Flags, const char*>> names) {
  std::string out;
  for (const auto& [flag, name] : names)
    if (hasFlag(set, flag)) out += (out.empty() ? "" : "|") + std::string(name);
  return out.empty() ? "None" : out;
}

const char* filterName(Filter f) {
  return f == Filter::Nearest ? "Nearest" : "Linear";
}

const char* addressName(AddressMode mode) {
  switch (mode) {
    case AddressMode::Repeat:
      return "Repeat";
    case AddressMode::ClampToEdge:
      return "ClampToEdge";
    case AddressMode::ClampToBorder:
      return "ClampToBorder";
    case AddressMode::MirroredRepeat:
      return "MirroredRepeat";
  }
  return "unknown";
}

const char* borderName(BorderColor color) {
  switch (color) {
    case BorderColor::TransparentBlack:
      return "TransparentBlack";
    case BorderColor::OpaqueBlack:
      return "OpaqueBlack";
    case BorderColor::OpaqueWhite:
      return "OpaqueWhite";
  }
  return "unknown";
}

const char* compareName(CompareOp op) {
  switch (op) {
    case CompareOp::Never:
      return "Never";
    case CompareOp::Less:
      return "Less";
    case CompareOp::LessEqual:
      return "LessEqual";
    case CompareOp::Greater:
      return "Greater";
    case CompareOp::GreaterEqual:
      return "GreaterEqual";
    case CompareOp::Equal:
      return "Equal";
    case CompareOp::NotEqual:
      return "NotEqual";
    case CompareOp::Always:
      return "Always";
  }
  return "unknown";
}

const char* bindingTypeToken(BindingType type) {
  switch (type) {
    case BindingType::UniformBuffer:
      return "UniformBuffer";
    case BindingType::StorageBuffer:
      return "StorageBuffer";
    case BindingType::SampledTexture:
      return "SampledTexture";
    case BindingType::StorageTexture:
      return "StorageTexture";
  }
  return "unknown";
}

const char* loadName(LoadOp op) {
  switch (op) {
    case LoadOp::Load:
      return "Load";
    case LoadOp::Clear:
      return "Clear";
    case LoadOp::DontCare:
      return "DontCare";
  }
  return "unknown";
}

const char* storeName(StoreOp op) {
  return op == StoreOp::Store ? "Store" : "DontCare";
}

std::string bindingsString(const std::vector<BindingSlot>& bindings) {
  std::string out = "bindings=[";
  for (size_t i = 0; i < bindings.size(); ++i)
    out += (i ? " " : "") + num(uint64_t(bindings[i].binding)) + ":" + bindingTypeToken(bindings[i].type);
  return out + "]";
}

std::string errorSuffix(MessageId error) {
  return error == MessageId::None ? "" : std::string(" -> error ") + messageIdName(error);
}

std::string line(const CreateBufferCall& c) {
  std::string out = "createBuffer " + str(c.buffer) + " size=" + num(c.desc.size) +
                    " usage=" + bufferUsageString(c.desc.usage);
  if (c.initialDataSize) out += " data=" + num(c.initialDataSize);
  return out;
}

std::string line(const CreateTextureCall& c) {
  std::string out = "createTexture " + str(c.texture) + " " + num(uint64_t(c.desc.width)) + "x" +
                    num(uint64_t(c.desc.height)) + " " + formatName(c.desc.format);
  if (c.desc.mipLevels != 1) out += " mips=" + num(uint64_t(c.desc.mipLevels));
  return out + " usage=" + textureUsageString(c.desc.usage);
}

std::string line(const CreateSamplerCall& c) {
  const SamplerDesc& d = c.desc;
  std::string out = "createSampler " + str(c.sampler) + " filter=" + filterName(d.minFilter) + "," +
                    filterName(d.magFilter) + "," + filterName(d.mipFilter) +
                    " address=" + addressName(d.addressU) + "," + addressName(d.addressV);
  if (d.addressU == AddressMode::ClampToBorder || d.addressV == AddressMode::ClampToBorder)
    out += std::string(" border=") + borderName(d.border);
  if (d.compareEnable) out += std::string(" compare=") + compareName(d.compare);
  if (d.maxAnisotropy != 1.0f) out += " anisotropy=" + fnum(d.maxAnisotropy);
  return out;
}

std::string line(const CreateShaderCall& c) {
  return "createShader " + str(c.shader) + " " + shaderStageName(c.desc.stage) +
         " glslBytes=" + num(uint64_t(c.desc.glsl.size())) +
         " spirvWords=" + num(uint64_t(c.desc.spirv.size()));
}

std::string line(const CreateGraphicsPipelineCall& c) {
  std::string out = "createGraphicsPipeline " + str(c.pipeline) + " vs=" + str(c.vertexShader) +
                    " fs=" + str(c.fragmentShader) + " colors=[";
  for (size_t i = 0; i < c.desc.colorFormats.size(); ++i)
    out += (i ? " " : "") + std::string(formatName(c.desc.colorFormats[i]));
  out += "]";
  if (c.desc.depthFormat != Format::Undefined) out += std::string(" depth=") + formatName(c.desc.depthFormat);
  out += " " + bindingsString(c.desc.bindings);
  if (!c.desc.vertexBuffers.empty()) out += " vertexBuffers=" + num(uint64_t(c.desc.vertexBuffers.size()));
  return out;
}

std::string line(const CreateComputePipelineCall& c) {
  return "createComputePipeline " + str(c.pipeline) + " cs=" + str(c.computeShader) + " " +
         bindingsString(c.desc.bindings);
}

std::string line(const CreateTimestampPoolCall& c) {
  return "createTimestampPool " + str(c.pool) + " count=" + num(uint64_t(c.count));
}

std::string line(const DestroyBufferCall& c) {
  return "destroyBuffer " + str(c.buffer);
}
std::string line(const DestroyTextureCall& c) {
  return "destroyTexture " + str(c.texture);
}
std::string line(const DestroySamplerCall& c) {
  return "destroySampler " + str(c.sampler);
}
std::string line(const DestroyShaderCall& c) {
  return "destroyShader " + str(c.shader);
}
std::string line(const DestroyPipelineCall& c) {
  return "destroyPipeline " + str(c.pipeline);
}
std::string line(const DestroyTimestampPoolCall& c) {
  return "destroyTimestampPool " + str(c.pool);
}

std::string line(const WriteBufferCall& c) {
  return "writeBuffer " + str(c.buffer) + " offset=" + num(c.offset) + " bytes=" + num(c.size);
}
std::string line(const WriteTextureCall& c) {
  return "writeTexture " + str(c.texture) + " mip=" + num(uint64_t(c.mipLevel)) + " bytes=" + num(c.size);
}
std::string line(const CreateCommandListCall& c) {
  return "createCommandList list#" + num(uint64_t(c.list));
}
std::string line(const SubmitCall& c) {
  return "submit list#" + num(uint64_t(c.list));
}
std::string line(const WaitIdleCall&) {
  return "waitIdle";
}
std::string line(const ReadBufferCall& c) {
  return "readBuffer " + str(c.buffer) + " offset=" + num(c.offset) + " bytes=" + num(c.size);
}
std::string line(const ReadTimestampsCall& c) {
  return "readTimestamps " + str(c.pool) + " first=" + num(uint64_t(c.first)) +
         " count=" + num(uint64_t(c.count));
}

std::string line(const BeginRenderPassCall& c) {
  std::string out = "beginRenderPass";
  if (!c.desc.debugName.empty()) out += " \"" + c.desc.debugName + "\"";
  for (size_t i = 0; i < c.desc.colors.size(); ++i) {
    const ColorAttachment& a = c.desc.colors[i];
    out +=
        " color" + num(uint64_t(i)) + "=" + (i < c.colorTextures.size() ? str(c.colorTextures[i]) : "null");
    if (a.mipLevel != 0) out += " mip=" + num(uint64_t(a.mipLevel));
    out += std::string(" ") + loadName(a.load);
    if (a.load == LoadOp::Clear)
      out += "(" + fnum(a.clearColor[0]) + "," + fnum(a.clearColor[1]) + "," + fnum(a.clearColor[2]) + "," +
             fnum(a.clearColor[3]) + ")";
    out += std::string(" ") + storeName(a.store);
  }
  const DepthAttachment& d = c.desc.depth;
  if (!d.texture.isNull()) {
    out += " depth=" + str(c.depthTexture) + " " + loadName(d.load);
    if (d.load == LoadOp::Clear) out += "(" + fnum(d.clearDepth) + ")";
    out += std::string(" ") + storeName(d.store);
  }
  return out;
}
std::string line(const EndRenderPassCall&) {
  return "endRenderPass";
}
std::string line(const SetViewportCall& c) {
  const Viewport& v = c.viewport;
  return "setViewport " + fnum(v.x) + "," + fnum(v.y) + " " + fnum(v.width) + "x" + fnum(v.height) +
         " depth=" + fnum(v.minDepth) + ".." + fnum(v.maxDepth);
}
std::string line(const SetScissorCall& c) {
  const Rect& r = c.rect;
  return "setScissor " + std::to_string(r.x) + "," + std::to_string(r.y) + " " + num(uint64_t(r.width)) +
         "x" + num(uint64_t(r.height));
}
std::string line(const BindPipelineCall& c) {
  return "bindPipeline " + str(c.pipeline);
}
std::string line(const BindVertexBufferCall& c) {
  return "bindVertexBuffer slot=" + num(uint64_t(c.slot)) + " " + str(c.buffer) + " offset=" + num(c.offset);
}
std::string line(const BindIndexBufferCall& c) {
  return "bindIndexBuffer " + str(c.buffer) + (c.type == IndexType::UInt16 ? " UInt16" : " UInt32") +
         " offset=" + num(c.offset);
}
std::string rangeString(uint64_t offset, uint64_t size) {
  return " offset=" + num(offset) + " size=" + (size ? num(size) : std::string("whole"));
}
std::string line(const BindUniformBufferCall& c) {
  return "bindUniformBuffer binding=" + num(uint64_t(c.binding)) + " " + str(c.buffer) +
         rangeString(c.offset, c.size);
}
std::string line(const BindStorageBufferCall& c) {
  return "bindStorageBuffer binding=" + num(uint64_t(c.binding)) + " " + str(c.buffer) +
         rangeString(c.offset, c.size);
}
std::string line(const BindTextureCall& c) {
  return "bindTexture binding=" + num(uint64_t(c.binding)) + " " + str(c.texture) +
         " sampler=" + str(c.sampler);
}
std::string line(const BindStorageTextureCall& c) {
  return "bindStorageTexture binding=" + num(uint64_t(c.binding)) + " " + str(c.texture) +
         " mip=" + num(uint64_t(c.mipLevel));
}
std::string line(const PushUniformsCall& c) {
  return "pushUniforms binding=" + num(uint64_t(c.binding)) + " bytes=" + num(uint64_t(c.data.size()));
}
std::string line(const DrawCall& c) {
  return "draw vertexCount=" + num(uint64_t(c.vertexCount)) +
         " instanceCount=" + num(uint64_t(c.instanceCount)) + " firstVertex=" + num(uint64_t(c.firstVertex)) +
         " firstInstance=" + num(uint64_t(c.firstInstance));
}
std::string line(const DrawIndexedCall& c) {
  return "drawIndexed indexCount=" + num(uint64_t(c.indexCount)) +
         " instanceCount=" + num(uint64_t(c.instanceCount)) + " firstIndex=" + num(uint64_t(c.firstIndex)) +
         " vertexOffset=" + std::to_string(c.vertexOffset) +
         " firstInstance=" + num(uint64_t(c.firstInstance));
}
std::string line(const DispatchCall& c) {
  return "dispatch " + num(uint64_t(c.groupsX)) + "x" + num(uint64_t(c.groupsY)) + "x" +
         num(uint64_t(c.groupsZ));
}
std::string line(const CopyBufferCall& c) {
  return "copyBuffer " + str(c.src) + " offset=" + num(c.srcOffset) + " -> " + str(c.dst) +
         " offset=" + num(c.dstOffset) + " size=" + num(c.size);
}
std::string line(const UpdateBufferCall& c) {
  return "updateBuffer " + str(c.dst) + " offset=" + num(c.offset) + " size=" + num(uint64_t(c.data.size()));
}
std::string line(const CopyTextureToBufferCall& c) {
  return "copyTextureToBuffer " + str(c.src) + " mip=" + num(uint64_t(c.mipLevel)) + " -> " + str(c.dst) +
         " offset=" + num(c.dstOffset);
}
std::string line(const CopyTextureCall& c) {
  return "copyTexture " + str(c.src) + " -> " + str(c.dst);
}
std::string line(const TransitionTextureCall& c) {
  return "transition " + str(c.texture) + " " + resourceStateName(c.state);
}
std::string line(const TransitionBufferCall& c) {
  return "transition " + str(c.buffer) + " " + resourceStateName(c.state);
}
std::string line(const WriteTimestampCall& c) {
  return "writeTimestamp " + str(c.pool) + " index=" + num(uint64_t(c.index));
}
std::string line(const BeginDebugLabelCall& c) {
  return "beginDebugLabel \"" + c.label + "\"";
}
std::string line(const EndDebugLabelCall&) {
  return "endDebugLabel";
}

}  // namespace

bool isCommandCall(const RecordedCall& call) {
  return std::visit(
      [](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        // Device calls that carry a list id (createCommandList, submit) name it rather than record into it.
        return requires {
          c.list;
        }
        &&!std::is_same_v<T, CreateCommandListCall> && !std::is_same_v<T, SubmitCall>;
      },
      call);
}

std::string toString(const RecordedCall& call) {
  const bool command = isCommandCall(call);
  return std::visit(
      [command](const auto& c) {
        std::string out;
        if constexpr (requires { c.list; })
          if (command) out = "list#" + num(uint64_t(c.list)) + " ";
        out += line(c);
        if constexpr (requires { c.error; }) out += errorSuffix(c.error);
        return out;
      },
      call);
}

std::string textureUsageString(TextureUsage usage) {
  return flagString(usage, {{TextureUsage::Sampled, "Sampled"},
                            {TextureUsage::Storage, "Storage"},
                            {TextureUsage::RenderTarget, "RenderTarget"},
                            {TextureUsage::DepthTarget, "DepthTarget"},
                            {TextureUsage::CopySrc, "CopySrc"},
                            {TextureUsage::CopyDst, "CopyDst"}});
}

std::string bufferUsageString(BufferUsage usage) {
  return flagString(usage, {{BufferUsage::Vertex, "Vertex"},
                            {BufferUsage::Index, "Index"},
                            {BufferUsage::Uniform, "Uniform"},
                            {BufferUsage::Storage, "Storage"},
                            {BufferUsage::CopySrc, "CopySrc"},
                            {BufferUsage::CopyDst, "CopyDst"},
                            {BufferUsage::Readback, "Readback"}});
}

}  // namespace dermis::rhi::mock
