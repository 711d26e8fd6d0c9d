// Command recording for the Vulkan backend. Recording touches no Vulkan object: it checks each command
// against the device's objects and limits, keeps the first error, and stores the command as plain data for
// the executor.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "commands.h"
#include "dermis/rhi/command_list.h"

namespace dermis::rhi::vulkan {

class VulkanDevice;
struct VulkanPipeline;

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

class VulkanCommandList final : public CommandList {
 public:
  explicit VulkanCommandList(VulkanDevice& device) : device_(device) {}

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
  VulkanDevice& device() const { return device_; }
  // Ends recording: returns the first recording error, or an error for a pass or label still open, or for a
  // list submitted before. After this the list is spent, whatever the outcome.
  Status seal();
  const RecordedList& recorded() const { return recorded_; }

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

  bool recording() const { return !failed_ && !sealed_; }
  void fail(ErrorCode code, MessageId id, std::string message);
  // The live object, recorded for the submit-time check; otherwise fails with CmdUseAfterDestroy.
  template <class HandleT>
  auto* use(HandleT handle, const char* kind, const char* call);
  void remember(BufferHandle h) { rememberIn(recorded_.buffers, h); }
  void remember(TextureHandle h) { rememberIn(recorded_.textures, h); }
  void remember(SamplerHandle h) { rememberIn(recorded_.samplers, h); }
  void remember(PipelineHandle h) { rememberIn(recorded_.pipelines, h); }
  void remember(QueryPoolHandle h) { rememberIn(recorded_.queryPools, h); }
  template <class HandleT>
  static void rememberIn(std::vector<HandleT>& list, HandleT h) {
    if (list.empty() || list.back() != h) list.push_back(h);
  }

  bool checkBindingNumber(BindingType type, uint32_t binding, const char* call);
  void bindBufferRange(BindingType type, uint32_t binding, BufferHandle buffer, uint64_t offset,
                       uint64_t size, const char* call);
  bool checkNotInPass(const char* call);
  // The bound pipeline, when it is of the right kind and its bindings and vertex buffers are all present.
  const VulkanPipeline* pipelineFor(bool compute, const char* call);
  bool checkBindings(const VulkanPipeline& pipeline, const char* call);
  bool checkDrawTargets(const VulkanPipeline& pipeline, const char* call);

  VulkanDevice& device_;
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

}  // namespace dermis::rhi::vulkan
