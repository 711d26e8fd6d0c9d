// The validation layer's command list: it checks each command against the wrapped device's facts (its
// limits and the descriptions of its live objects) and forwards the commands that pass to the backend's own
// list, which only records them. The first fault fails the list: status() and submit report it, and nothing
// after it is forwarded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "dermis/rhi/command_list.h"
#include "dermis/rhi/validation/device_facts.h"

namespace dermis::rhi {

// The objects a list's commands use, each listed once per run of uses, so submit can check (before anything
// runs) that none was destroyed between recording and submission.
struct UsedObjects {
  std::vector<BufferHandle> buffers;
  std::vector<TextureHandle> textures;
  std::vector<SamplerHandle> samplers;
  std::vector<PipelineHandle> pipelines;
  std::vector<QueryPoolHandle> queryPools;
};

class ValidatingCommandList : public CommandList {
 public:
  // `facts` belong to the device, which outlives its lists; `inner` is the backend's list.
  ValidatingCommandList(const DeviceFacts& facts, std::unique_ptr<CommandList> inner);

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

  // -- for submit --
  // Ends recording: returns the first recording fault, or a fault for a pass or label still open, for a list
  // submitted before, or for an object the list uses that was destroyed since it was recorded. After this
  // the list is spent, whatever the outcome.
  Status seal();
  // The backend's list, holding what passed.
  CommandList& inner() const { return *inner_; }
  // Whose list this is: the facts of the device that created it.
  const DeviceFacts& facts() const { return facts_; }
  const UsedObjects& used() const { return used_; }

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

  const BufferDesc* find(BufferHandle h) const { return facts_.bufferDesc(h); }
  const TextureDesc* find(TextureHandle h) const { return facts_.textureDesc(h); }
  bool find(SamplerHandle h) const { return facts_.samplerLive(h); }
  const PipelineInterface* find(PipelineHandle h) const { return facts_.pipelineInterface(h); }
  std::optional<uint32_t> find(QueryPoolHandle h) const { return facts_.timestampCount(h); }

  bool recording() const { return !failed_ && !sealed_; }
  void fail(MessageId id, std::string message);
  // Whether a shared rule (command_rules.h) holds; fails with its error when not.
  bool passes(Status rule);
  // What find() knows of the live object, remembered for the submit-time check; otherwise fails with
  // CmdUseAfterDestroy.
  template <class HandleT>
  auto use(HandleT handle, const char* kind, const char* call);
  void remember(BufferHandle h) { rememberIn(used_.buffers, h); }
  void remember(TextureHandle h) { rememberIn(used_.textures, h); }
  void remember(SamplerHandle h) { rememberIn(used_.samplers, h); }
  void remember(PipelineHandle h) { rememberIn(used_.pipelines, h); }
  void remember(QueryPoolHandle h) { rememberIn(used_.queryPools, h); }
  template <class HandleT>
  static void rememberIn(std::vector<HandleT>& list, HandleT h) {
    if (list.empty() || list.back() != h) list.push_back(h);
  }
  template <class HandleT>
  Status checkLive(const std::vector<HandleT>& handles, const char* kind) const;

  // A uniform or storage buffer binding: usage, binding number, alignment and range.
  bool checkBufferRange(BindingType type, uint32_t binding, BufferHandle buffer, uint64_t offset,
                        uint64_t size, const char* call);
  // The bound pipeline, when it is of the right kind and its bindings and vertex buffers are all present.
  const PipelineInterface* pipelineFor(bool compute, const char* call);
  bool checkBindings(const PipelineInterface& pipeline, const char* call);
  bool checkDrawTargets(const PipelineInterface& pipeline, const char* call);

  const DeviceFacts& facts_;
  const DeviceLimits& limits_;
  const LimitNames& names_;
  std::unique_ptr<CommandList> inner_;
  UsedObjects used_;
  Error error_;
  bool failed_ = false;
  bool sealed_ = false;

  std::optional<PassState> pass_;
  PipelineHandle pipeline_;
  std::unordered_map<uint32_t, Binding> bindings_;
  uint32_t vertexSlots_ = 0;  // bit per bound vertex buffer slot
  std::optional<IndexType> indexType_;
  uint32_t labelDepth_ = 0;
  // What the backend's list holds, counted as it lays them out, so the 4 GiB limits of its side tables are
  // checked here.
  uint64_t uniformBytes_ = 0;
  uint64_t updateBytes_ = 0;
};

}  // namespace dermis::rhi
