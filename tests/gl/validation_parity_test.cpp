// One fault table, run over the mock and over a GL device: every fault is refused with the same message id
// and the same error code on both, so what the mock's unit tests assert about usage errors is what the real
// backends enforce. Each case makes exactly one mistake on objects that are otherwise valid (resources are
// transitioned as the mock's state tracking wants), so the first error it meets is the one under test.
#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "checked_gl_device.h"
#include "dermis/rhi/mock/mock_device.h"
#include "dermis/rhi/rhi.h"

namespace dermis::test {
namespace {

using namespace rhi;
using rhi::MessageId;  // not dermis::MessageId, the plugin's ids

constexpr const char* kVertexSource = R"(#version 450
layout(location = 0) in vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
)";
constexpr const char* kFragmentSource = R"(#version 450
layout(std140, binding = 0) uniform Block { vec4 color; };
layout(binding = 1) uniform sampler2D image;
layout(location = 0) out vec4 outColor;
void main() { outColor = color * texture(image, vec2(0.5)); }
)";
constexpr const char* kComputeSource = R"(#version 450
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { uint value; };
void main() { value = 7u; }
)";

// What one fault produced: the message id and error code of the first error, or none when it succeeded.
struct Outcome {
  bool failed = false;
  uint32_t id = 0;
  ErrorCode code = ErrorCode::Backend;
  std::string message;
  friend bool operator==(const Outcome& a, const Outcome& b) {
    return a.failed == b.failed && (!a.failed || (a.id == b.id && a.code == b.code));
  }
};

Outcome outcomeOf(const Status& status) {
  if (status.ok()) return {};
  return {true, status.error().id, status.error().code, status.error().message};
}

std::string describe(const Outcome& outcome) {
  if (!outcome.failed) return "succeeded";
  return "id " + std::to_string(outcome.id) + " code " + errorCodeName(outcome.code) + ": " + outcome.message;
}

// Valid objects every case may use, created on the device under test.
struct Objects {
  TextureHandle target;        // 16x16 RGBA8, RenderTarget | Sampled | CopySrc
  TextureHandle image;         // 16x16 RGBA8, Sampled | CopySrc | CopyDst
  TextureHandle storageImage;  // 16x16 RGBA8, Storage
  BufferHandle vertices;       // Vertex, 36 bytes
  BufferHandle indices;        // Index, 12 bytes
  BufferHandle uniforms;       // Uniform, 256 bytes
  BufferHandle storage;        // Storage | CopySrc | CopyDst, 64 bytes
  BufferHandle src;            // CopySrc, 64 bytes
  BufferHandle dst;            // CopyDst | Readback, 64 bytes
  SamplerHandle sampler;
  ShaderHandle vertex, fragment, compute;
  PipelineHandle draw;      // RGBA8, uniform buffer 0, sampled texture 1, one vertex buffer
  PipelineHandle dispatch;  // storage buffer 0
  QueryPoolHandle pool;     // 2 timestamps
};

template <class T>
T valueOr(Result<T> result, std::vector<std::string>& errors) {
  if (result.ok()) return result.value();
  errors.push_back(result.error().describe());
  return T{};
}

