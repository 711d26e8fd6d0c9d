// Command recording shared by the GL and Vulkan backends. Recording touches no API object: it checks each
// command against the device's objects and limits, keeps the first error, and stores the command as plain
// data (commands.h) for the backend's executor, which only translates it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dermis/rhi/command_list.h"
#include "dermis/rhi/common/commands.h"
#include "dermis/rhi/validation/device_limits.h"

namespace dermis::rhi::common {

// What recording reads of a pipeline; each backend's pipeline object extends it with its API objects.
struct PipelineInterface {
  bool compute = false;
  std::vector<VertexBufferLayout> vertexBuffers;
  std::vector<Format> colorFormats;
  Format depthFormat = Format::Undefined;
  std::vector<BindingSlot> bindings;
  std::string debugName;
};
// What recording checks of a pipeline, from the description it was created with.
PipelineInterface interfaceOf(const GraphicsPipelineDesc& desc);
PipelineInterface interfaceOf(const ComputePipelineDesc& desc);

// What submit replays. Every handle the commands use is also listed, so submit can check (before running
// anything) that nothing was destroyed between recording and submission.
struct RecordedList {
  std::vector<cmd::Command> commands;
  std::vector<RenderPassDesc> passes;
  std::vector<std::byte> uniforms;  // pushUniforms data, each block at an offset aligned for the device's
                                    // uniform offset alignment
  std::vector<std::byte> updates;   // updateBuffer data
  std::string labels;               // debug label text
  std::vector<BufferHandle> buffers;
  std::vector<TextureHandle> textures;
  std::vector<SamplerHandle> samplers;
  std::vector<PipelineHandle> pipelines;
  std::vector<QueryPoolHandle> queryPools;
};

class CommandRecorder : public CommandList {
 public:
  // `limits` and `names` belong to the device, which outlives its lists.
  CommandRecorder(const DeviceLimits& limits, const LimitNames& names) : limits_(limits), names_(names) {}

  Status status() const override;

  void beginRenderPass(const RenderPassDesc& desc) override;
  void endRenderPass() override;
  void setViewport(const Viewport& viewport) override;
  void setScissor(const Rect& rect) override;

