// Command recording shared by the GL and Vulkan backends. Recording touches no API object and checks
// nothing (the validation layer, rhi/validation, checks each command before it gets here): it stores each
// command as plain data (commands.h) for the backend's executor, which only translates it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dermis/rhi/command_list.h"
#include "dermis/rhi/common/commands.h"
#include "dermis/rhi/validation/device_facts.h"
#include "dermis/rhi/validation/device_limits.h"

namespace dermis::rhi::common {

using rhi::interfaceOf;
using rhi::PipelineInterface;

// What submit replays.
struct RecordedList {
  std::vector<cmd::Command> commands;
  std::vector<RenderPassDesc> passes;
  std::vector<std::byte> uniforms;  // pushUniforms data, each block at an offset aligned for the device's
                                    // uniform offset alignment
  std::vector<std::byte> updates;   // updateBuffer data
  std::string labels;               // debug label text
};

class CommandRecorder : public CommandList {
 public:
  // `limits` belong to the device, which outlives its lists.
  explicit CommandRecorder(const DeviceLimits& limits) : limits_(limits) {}

  Status status() const override { return okStatus(); }

  void beginRenderPass(const RenderPassDesc& desc) override;
  void endRenderPass() override { record(cmd::EndRenderPass{}); }
  void setViewport(const Viewport& viewport) override { record(cmd::SetViewport{viewport}); }
  void setScissor(const Rect& rect) override { record(cmd::SetScissor{rect}); }

  void bindPipeline(PipelineHandle pipeline) override { record(cmd::BindPipeline{pipeline}); }
  void bindVertexBuffer(uint32_t slot, BufferHandle buffer, uint64_t offset) override {
    record(cmd::BindVertexBuffer{slot, buffer, offset});
  }
  void bindIndexBuffer(BufferHandle buffer, IndexType type, uint64_t offset) override {
    record(cmd::BindIndexBuffer{buffer, type, offset});
  }
  void bindUniformBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset, uint64_t size) override;
  void bindStorageBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset, uint64_t size) override;
  void bindTexture(uint32_t binding, TextureHandle texture, SamplerHandle sampler) override {
    record(cmd::BindTexture{binding, texture, sampler});
  }
  void bindStorageTexture(uint32_t binding, TextureHandle texture, uint32_t mipLevel) override {
    record(cmd::BindStorageTexture{binding, texture, mipLevel});
  }
  using CommandList::pushUniforms;
  void pushUniforms(uint32_t binding, std::span<const std::byte> data) override;

  void draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
            uint32_t firstInstance) override {
    record(cmd::Draw{vertexCount, instanceCount, firstVertex, firstInstance});
  }
  void drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex, int32_t vertexOffset,
                   uint32_t firstInstance) override {
    record(cmd::DrawIndexed{indexCount, instanceCount, firstIndex, vertexOffset, firstInstance});
  }
  void dispatch(uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) override {
    record(cmd::Dispatch{groupsX, groupsY, groupsZ});
  }

  void updateBuffer(BufferHandle dst, uint64_t offset, std::span<const std::byte> data) override;
  void copyBuffer(BufferHandle src, uint64_t srcOffset, BufferHandle dst, uint64_t dstOffset,
                  uint64_t size) override {
    record(cmd::CopyBuffer{src, srcOffset, dst, dstOffset, size});
  }
  void copyTextureToBuffer(TextureHandle src, uint32_t mipLevel, BufferHandle dst,
                           uint64_t dstOffset) override {
    record(cmd::CopyTextureToBuffer{src, mipLevel, dst, dstOffset});
  }
  void copyTexture(TextureHandle src, TextureHandle dst) override { record(cmd::CopyTexture{src, dst}); }

  void transition(TextureHandle texture, ResourceState state) override {
    record(cmd::TransitionTexture{texture, state});
  }
  void transition(BufferHandle buffer, ResourceState state) override {
    record(cmd::TransitionBuffer{buffer, state});
  }

  void writeTimestamp(QueryPoolHandle pool, uint32_t index) override {
    record(cmd::WriteTimestamp{pool, index});
  }
  void beginDebugLabel(std::string_view label) override;
  void endDebugLabel() override { record(cmd::EndDebugLabel{}); }

  const RecordedList& recorded() const { return recorded_; }

 protected:
  // The size of a live buffer, for a binding of "the rest of the buffer" (size 0); 0 when not live.
  virtual uint64_t bufferSize(BufferHandle handle) const = 0;

 private:
  void record(cmd::Command command) { recorded_.commands.push_back(command); }
  void bindBufferRange(BindingType type, uint32_t binding, BufferHandle buffer, uint64_t offset,
                       uint64_t size);

  const DeviceLimits& limits_;
  RecordedList recorded_;
};

// A backend's command list: the recorder over DeviceT's objects. DeviceT provides limits() and
// object(BufferHandle) whose result keeps its `desc`.
template <class DeviceT>
class DeviceCommandList final : public CommandRecorder {
 public:
  explicit DeviceCommandList(DeviceT& device) : CommandRecorder(device.limits()), device_(device) {}

  DeviceT& device() const { return device_; }

 private:
  uint64_t bufferSize(BufferHandle handle) const override {
    const auto* buffer = device_.object(handle);
    return buffer ? buffer->desc.size : 0;
  }

  DeviceT& device_;
};

// What the validation layer asks of a backend, answered from DeviceT's object tables: DeviceT provides
// limits(), kLimitNames and object(handle) for each handle type (null when not live); its buffers and
// textures keep their `desc`, its pipelines derive from PipelineInterface, and its timestamp pools report
// size().
template <class DeviceT>
class DeviceObjectFacts final : public DeviceFacts {
 public:
  explicit DeviceObjectFacts(DeviceT& device) : device_(device) {}

  const DeviceLimits& deviceLimits() const override { return device_.limits(); }
  const LimitNames& limitNames() const override { return DeviceT::kLimitNames; }
  const BufferDesc* bufferDesc(BufferHandle handle) const override {
    const auto* buffer = device_.object(handle);
    return buffer ? &buffer->desc : nullptr;
  }
  const TextureDesc* textureDesc(TextureHandle handle) const override {
    const auto* texture = device_.object(handle);
    return texture ? &texture->desc : nullptr;
  }
  bool samplerLive(SamplerHandle handle) const override { return device_.object(handle) != nullptr; }
  const PipelineInterface* pipelineInterface(PipelineHandle handle) const override {
    return device_.object(handle);
  }
  std::optional<uint32_t> timestampCount(QueryPoolHandle handle) const override {
    const auto* pool = device_.object(handle);
    if (!pool) return std::nullopt;
    return pool->size();
  }

 private:
  DeviceT& device_;
};

}  // namespace dermis::rhi::common