Objects createObjects(Device& device, std::vector<std::string>& errors) {
  Objects o;
  auto texture = [&](TextureUsage usage, const char* name) {
    return valueOr(device.createTexture({16, 16, 1, Format::RGBA8, usage, name}), errors);
  };
  auto buffer = [&](uint64_t size, BufferUsage usage, const char* name) {
    return valueOr(device.createBuffer({size, usage, name}), errors);
  };
  o.target = texture(TextureUsage::RenderTarget | TextureUsage::Sampled | TextureUsage::CopySrc, "target");
  o.image = texture(TextureUsage::Sampled | TextureUsage::CopySrc | TextureUsage::CopyDst, "image");
  o.storageImage = texture(TextureUsage::Storage, "storage image");
  o.vertices = buffer(36, BufferUsage::Vertex, "vertices");
  o.indices = buffer(12, BufferUsage::Index, "indices");
  o.uniforms = buffer(256, BufferUsage::Uniform, "uniforms");
  o.storage = buffer(64, BufferUsage::Storage | BufferUsage::CopySrc | BufferUsage::CopyDst, "storage");
  o.src = buffer(64, BufferUsage::CopySrc, "src");
  o.dst = buffer(64, BufferUsage::CopyDst | BufferUsage::Readback, "dst");
  o.sampler = valueOr(device.createSampler({}), errors);
  o.vertex =
      valueOr(device.createShader({ShaderStage::Vertex, "parity.vert", kVertexSource, {}, {}}), errors);
  o.fragment =
      valueOr(device.createShader({ShaderStage::Fragment, "parity.frag", kFragmentSource, {}, {}}), errors);
  o.compute =
      valueOr(device.createShader({ShaderStage::Compute, "parity.comp", kComputeSource, {}, {}}), errors);
  GraphicsPipelineDesc draw;
  draw.vertexShader = o.vertex;
  draw.fragmentShader = o.fragment;
  draw.vertexBuffers = {{12, false}};
  draw.vertexAttributes = {{0, 0, VertexFormat::Float3, 0}};
  draw.colorFormats = {Format::RGBA8};
  draw.bindings = {{0, BindingType::UniformBuffer}, {1, BindingType::SampledTexture}};
  draw.debugName = "draw";
  o.draw = valueOr(device.createGraphicsPipeline(draw), errors);
  o.dispatch = valueOr(
      device.createComputePipeline({o.compute, {{0, BindingType::StorageBuffer}}, "dispatch"}), errors);
  o.pool = valueOr(device.createTimestampPool(2), errors);
  return o;
}

RenderPassDesc passOn(TextureHandle target) {
  RenderPassDesc desc;
  desc.colors.push_back({target});
  return desc;
}

// Binds everything the draw pipeline reads and opens a pass on the target (transitioned for the mock).
void beginDrawing(CommandList& list, const Objects& o) {
  list.transition(o.target, ResourceState::RenderTarget);
  list.transition(o.image, ResourceState::ShaderRead);
  list.transition(o.vertices, ResourceState::VertexBuffer);
  list.transition(o.uniforms, ResourceState::UniformBuffer);
  list.beginRenderPass(passOn(o.target));
}

void bindDrawInputs(CommandList& list, const Objects& o) {
  list.bindPipeline(o.draw);
  list.bindVertexBuffer(0, o.vertices);
  list.bindUniformBuffer(0, o.uniforms);
  list.bindTexture(1, o.image, o.sampler);
}

using Fault = std::function<Status(Device&, const Objects&)>;

struct FaultCase {
  const char* name;
  MessageId id;
  ErrorCode code;
  Fault fault;
};

// A record-time fault: records, then submits; status() and submit() must agree.
Fault recording(std::function<void(CommandList&, const Objects&)> record) {
  return [record](Device& device, const Objects& o) -> Status {
    auto list = device.createCommandList();
    if (!list.ok()) return list.error();
    record(*list.value(), o);
    const Status recorded = list.value()->status();
    const Status submitted = device.submit(*list.value());
    if (outcomeOf(recorded) != outcomeOf(submitted) && !recorded.ok())
      return makeError(ErrorCode::Backend, MessageId::None,
                       "status() and submit() disagree: " + recorded.error().describe() + " / " +
                           (submitted.ok() ? std::string("ok") : submitted.error().describe()));
    return submitted;
  };
}

template <class T>
Status statusOf(const Result<T>& r) {
  return r.ok() ? okStatus() : Status(r.error());
}

