// The mock's command list: records each command into the device's stream as it is made, validates it
// against what the list knows (bindings, the open render pass, its own transitions), and keeps the data
// operations (buffer copies, timestamps) to run when it is submitted.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <variant>
#include <vector>

#include "dermis/rhi/command_list.h"
#include "dermis/rhi/validation/command_rules.h"
#include "mock_state.h"
#include "state_tracking.h"

namespace dermis::rhi::mock {

class MockCommandList final : public CommandList {
 public:
  MockCommandList(std::shared_ptr<MockState> state, ListId id);

  ListId id() const { return id_; }
  const MockState* owner() const { return state_.get(); }
  bool submitted() const { return submitted_; }

  // Submit, after the device's own checks: finds what only the whole list or the device's current state can
  // tell (an open pass or label, resources destroyed since recording, states and contents at entry), then,
  // if the list has no fault, runs its data operations and applies its final states. `seq` is the submit.
  Status execute(uint64_t seq);

  Status status() const override { return status_; }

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
  void pushUniforms(uint32_t binding, std::span<const std::byte> data) override;

  void draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
            uint32_t firstInstance) override;
  void drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex, int32_t vertexOffset,
                   uint32_t firstInstance) override;
  void dispatch(uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) override;

  void copyBuffer(BufferHandle src, uint64_t srcOffset, BufferHandle dst, uint64_t dstOffset,
                  uint64_t size) override;
  void updateBuffer(BufferHandle dst, uint64_t offset, std::span<const std::byte> data) override;
  void copyTextureToBuffer(TextureHandle src, uint32_t mipLevel, BufferHandle dst,
                           uint64_t dstOffset) override;
  void copyTexture(TextureHandle src, TextureHandle dst) override;

  void transition(TextureHandle texture, ResourceState state) override;
  void transition(BufferHandle buffer, ResourceState state) override;

  void writeTimestamp(QueryPoolHandle pool, uint32_t index) override;
  void beginDebugLabel(std::string_view label) override;
  void endDebugLabel() override;

 private:
  // What is bound at one binding number (numbers are shared by every binding type).
  struct Bound {
    BindingType type = BindingType::UniformBuffer;
    TextureHandle texture;
    BufferHandle buffer;  // null for pushUniforms' transient memory
    SamplerHandle sampler;
    uint64_t offset = 0;
    uint64_t size = 0;
    uint32_t passSerial = 0;  // the render pass open when it was bound; 0: none
  };
  struct Attachment {
    TextureHandle texture;  // null when the attachment was invalid (already reported)
    Format format = Format::Undefined;
    StoreOp store = StoreOp::Store;
  };
  struct ActivePass {
    std::string name;
    std::vector<Attachment> colors;
    std::optional<Attachment> depth;
    uint32_t serial = 0;
    uint32_t labelDepth = 0;  // labels open when the pass began
  };

  // Data operations run at submit, in recording order.
  struct CopyBufferOp {
    BufferHandle src;
    uint64_t srcOffset = 0;
    BufferHandle dst;
    uint64_t dstOffset = 0;
    uint64_t size = 0;
  };
  // GPU work wrote this range; the mock renders nothing, so it reads back as zeros.
  struct ZeroFillOp {
    BufferHandle buffer;
    uint64_t offset = 0;
    uint64_t size = 0;
    // A storage buffer the list had not transitioned: written only if the device has it in ShaderWrite.
    bool ifEntryShaderWrite = false;
  };
  struct UpdateBufferOp {
    BufferHandle dst;
    uint64_t offset = 0;
    std::vector<std::byte> data;
  };
  struct TimestampOp {
    QueryPoolHandle pool;
    uint32_t index = 0;
  };
  using Op = std::variant<CopyBufferOp, UpdateBufferOp, ZeroFillOp, TimestampOp>;

  // The handles a list used, in first-use order, rechecked at submit.
  template <class H>
  struct Uses {
    std::vector<H> ordered;
    std::unordered_set<H> seen;
    void note(H handle) {
      if (seen.insert(handle).second) ordered.push_back(handle);
    }
  };

  template <class H>
  Uses<H>& uses() {
    if constexpr (std::is_same_v<H, BufferHandle>) return bufferUses_;
    if constexpr (std::is_same_v<H, TextureHandle>) return textureUses_;
    if constexpr (std::is_same_v<H, SamplerHandle>) return samplerUses_;
    if constexpr (std::is_same_v<H, PipelineHandle>) return pipelineUses_;
    if constexpr (std::is_same_v<H, QueryPoolHandle>) return poolUses_;
  }
  template <class H>
  ListStates<H>& states() {
    if constexpr (std::is_same_v<H, BufferHandle>) return bufferStates_;
    if constexpr (std::is_same_v<H, TextureHandle>) return textureStates_;
  }

  template <class T>
  uint64_t record(T call);
  void fault(MessageId id, std::string message, uint64_t seq);

  // The live object behind `handle`, or null after reporting why there is none.
  template <class H>
  auto* resolve(H handle, const std::string& subject, uint64_t seq);

  // Reports CmdMissingTransition when the list knows the resource is in another state; otherwise the need
  // may become an entry need checked at submit. `what` names the use: "draw: vertex buffer 'verts' (slot 0)".
  template <class H>
  void requireState(H handle, StateNeed need, uint64_t seq, const std::string& what);

  // Whether `texture` is an attachment of the open render pass.
  bool isAttachment(TextureHandle texture) const;
  // "render pass 'lighting'" for the open pass, "render pass" when it is unnamed.
  std::string passLabel() const;
  static std::string undefinedLoadMessage(const std::string& what);
  void checkNotAttachment(TextureHandle texture, const std::string& what, uint64_t seq);
  // Whether a shared rule (validation/command_rules.h) holds; reports its error as a fault when not.
  bool passes(const Status& rule, uint64_t seq);
  // The binding number and (for buffers) offset alignment rules of the bind calls.
  bool bindingPasses(BindingType type, uint32_t binding, uint64_t offset, const char* call, uint64_t seq);
  void checkBufferRange(const BufferRecord& buffer, uint64_t offset, uint64_t size, const std::string& what,
                        uint64_t seq);
  struct CheckedAttachment {
    Attachment attachment;
    uint32_t width = 0;  // of the attached mip level
    uint32_t height = 0;
  };
  // Render pass attachment checks (render_pass.cpp); nothing when the texture is not usable at all.
  std::optional<CheckedAttachment> checkAttachment(TextureHandle texture, uint32_t mipLevel, LoadOp load,
                                                   StoreOp store, bool depth, const std::string& role,
                                                   uint64_t seq);

  // Draw and dispatch checks (draw_validation.cpp).
  void validateDraw(const char* call, bool indexed, uint64_t seq);
  void validateDispatch(uint64_t seq);
  void validateAttachmentFormats(const PipelineRecord& pipeline, const std::string& subject, uint64_t seq);
  void validateBindings(const PipelineRecord& pipeline, const std::string& subject, uint64_t seq);
  void validateBound(const BindingSlot& slot, const Bound& bound, const std::string& subject, uint64_t seq);

  // Submit checks (list_submit.cpp).
  template <class H>
  void checkStillLive(const Uses<H>& uses, uint64_t submitSeq);
  template <class H>
  void checkEntryStates(const ListStates<H>& states);
  void runOps();
  void applyFinalStates();

  std::shared_ptr<MockState> state_;
  ListId id_ = 0;
  Status status_;
  bool submitted_ = false;

  PipelineHandle pipeline_;
  std::map<uint32_t, Bound> bindings_;
  std::map<uint32_t, BufferHandle> vertexBuffers_;
  BufferHandle indexBuffer_;
  std::optional<ActivePass> pass_;
  uint32_t passCount_ = 0;
  uint32_t labelDepth_ = 0;

  ListStates<TextureHandle> textureStates_;
  ListStates<BufferHandle> bufferStates_;
  ListContents contents_;
  std::vector<Op> ops_;

  Uses<BufferHandle> bufferUses_;
  Uses<TextureHandle> textureUses_;
  Uses<SamplerHandle> samplerUses_;
  Uses<PipelineHandle> pipelineUses_;
  Uses<QueryPoolHandle> poolUses_;
};

template <class T>
uint64_t MockCommandList::record(T call) {
  call.list = id_;
  return state_->record(std::move(call));
}

template <class H>
auto* MockCommandList::resolve(H handle, const std::string& subject, uint64_t seq) {
  auto& registry = state_->registry<H>();
  // A command refuses a null, destroyed or foreign handle alike: the list cannot use what the device does not
  // hold now.
  if (std::optional<Problem> problem =
          state_->handleProblem(handle, subject, MessageId::CmdUseAfterDestroy)) {
    fault(MessageId::CmdUseAfterDestroy, std::move(problem->message), seq);
    return decltype(registry.get(handle))(nullptr);
  }
  uses<H>().note(handle);
  return registry.get(handle);
}

template <class H>
void MockCommandList::requireState(H handle, StateNeed need, uint64_t seq, const std::string& what) {
  if (std::optional<ResourceState> actual = states<H>().use(handle, need, seq, [&] { return what; }))
    fault(MessageId::CmdMissingTransition,
          what + " is in state " + resourceStateName(*actual) + ", needs " + need.describe(), seq);
}

}  // namespace dermis::rhi::mock
