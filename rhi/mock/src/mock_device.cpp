// Creation and destruction: validate the description, apply injected allocation failures, keep the object
// and account for its memory. Every call is recorded first, so faults can point at it.
#include "dermis/rhi/mock/mock_device.h"

#include <utility>

#include "create_validation.h"
#include "mock_command_list.h"
#include "mock_state.h"

namespace dermis::rhi::mock {
namespace {

uint64_t textureBytes(const TextureDesc& desc) {
  uint64_t total = 0;
  for (uint32_t level = 0; level < desc.mipLevels; ++level)
    total += textureLevelBytes(desc.format, mipExtent(desc.width, level), mipExtent(desc.height, level));
  return total;
}

// Destroys a live object, or reports why the handle names none; null handles are ignored.
template <class H, class Call, class OnErase>
void destroyObject(MockState& state, H handle, const char* call, OnErase&& onErase) {
  const uint64_t seq = state.record(Call{state.ref(handle)});
  if (handle.isNull()) return;
  if (std::optional<Problem> problem = state.handleProblem(handle, call, MessageId::HandleStale)) {
    state.failCall(seq, problem->id, std::move(problem->message));
    return;
  }
  typename std::remove_reference_t<decltype(state.registry<H>())>::Value object;
  state.registry<H>().erase(handle, &object);
  onErase(object);
}

}  // namespace

MockDevice::MockDevice(const MockDeviceDesc& desc) : state_(std::make_shared<MockState>(desc)) {}

MockDevice::~MockDevice() = default;

const DeviceInfo& MockDevice::info() const {
  return state_->info;
}

void MockDevice::setLogCallback(LogCallback callback) {
  state_->log = std::move(callback);
}

Result<BufferHandle> MockDevice::createBuffer(const BufferDesc& desc,
                                              std::span<const std::byte> initialData) {
  MockState& s = *state_;
  const uint64_t seq = s.record(CreateBufferCall{desc, initialData.size(), {{}, desc.debugName}});
  if (s.lost) return s.failLost(seq, "createBuffer");
  if (Check problem = checkBufferDesc(desc, initialData.size()))
    return s.failCall(seq, problem->id, std::move(problem->message));
  if (MessageId failure = s.allocationFailure(desc.size); failure != MessageId::None)
    return s.failCall(seq, failure,
                      creationSubject("createBuffer", desc.debugName) + ": out of device memory");
  BufferRecord record{desc, {}};
  record.bytes.assign(initialData.begin(), initialData.end());
  const BufferHandle handle = s.buffers.insert(std::move(record), desc.debugName);
  s.addBytes(0, desc.size);
  s.callAt<CreateBufferCall>(seq)->buffer.handle = handle;
  return handle;
}

Result<TextureHandle> MockDevice::createTexture(const TextureDesc& desc) {
  MockState& s = *state_;
  const uint64_t seq = s.record(CreateTextureCall{desc, {{}, desc.debugName}});
  if (s.lost) return s.failLost(seq, "createTexture");
  if (Check problem = checkTextureDesc(desc, s.info))
    return s.failCall(seq, problem->id, std::move(problem->message));
  const uint64_t bytes = textureBytes(desc);
  if (MessageId failure = s.allocationFailure(bytes); failure != MessageId::None)
    return s.failCall(seq, failure,
                      creationSubject("createTexture", desc.debugName) + ": out of device memory");
  TextureRecord record;
  record.desc = desc;
  record.bytes = bytes;
  const TextureHandle handle = s.textures.insert(std::move(record), desc.debugName);
  s.addBytes(bytes, 0);
  s.callAt<CreateTextureCall>(seq)->texture.handle = handle;
  return handle;
}

Result<SamplerHandle> MockDevice::createSampler(const SamplerDesc& desc) {
  MockState& s = *state_;
  const uint64_t seq = s.record(CreateSamplerCall{desc, {{}, desc.debugName}});
  if (s.lost) return s.failLost(seq, "createSampler");
  if (Check problem = checkSamplerDesc(desc))
    return s.failCall(seq, problem->id, std::move(problem->message));
  const SamplerHandle handle = s.samplers.insert(SamplerRecord{desc}, desc.debugName);
  s.callAt<CreateSamplerCall>(seq)->sampler.handle = handle;
  return handle;
}

Result<ShaderHandle> MockDevice::createShader(const ShaderDesc& desc) {
  MockState& s = *state_;
  const uint64_t seq = s.record(CreateShaderCall{desc, {{}, desc.name}});
  if (s.lost) return s.failLost(seq, "createShader");
  if (Check problem = checkShaderDesc(desc)) return s.failCall(seq, problem->id, std::move(problem->message));
  const ShaderHandle handle = s.shaders.insert(ShaderRecord{desc.stage}, desc.name);
  s.callAt<CreateShaderCall>(seq)->shader.handle = handle;
  return handle;
}

Result<PipelineHandle> MockDevice::createGraphicsPipeline(const GraphicsPipelineDesc& desc) {
  MockState& s = *state_;
  const uint64_t seq = s.record(CreateGraphicsPipelineCall{
      desc, s.ref(desc.vertexShader), s.ref(desc.fragmentShader), {{}, desc.debugName}});
  if (s.lost) return s.failLost(seq, "createGraphicsPipeline");
  if (Check problem = checkGraphicsPipelineDesc(desc, s))
    return s.failCall(seq, problem->id, std::move(problem->message));
  PipelineRecord record{PipelineKind::Graphics, desc.bindings, desc.colorFormats, desc.depthFormat,
                        desc.vertexBuffers.size()};
  const PipelineHandle handle = s.pipelines.insert(std::move(record), desc.debugName);
  s.callAt<CreateGraphicsPipelineCall>(seq)->pipeline.handle = handle;
  return handle;
}

Result<PipelineHandle> MockDevice::createComputePipeline(const ComputePipelineDesc& desc) {
  MockState& s = *state_;
  const uint64_t seq =
      s.record(CreateComputePipelineCall{desc, s.ref(desc.computeShader), {{}, desc.debugName}});
  if (s.lost) return s.failLost(seq, "createComputePipeline");
  if (Check problem = checkComputePipelineDesc(desc, s))
    return s.failCall(seq, problem->id, std::move(problem->message));
  PipelineRecord record{PipelineKind::Compute, desc.bindings, {}, Format::Undefined, 0};
  const PipelineHandle handle = s.pipelines.insert(std::move(record), desc.debugName);
  s.callAt<CreateComputePipelineCall>(seq)->pipeline.handle = handle;
  return handle;
}

Result<QueryPoolHandle> MockDevice::createTimestampPool(uint32_t count) {
  MockState& s = *state_;
  const uint64_t seq = s.record(CreateTimestampPoolCall{count, {}});
  if (s.lost) return s.failLost(seq, "createTimestampPool");
  if (Check problem = checkTimestampPoolCount(count))
    return s.failCall(seq, problem->id, std::move(problem->message));
  QueryPoolRecord record;
  record.values.assign(count, 0);
  const QueryPoolHandle handle = s.queryPools.insert(std::move(record), {});
  s.callAt<CreateTimestampPoolCall>(seq)->pool.handle = handle;
  return handle;
}

void MockDevice::destroy(BufferHandle handle) {
  destroyObject<BufferHandle, DestroyBufferCall>(
      *state_, handle, "destroyBuffer", [&](const BufferRecord& b) { state_->removeBytes(0, b.desc.size); });
}

void MockDevice::destroy(TextureHandle handle) {
  destroyObject<TextureHandle, DestroyTextureCall>(
      *state_, handle, "destroyTexture", [&](const TextureRecord& t) { state_->removeBytes(t.bytes, 0); });
}

void MockDevice::destroy(SamplerHandle handle) {
  destroyObject<SamplerHandle, DestroySamplerCall>(*state_, handle, "destroySampler",
                                                   [](const SamplerRecord&) {});
}

void MockDevice::destroy(ShaderHandle handle) {
  destroyObject<ShaderHandle, DestroyShaderCall>(*state_, handle, "destroyShader",
                                                 [](const ShaderRecord&) {});
}

void MockDevice::destroy(PipelineHandle handle) {
  destroyObject<PipelineHandle, DestroyPipelineCall>(*state_, handle, "destroyPipeline",
                                                     [](const PipelineRecord&) {});
}

void MockDevice::destroy(QueryPoolHandle handle) {
  destroyObject<QueryPoolHandle, DestroyTimestampPoolCall>(*state_, handle, "destroyTimestampPool",
                                                           [](const QueryPoolRecord&) {});
}

Result<std::unique_ptr<CommandList>> MockDevice::createCommandList() {
  MockState& s = *state_;
  const uint64_t seq = s.record(CreateCommandListCall{});
  if (s.lost) return s.failLost(seq, "createCommandList");
  const ListId id = s.nextListId++;
  s.callAt<CreateCommandListCall>(seq)->list = id;
  return std::unique_ptr<CommandList>(std::make_unique<MockCommandList>(state_, id));
}

std::unique_ptr<MockDevice> createMockDevice(const MockDeviceDesc& desc) {
  return std::make_unique<MockDevice>(desc);
}

}  // namespace dermis::rhi::mock