std::vector<FaultCase> creationFaults() {
  return {
      {"buffer of size 0", MessageId::BufferZeroSize, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(d.createBuffer({0, BufferUsage::Uniform, "b"}));
       }},
      {"buffer without usage", MessageId::BufferNoUsage, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(d.createBuffer({16, BufferUsage::None, "b"}));
       }},
      {"initial data of another size", MessageId::BufferInitialDataSize, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         const std::vector<std::byte> data(8);
         return statusOf(d.createBuffer({16, BufferUsage::Uniform, "b"}, data));
       }},
      {"texture of size 0", MessageId::TextureZeroSize, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(d.createTexture({0, 4, 1, Format::RGBA8, TextureUsage::Sampled, "t"}));
       }},
      {"texture without usage", MessageId::TextureNoUsage, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(d.createTexture({4, 4, 1, Format::RGBA8, TextureUsage::None, "t"}));
       }},
      {"texture beyond the size limit", MessageId::TextureTooLarge, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(
             d.createTexture({d.info().maxTextureSize + 1, 4, 1, Format::RGBA8, TextureUsage::Sampled, "t"}));
       }},
      {"more mips than the size has", MessageId::TextureBadMip, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(d.createTexture({4, 4, 4, Format::RGBA8, TextureUsage::Sampled, "t"}));
       }},
      {"sRGB storage image", MessageId::TextureFormatUsage, ErrorCode::UnsupportedFormat,
       [](Device& d, const Objects&) {
         return statusOf(d.createTexture({4, 4, 1, Format::RGBA8_SRGB, TextureUsage::Storage, "t"}));
       }},
      {"shader without source", MessageId::ShaderEmpty, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(d.createShader({ShaderStage::Vertex, "s", "", {}, {}}));
       }},
      {"fragment shader in the vertex slot", MessageId::ShaderWrongStage, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         GraphicsPipelineDesc desc;
         desc.vertexShader = o.fragment;
         desc.fragmentShader = o.fragment;
         desc.colorFormats = {Format::RGBA8};
         return statusOf(d.createGraphicsPipeline(desc));
       }},
      {"binding declared twice", MessageId::PipelineBindingConflict, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         return statusOf(d.createComputePipeline(
             {o.compute, {{0, BindingType::StorageBuffer}, {0, BindingType::UniformBuffer}}, "p"}));
       }},
      {"null compute shader", MessageId::HandleNull, ErrorCode::InvalidHandle,
       [](Device& d, const Objects&) {
         return statusOf(d.createComputePipeline({ShaderHandle{}, {}, "p"}));
       }},
      {"BC5 texture of partial blocks", MessageId::TextureBlockAlignment, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) {
         return statusOf(d.createTexture({6, 6, 1, Format::BC5, TextureUsage::Sampled, "t"}));
       }},
      {"empty timestamp pool", MessageId::QueryPoolInvalid, ErrorCode::InvalidArgument,
       [](Device& d, const Objects&) { return statusOf(d.createTimestampPool(0)); }},
  };
}

std::vector<FaultCase> transferFaults() {
  return {
      {"writeBuffer past the end", MessageId::BufferOutOfRange, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) { return d.writeBuffer(o.uniforms, 250, std::vector<std::byte>(8)); }},
      {"writeTexture of the wrong size", MessageId::TextureUploadSize, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) { return d.writeTexture(o.image, 0, std::vector<std::byte>(8)); }},
      {"writeBuffer on a destroyed buffer", MessageId::HandleStale, ErrorCode::InvalidHandle,
       [](Device& d, const Objects&) {
         auto buffer = d.createBuffer({16, BufferUsage::Uniform, "gone"});
         if (!buffer.ok()) return Status(buffer.error());
         d.destroy(buffer.value());
         return d.writeBuffer(buffer.value(), 0, std::vector<std::byte>(4));
       }},
  };
}