  void bindPipeline(PipelineHandle pipeline) override;
  void bindVertexBuffer(uint32_t slot, BufferHandle buffer, uint64_t offset) override;
  void bindIndexBuffer(BufferHandle buffer, IndexType type, uint64_t offset) override;
  void bindUniformBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset, uint64_t size) override;
  void bindStorageBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset, uint64_t size) override;
  void bindTexture(uint32_t binding, TextureHandle texture, SamplerHandle sampler) override;
  void bindStorageTexture(uint32_t binding, TextureHandle texture, uint32_t mipLevel) override;
  using CommandList::pushUniforms;
  void pushUniforms(uint32_t binding, std::span<const std::byte> data) override;

  void draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
            uint32_t firstInstance) override;
  void drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex, int32_t vertexOffset,
                   uint32_t firstInstance) override;
  void dispatch(uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) override;

  void updateBuffer(BufferHandle dst, uint64_t offset, std::span<const std::byte> data) override;
  void copyBuffer(BufferHandle src, uint64_t srcOffset, BufferHandle dst, uint64_t dstOffset,
                  uint64_t size) override;
  void copyTextureToBuffer(TextureHandle src, uint32_t mipLevel, BufferHandle dst,
                           uint64_t dstOffset) override;
  void copyTexture(TextureHandle src, TextureHandle dst) override;

  void transition(TextureHandle texture, ResourceState state) override;
  void transition(BufferHandle buffer, ResourceState state) override;

  void writeTimestamp(QueryPoolHandle pool, uint32_t index) override;
  void beginDebugLabel(std::string_view label) override;
  void endDebugLabel() override;

  // -- for Device::submit --
  // Ends recording: returns the first recording error, or an error for a pass or label still open, for a
  // list submitted before, or for an object the list uses that was destroyed since it was recorded. After
  // this the list is spent, whatever the outcome.
  Status seal();
  const RecordedList& recorded() const { return recorded_; }

 protected:
  // The device's live objects as recording sees them; null (or no count) for null or stale handles.
  virtual const BufferDesc* findBuffer(BufferHandle handle) const = 0;
  virtual const TextureDesc* findTexture(TextureHandle handle) const = 0;
  virtual bool hasSampler(SamplerHandle handle) const = 0;
  virtual const PipelineInterface* findPipeline(PipelineHandle handle) const = 0;
  virtual std::optional<uint32_t> timestampCount(QueryPoolHandle handle) const = 0;

 private:
  struct PassState {
    std::vector<Format> colors;
    Format depth = Format::Undefined;
    std::vector<TextureHandle> attachments;
    uint32_t labelDepth = 0;  // labels open when the pass began
  };
  struct Binding {
    BindingType type;
    TextureHandle texture;  // sampled textures, to catch feedback loops with the pass's attachments
  };

  const BufferDesc* find(BufferHandle h) const { return findBuffer(h); }
  const TextureDesc* find(TextureHandle h) const { return findTexture(h); }
  bool find(SamplerHandle h) const { return hasSampler(h); }
  const PipelineInterface* find(PipelineHandle h) const { return findPipeline(h); }
  std::optional<uint32_t> find(QueryPoolHandle h) const { return timestampCount(h); }

  bool recording() const { return !failed_ && !sealed_; }
  void fail(MessageId id, std::string message);
  // Whether a shared rule (validation/command_rules.h) holds; fails with its error when not.
  bool passes(Status rule);
  // What find() knows of the live object, recorded for the submit-time check; otherwise fails with
  // CmdUseAfterDestroy.
  template <class HandleT>
  auto use(HandleT handle, const char* kind, const char* call);
  void remember(BufferHandle h) { rememberIn(recorded_.buffers, h); }
  void remember(TextureHandle h) { rememberIn(recorded_.textures, h); }
  void remember(SamplerHandle h) { rememberIn(recorded_.samplers, h); }
  void remember(PipelineHandle h) { rememberIn(recorded_.pipelines, h); }
  void remember(QueryPoolHandle h) { rememberIn(recorded_.queryPools, h); }
  template <class HandleT>
  static void rememberIn(std::vector<HandleT>& list, HandleT h) {
    if (list.empty() || list.back() != h) list.push_back(h);
  }
  // Resources may be destroyed between recording and submit; nothing runs if any of them was.
  template <class HandleT>
  Status checkLive(const std::vector<HandleT>& handles, const char* kind) const;

  void bindBufferRange(BindingType type, uint32_t binding, BufferHandle buffer, uint64_t offset,
                       uint64_t size, const char* call);
  // The bound pipeline, when it is of the right kind and its bindings and vertex buffers are all present.
  const PipelineInterface* pipelineFor(bool compute, const char* call);
  bool checkBindings(const PipelineInterface& pipeline, const char* call);
  bool checkDrawTargets(const PipelineInterface& pipeline, const char* call);

  const DeviceLimits& limits_;
  const LimitNames& names_;
  RecordedList recorded_;
  Error error_;
  bool failed_ = false;
  bool sealed_ = false;

  std::optional<PassState> pass_;
  PipelineHandle pipeline_;
  std::unordered_map<uint32_t, Binding> bindings_;
  uint32_t vertexSlots_ = 0;  // bit per bound vertex buffer slot
  std::optional<IndexType> indexType_;
  uint32_t labelDepth_ = 0;
};

// A backend's command list: the recorder over DeviceT's objects. DeviceT provides limits(), kLimitNames and
// object(handle) for each handle type (null when not live); its buffers and textures keep their `desc`, its
// pipelines derive from PipelineInterface, and its timestamp pools report size().
template <class DeviceT>
class DeviceCommandList final : public CommandRecorder {
 public:
  explicit DeviceCommandList(DeviceT& device)
      : CommandRecorder(device.limits(), DeviceT::kLimitNames), device_(device) {}

  DeviceT& device() const { return device_; }

 private:
  const BufferDesc* findBuffer(BufferHandle handle) const override {
    const auto* buffer = device_.object(handle);
    return buffer ? &buffer->desc : nullptr;
  }
  const TextureDesc* findTexture(TextureHandle handle) const override {
    const auto* texture = device_.object(handle);
    return texture ? &texture->desc : nullptr;
  }
  bool hasSampler(SamplerHandle handle) const override { return device_.object(handle) != nullptr; }
  const PipelineInterface* findPipeline(PipelineHandle handle) const override {
    return device_.object(handle);
  }
  std::optional<uint32_t> timestampCount(QueryPoolHandle handle) const override {
    const auto* pool = device_.object(handle);
    if (!pool) return std::nullopt;
    return pool->size();
  }

  DeviceT& device_;
};

}  // namespace dermis::rhi::common