std::vector<FaultCase> passFaults() {
  return {
      {"draw without a pipeline", MessageId::CmdDrawWithoutPipeline, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         l.draw(3);
         l.endRenderPass();
       })},
      {"draw outside a render pass", MessageId::CmdDrawOutsideRenderPass, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.image, ResourceState::ShaderRead);
         l.transition(o.vertices, ResourceState::VertexBuffer);
         l.transition(o.uniforms, ResourceState::UniformBuffer);
         bindDrawInputs(l, o);
         l.draw(3);
       })},
      {"nested render pass", MessageId::CmdNestedRenderPass, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         l.beginRenderPass(passOn(o.target));
       })},
      {"endRenderPass without a pass", MessageId::CmdEndWithoutBegin, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects&) { l.endRenderPass(); })},
      {"pass left open", MessageId::CmdUnclosedRenderPass, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) { beginDrawing(l, o); })},
      {"pass without attachments", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects&) { l.beginRenderPass({}); })},
      {"attachment mip beyond its levels", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.target, ResourceState::RenderTarget);
         RenderPassDesc pass;
         pass.colors.push_back({o.target, 3});
         l.beginRenderPass(pass);
       })},
      {"attachments of two sizes", MessageId::CmdAttachmentSizeMismatch, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         auto small = d.createTexture({8, 8, 1, Format::RGBA8, TextureUsage::RenderTarget, "small"});
         if (!small.ok()) return Status(small.error());
         return recording([&](CommandList& l, const Objects&) {
           l.transition(o.target, ResourceState::RenderTarget);
           l.transition(small.value(), ResourceState::RenderTarget);
           RenderPassDesc pass = passOn(o.target);
           pass.colors.push_back({small.value()});
           l.beginRenderPass(pass);
         })(d, o);
       }},
      {"attachment without RenderTarget usage", MessageId::CmdWrongUsage, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.image, ResourceState::RenderTarget);
         l.beginRenderPass(passOn(o.image));
       })},
      {"pipeline of other attachment formats", MessageId::CmdAttachmentFormatMismatch,
       ErrorCode::InvalidUsage,
       [](Device& d, const Objects& o) {
         auto hdr = d.createTexture({16, 16, 1, Format::RGBA16F, TextureUsage::RenderTarget, "hdr"});
         if (!hdr.ok()) return Status(hdr.error());
         return recording([&](CommandList& l, const Objects&) {
           l.transition(hdr.value(), ResourceState::RenderTarget);
           l.transition(o.image, ResourceState::ShaderRead);
           l.transition(o.vertices, ResourceState::VertexBuffer);
           l.transition(o.uniforms, ResourceState::UniformBuffer);
           l.beginRenderPass(passOn(hdr.value()));
           bindDrawInputs(l, o);
           l.draw(3);
         })(d, o);
       }},
      {"sampling the pass's own attachment", MessageId::CmdSampledWhileTarget, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         bindDrawInputs(l, o);
         l.bindTexture(1, o.target, o.sampler);
         l.draw(3);
       })},
      {"nothing bound at a declared binding", MessageId::CmdMissingBinding, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         l.bindPipeline(o.draw);
         l.bindVertexBuffer(0, o.vertices);
         l.bindUniformBuffer(0, o.uniforms);
         l.draw(3);
       })},
      {"a buffer where a texture is declared", MessageId::CmdBindingTypeMismatch, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         bindDrawInputs(l, o);
         l.bindUniformBuffer(1, o.uniforms);
         l.draw(3);
       })},
      {"no vertex buffer", MessageId::CmdMissingVertexBuffer, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         l.bindPipeline(o.draw);
         l.bindUniformBuffer(0, o.uniforms);
         l.bindTexture(1, o.image, o.sampler);
         l.draw(3);
       })},
      {"drawIndexed without an index buffer", MessageId::CmdMissingIndexBuffer, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         bindDrawInputs(l, o);
         l.drawIndexed(3);
       })},
      {"vertex buffer without Vertex usage", MessageId::CmdWrongUsage, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) { l.bindVertexBuffer(0, o.uniforms); })},
      {"uniform buffer offset unaligned", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.bindUniformBuffer(0, o.uniforms, 4, 16); })},
      {"push uniforms beyond 4 KiB", MessageId::CmdUniformTooLarge, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects&) { l.pushUniforms(0, std::vector<std::byte>(4097)); })},
      {"endDebugLabel without a label", MessageId::CmdUnbalancedDebugLabel, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects&) { l.endDebugLabel(); })},
  };
}

std::vector<FaultCase> bindingFaults() {
  return {
      {"index buffer offset past the end", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording(
           [](CommandList& l, const Objects& o) { l.bindIndexBuffer(o.indices, IndexType::UInt16, 12); })},
      {"index buffer offset unaligned", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording(
           [](CommandList& l, const Objects& o) { l.bindIndexBuffer(o.indices, IndexType::UInt32, 2); })},
      {"vertex buffer offset past the end", MessageId::BufferOutOfRange, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.bindVertexBuffer(0, o.vertices, 36); })},
      {"uniform range beyond the buffer", MessageId::BufferOutOfRange, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.bindUniformBuffer(0, o.uniforms, 0, 512); })},
      {"null texture in a command", MessageId::CmdUseAfterDestroy, ErrorCode::InvalidHandle,
       recording([](CommandList& l, const Objects& o) { l.bindTexture(1, TextureHandle{}, o.sampler); })},
      {"never-issued handle in a command", MessageId::CmdUseAfterDestroy, ErrorCode::InvalidHandle,
       recording([](CommandList& l, const Objects&) {
         l.transition(BufferHandle{42, 1}, ResourceState::CopySrc);
       })},
      {"destroyed pipeline bound", MessageId::CmdUseAfterDestroy, ErrorCode::InvalidHandle,
       [](Device& d, const Objects& o) {
         auto pipeline = d.createComputePipeline({o.compute, {{0, BindingType::StorageBuffer}}, "gone"});
         if (!pipeline.ok()) return Status(pipeline.error());
         d.destroy(pipeline.value());
         return recording([&](CommandList& l, const Objects&) { l.bindPipeline(pipeline.value()); })(d, o);
       }},
      {"storage image mip beyond its levels", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.bindStorageTexture(0, o.storageImage, 2); })},
      {"push uniforms without data", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects&) { l.pushUniforms(0, std::span<const std::byte>()); })},
      {"binding beyond the device's binding points", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.bindUniformBuffer(4096, o.uniforms); })},
      {"vertex slot beyond the device's", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.bindVertexBuffer(64, o.vertices); })},
  };
}

std::vector<FaultCase> workFaults() {
  return {
      {"dispatch inside a render pass", MessageId::CmdDispatchInsideRenderPass, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.storage, ResourceState::ShaderWrite);
         beginDrawing(l, o);
         l.bindPipeline(o.dispatch);
         l.bindStorageBuffer(0, o.storage);
         l.dispatch(1);
       })},
      {"dispatch without a pipeline", MessageId::CmdDispatchWithoutPipeline, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects&) { l.dispatch(1); })},
      {"dispatch with a graphics pipeline", MessageId::CmdPipelineKindMismatch, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         l.bindPipeline(o.draw);
         l.dispatch(1);
       })},
      {"copy inside a render pass", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.src, ResourceState::CopySrc);
         l.transition(o.dst, ResourceState::CopyDst);
         beginDrawing(l, o);
         l.copyBuffer(o.src, 0, o.dst, 0, 8);
       })},
      {"update inside a render pass", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.dst, ResourceState::CopyDst);
         beginDrawing(l, o);
         l.updateBuffer(o.dst, 0, std::vector<std::byte>(4));
       })},
      {"copy out of range", MessageId::CmdCopyOutOfRange, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.src, ResourceState::CopySrc);
         l.transition(o.dst, ResourceState::CopyDst);
         l.copyBuffer(o.src, 32, o.dst, 0, 64);
       })},
      {"copy from a buffer without CopySrc", MessageId::CmdWrongUsage, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.dst, ResourceState::CopySrc);
         l.transition(o.storage, ResourceState::CopyDst);
         l.copyBuffer(o.dst, 0, o.storage, 0, 8);
       })},
      {"overlapping copy within a buffer", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.storage, ResourceState::CopySrc);
         l.copyBuffer(o.storage, 0, o.storage, 8, 16);
       })},
      {"update beyond 64 KiB", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.dst, ResourceState::CopyDst);
         l.updateBuffer(o.dst, 0, std::vector<std::byte>(CommandList::kMaxUpdateBufferBytes + 1));
       })},
      {"texture copied onto itself", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.copyTexture(o.image, o.image); })},
      {"texture copy across formats", MessageId::CmdFormatMismatch, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         auto other = d.createTexture({16, 16, 1, Format::RGBA16F, TextureUsage::CopyDst, "other"});
         if (!other.ok()) return Status(other.error());
         return recording([&](CommandList& l, const Objects&) {
           l.transition(o.image, ResourceState::CopySrc);
           l.transition(other.value(), ResourceState::CopyDst);
           l.copyTexture(o.image, other.value());
         })(d, o);
       }},
      {"texture copy across sizes", MessageId::CmdCopyOutOfRange, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         auto other = d.createTexture({8, 8, 1, Format::RGBA8, TextureUsage::CopyDst, "other"});
         if (!other.ok()) return Status(other.error());
         return recording([&](CommandList& l, const Objects&) {
           l.transition(o.image, ResourceState::CopySrc);
           l.transition(other.value(), ResourceState::CopyDst);
           l.copyTexture(o.image, other.value());
         })(d, o);
       }},
      {"texture read back from a missing mip", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.image, ResourceState::CopySrc);
         l.transition(o.dst, ResourceState::CopyDst);
         l.copyTextureToBuffer(o.image, 4, o.dst, 0);
       })},
      {"texture read back into a small buffer", MessageId::CmdCopyOutOfRange, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.image, ResourceState::CopySrc);
         l.transition(o.dst, ResourceState::CopyDst);
         l.copyTextureToBuffer(o.image, 0, o.dst, 0);
       })},
      {"dispatch beyond the group count limit", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.storage, ResourceState::ShaderWrite);
         l.bindPipeline(o.dispatch);
         l.bindStorageBuffer(0, o.storage);
         l.dispatch(1u << 31);
       })},
      {"timestamp beyond the pool", MessageId::CmdQueryOutOfRange, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.writeTimestamp(o.pool, 2); })},
  };
}

std::vector<FaultCase> labelAndUsageFaults() {
  return {
      {"labels nested beyond the stack", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects&) {
         for (int i = 0; i < 100; ++i) l.beginDebugLabel("deep");
       })},
      {"endDebugLabel closing a label opened before the pass", MessageId::CmdUnbalancedDebugLabel,
       ErrorCode::InvalidUsage, recording([](CommandList& l, const Objects& o) {
         l.beginDebugLabel("outer");
         beginDrawing(l, o);
         l.endDebugLabel();
       })},
      {"endRenderPass with a label of the pass open", MessageId::CmdUnbalancedDebugLabel,
       ErrorCode::InvalidUsage, recording([](CommandList& l, const Objects& o) {
         beginDrawing(l, o);
         l.beginDebugLabel("inner");
         l.endRenderPass();
       })},
      {"label left open", MessageId::CmdUnbalancedDebugLabel, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects&) { l.beginDebugLabel("open"); })},
      {"texture put in a buffer state", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording(
           [](CommandList& l, const Objects& o) { l.transition(o.image, ResourceState::VertexBuffer); })},
      {"buffer put in a texture state", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) { l.transition(o.src, ResourceState::RenderTarget); })},
      {"negative viewport", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects&) {
         l.setViewport({0, 0, -1, 4});
       })},
      {"storage buffer without Storage usage", MessageId::CmdWrongUsage, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) { l.bindStorageBuffer(0, o.uniforms); })},
      {"sampled texture without Sampled usage", MessageId::CmdWrongUsage, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) { l.bindTexture(1, o.storageImage, o.sampler); })},
      {"storage image without Storage usage", MessageId::CmdWrongUsage, ErrorCode::InvalidUsage,
       recording([](CommandList& l, const Objects& o) { l.bindStorageTexture(0, o.image); })},
      {"texture copy across mip counts", MessageId::CmdCopyOutOfRange, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         auto other = d.createTexture({16, 16, 2, Format::RGBA8, TextureUsage::CopyDst, "other"});
         if (!other.ok()) return Status(other.error());
         return recording([&](CommandList& l, const Objects&) {
           l.transition(o.image, ResourceState::CopySrc);
           l.transition(other.value(), ResourceState::CopyDst);
           l.copyTexture(o.image, other.value());
         })(d, o);
       }},
      {"readBuffer of a buffer without Readback", MessageId::BufferNotReadable, ErrorCode::InvalidUsage,
       [](Device& d, const Objects& o) {
         std::vector<std::byte> out(4);
         return d.readBuffer(o.src, 0, out);
       }},
      {"compute pipeline of a vertex shader", MessageId::ShaderWrongStage, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         return statusOf(d.createComputePipeline({o.vertex, {}, "p"}));
       }},
      {"pipeline of a destroyed shader", MessageId::HandleStale, ErrorCode::InvalidHandle,
       [](Device& d, const Objects&) {
         auto shader = d.createShader({ShaderStage::Compute, "gone.comp", kComputeSource, {}, {}});
         if (!shader.ok()) return Status(shader.error());
         d.destroy(shader.value());
         return statusOf(d.createComputePipeline({shader.value(), {}, "p"}));
       }},
      {"vertex attribute location declared twice", MessageId::PipelineInvalid, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         GraphicsPipelineDesc desc;
         desc.vertexShader = o.vertex;
         desc.fragmentShader = o.fragment;
         desc.vertexBuffers = {{12, false}};
         desc.vertexAttributes = {{0, 0, VertexFormat::Float3, 0}, {0, 0, VertexFormat::Float3, 0}};
         desc.colorFormats = {Format::RGBA8};
         desc.bindings = {{0, BindingType::UniformBuffer}, {1, BindingType::SampledTexture}};
         return statusOf(d.createGraphicsPipeline(desc));
       }},
      {"vertex attribute of a missing buffer slot", MessageId::PipelineInvalid, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         GraphicsPipelineDesc desc;
         desc.vertexShader = o.vertex;
         desc.fragmentShader = o.fragment;
         desc.vertexBuffers = {{12, false}};
         desc.vertexAttributes = {{0, 1, VertexFormat::Float3, 0}};
         desc.colorFormats = {Format::RGBA8};
         desc.bindings = {{0, BindingType::UniformBuffer}, {1, BindingType::SampledTexture}};
         return statusOf(d.createGraphicsPipeline(desc));
       }},
      {"depth attachment of a colour format", MessageId::PipelineInvalid, ErrorCode::InvalidArgument,
       [](Device& d, const Objects& o) {
         GraphicsPipelineDesc desc;
         desc.vertexShader = o.vertex;
         desc.fragmentShader = o.fragment;
         desc.colorFormats = {Format::RGBA8};
         desc.depthFormat = Format::RGBA8;
         return statusOf(d.createGraphicsPipeline(desc));
       }},
      {"copy of 0 bytes", MessageId::CmdBadArgument, ErrorCode::InvalidArgument,
       recording([](CommandList& l, const Objects& o) {
         l.transition(o.src, ResourceState::CopySrc);
         l.transition(o.dst, ResourceState::CopyDst);
         l.copyBuffer(o.src, 0, o.dst, 0, 0);
       })},
  };
}

std::vector<FaultCase> submitFaults() {
  return {
      {"list submitted twice", MessageId::CmdListReused, ErrorCode::InvalidUsage,
       [](Device& d, const Objects&) {
         auto list = d.createCommandList();
         if (!list.ok()) return Status(list.error());
         list.value()->beginDebugLabel("once");
         list.value()->endDebugLabel();
         if (Status first = d.submit(*list.value()); !first.ok()) return first;
         return d.submit(*list.value());
       }},
      {"buffer destroyed after recording", MessageId::CmdUseAfterDestroy, ErrorCode::InvalidHandle,
       [](Device& d, const Objects& o) {
         auto buffer = d.createBuffer({64, BufferUsage::CopyDst, "gone"});
         if (!buffer.ok()) return Status(buffer.error());
         auto list = d.createCommandList();
         if (!list.ok()) return Status(list.error());
         list.value()->transition(o.src, ResourceState::CopySrc);
         list.value()->transition(buffer.value(), ResourceState::CopyDst);
         list.value()->copyBuffer(o.src, 0, buffer.value(), 0, 8);
         d.destroy(buffer.value());
         return d.submit(*list.value());
       }},
  };
}

std::vector<FaultCase> faultTable() {
  std::vector<FaultCase> table;
  for (auto part : {creationFaults, transferFaults, passFaults, bindingFaults, workFaults,
                    labelAndUsageFaults, submitFaults})
    for (FaultCase& c : part()) table.push_back(std::move(c));
  return table;
}

// Runs every case on `device`, in order, each on the objects made once at the start.
std::vector<Outcome> runTable(Device& device, const std::vector<FaultCase>& table) {
  std::vector<std::string> errors;
  const Objects objects = createObjects(device, errors);
  for (const std::string& error : errors)
    ADD_FAILURE() << backendName(device.info().backend) << ": " << error;
  std::vector<Outcome> outcomes;
  for (const FaultCase& c : table) outcomes.push_back(outcomeOf(c.fault(device, objects)));
  if (Status idle = device.waitIdle(); !idle.ok()) ADD_FAILURE() << idle.error().describe();
  return outcomes;
}

TEST(ValidationParity, MockAndGlRefuseEveryFaultAlike) {
  auto gl = createCheckedGlDevice([](const LogMessage&) {});
  ASSERT_TRUE(gl.ok()) << "no headless GL device: " << gl.error().describe();
  mock::MockDeviceDesc mockDesc;
  mockDesc.log = [](const LogMessage&) {};
  auto mockDevice = mock::createMockDevice(mockDesc);

  const std::vector<FaultCase> table = faultTable();
  const std::vector<Outcome> onMock = runTable(*mockDevice, table);
  const std::vector<Outcome> onGl = runTable(*gl.value().device, table);
  ASSERT_EQ(onMock.size(), table.size());
  ASSERT_EQ(onGl.size(), table.size());
  for (size_t i = 0; i < table.size(); ++i) {
    const Outcome expected{true, uint32_t(table[i].id), table[i].code, {}};
    EXPECT_EQ(onMock[i], expected) << table[i].name << " on the mock: " << describe(onMock[i]);
    EXPECT_EQ(onGl[i], expected) << table[i].name << " on GL: " << describe(onGl[i]);
  }
}

}  // namespace
}  // namespace dermis::test
