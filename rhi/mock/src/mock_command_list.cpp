// Recording of state, binding, transition and instrumentation commands, with the checks that need only
// the command itself: handles, usage flags, ranges.
#include "mock_command_list.h"

#include <string>
#include <utility>

namespace dermis::rhi::mock {
namespace {

std::string bindingSubject(const char* call, const char* what, uint32_t number) {
  return std::string(call) + " (" + what + " " + std::to_string(number) + ")";
}

}  // namespace

MockCommandList::MockCommandList(std::shared_ptr<MockState> state, ListId id)
    : state_(std::move(state)), id_(id) {}

void MockCommandList::fault(MessageId id, std::string message, uint64_t seq) {
  if (status_.ok()) status_ = validationError(id, message);
  state_->report(id, std::move(message), seq, id_);
}

void MockCommandList::checkBufferRange(const BufferRecord& buffer, uint64_t offset, uint64_t size,
                                       const std::string& what, uint64_t seq) {
  const uint64_t total = buffer.desc.size;
  if (offset >= total || (size != 0 && size > total - offset))
    fault(MessageId::BufferOutOfRange,
          what + ": range at offset " + std::to_string(offset) +
              (size ? " of " + std::to_string(size) + " bytes" : "") + " exceeds its " +
              std::to_string(total) + " bytes",
          seq);
}

bool MockCommandList::passes(const Status& rule, uint64_t seq) {
  if (rule.ok()) return true;
  fault(MessageId(rule.error().id), rule.error().message, seq);
  return false;
}

bool MockCommandList::bindingPasses(BindingType type, uint32_t binding, uint64_t offset, const char* call,
                                    uint64_t seq) {
  const DeviceLimits& limits = state_->limits;
  if (!passes(checkBindingNumber(type, binding, limits, MockState::kLimitNames, call), seq)) return false;
  if (type != BindingType::UniformBuffer && type != BindingType::StorageBuffer) return true;
  return passes(checkBindingOffsetAlignment(type, offset, limits, MockState::kLimitNames, call), seq);
}

void MockCommandList::bindPipeline(PipelineHandle pipeline) {
  const uint64_t seq = record(BindPipelineCall{0, state_->ref(pipeline)});
  resolve(pipeline, "bindPipeline", seq);
  pipeline_ = pipeline;
}

void MockCommandList::bindVertexBuffer(uint32_t slot, BufferHandle buffer, uint64_t offset) {
  const Ref<BufferHandle> ref = state_->ref(buffer);
  const uint64_t seq = record(BindVertexBufferCall{0, slot, ref, offset});
  const std::string subject = bindingSubject("bindVertexBuffer", "slot", slot);
  if (!passes(checkVertexSlot(slot, state_->limits, MockState::kLimitNames), seq)) return;
  if (const BufferRecord* b = resolve(buffer, subject, seq)) {
    if (!hasFlag(b->desc.usage, BufferUsage::Vertex))
      fault(MessageId::CmdWrongUsage,
            subject + ": " + describe(ref) + " lacks Vertex usage (has " + bufferUsageString(b->desc.usage) +
                ")",
            seq);
    checkBufferRange(*b, offset, 0, subject + ": " + describe(ref), seq);
  }
  vertexBuffers_[slot] = buffer;
}

void MockCommandList::bindIndexBuffer(BufferHandle buffer, IndexType type, uint64_t offset) {
  const Ref<BufferHandle> ref = state_->ref(buffer);
  const uint64_t seq = record(BindIndexBufferCall{0, ref, type, offset});
  if (const BufferRecord* b = resolve(buffer, "bindIndexBuffer", seq)) {
    if (!hasFlag(b->desc.usage, BufferUsage::Index))
      fault(MessageId::CmdWrongUsage,
            "bindIndexBuffer: " + describe(ref) + " lacks Index usage (has " +
                bufferUsageString(b->desc.usage) + ")",
            seq);
    passes(checkIndexBufferOffset(type, offset, b->desc), seq);
  }
  indexBuffer_ = buffer;
}

void MockCommandList::bindUniformBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset,
                                        uint64_t size) {
  const Ref<BufferHandle> ref = state_->ref(buffer);
  const uint64_t seq = record(BindUniformBufferCall{0, binding, ref, offset, size});
  const std::string subject = bindingSubject("bindUniformBuffer", "binding", binding);
  if (const BufferRecord* b = resolve(buffer, subject, seq)) {
    if (!hasFlag(b->desc.usage, BufferUsage::Uniform))
      fault(MessageId::CmdWrongUsage,
            subject + ": " + describe(ref) + " lacks Uniform usage (has " + bufferUsageString(b->desc.usage) +
                ")",
            seq);
    bindingPasses(BindingType::UniformBuffer, binding, offset, "bindUniformBuffer", seq);
    checkBufferRange(*b, offset, size, subject + ": " + describe(ref), seq);
  }
  bindings_[binding] =
      Bound{BindingType::UniformBuffer, {}, buffer, {}, offset, size, pass_ ? pass_->serial : 0};
}

void MockCommandList::bindStorageBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset,
                                        uint64_t size) {
  const Ref<BufferHandle> ref = state_->ref(buffer);
  const uint64_t seq = record(BindStorageBufferCall{0, binding, ref, offset, size});
  const std::string subject = bindingSubject("bindStorageBuffer", "binding", binding);
  if (const BufferRecord* b = resolve(buffer, subject, seq)) {
    if (!hasFlag(b->desc.usage, BufferUsage::Storage))
      fault(MessageId::CmdWrongUsage,
            subject + ": " + describe(ref) + " lacks Storage usage (has " + bufferUsageString(b->desc.usage) +
                ")",
            seq);
    bindingPasses(BindingType::StorageBuffer, binding, offset, "bindStorageBuffer", seq);
    checkBufferRange(*b, offset, size, subject + ": " + describe(ref), seq);
  }
  bindings_[binding] =
      Bound{BindingType::StorageBuffer, {}, buffer, {}, offset, size, pass_ ? pass_->serial : 0};
}

void MockCommandList::bindTexture(uint32_t binding, TextureHandle texture, SamplerHandle sampler) {
  const Ref<TextureHandle> ref = state_->ref(texture);
  const uint64_t seq = record(BindTextureCall{0, binding, ref, state_->ref(sampler)});
  const std::string subject = bindingSubject("bindTexture", "binding", binding);
  if (!bindingPasses(BindingType::SampledTexture, binding, 0, "bindTexture", seq)) return;
  if (const TextureRecord* t = resolve(texture, subject, seq)) {
    if (!hasFlag(t->desc.usage, TextureUsage::Sampled))
      fault(MessageId::CmdWrongUsage,
            subject + ": " + describe(ref) + " lacks Sampled usage (has " +
                textureUsageString(t->desc.usage) + ")",
            seq);
    checkNotAttachment(texture, subject + ": " + describe(ref), seq);
  }
  resolve(sampler, subject, seq);
  bindings_[binding] =
      Bound{BindingType::SampledTexture, texture, {}, sampler, 0, 0, pass_ ? pass_->serial : 0};
}

void MockCommandList::bindStorageTexture(uint32_t binding, TextureHandle texture, uint32_t mipLevel) {
  const Ref<TextureHandle> ref = state_->ref(texture);
  const uint64_t seq = record(BindStorageTextureCall{0, binding, ref, mipLevel});
  const std::string subject = bindingSubject("bindStorageTexture", "binding", binding);
  if (!bindingPasses(BindingType::StorageTexture, binding, 0, "bindStorageTexture", seq)) return;
  if (const TextureRecord* t = resolve(texture, subject, seq)) {
    if (!hasFlag(t->desc.usage, TextureUsage::Storage))
      fault(MessageId::CmdWrongUsage,
            subject + ": " + describe(ref) + " lacks Storage usage (has " +
                textureUsageString(t->desc.usage) + ")",
            seq);
    if (mipLevel >= t->desc.mipLevels)
      fault(MessageId::CmdBadArgument,
            subject + ": mip " + std::to_string(mipLevel) + " of " + describe(ref) + ", which has " +
                std::to_string(t->desc.mipLevels) + " levels",
            seq);
    checkNotAttachment(texture, subject + ": " + describe(ref), seq);
  }
  bindings_[binding] = Bound{BindingType::StorageTexture, texture, {}, {}, 0, 0, pass_ ? pass_->serial : 0};
}

void MockCommandList::pushUniforms(uint32_t binding, std::span<const std::byte> data) {
  const uint64_t seq = record(PushUniformsCall{0, binding, std::vector<std::byte>(data.begin(), data.end())});
  passes(checkPushUniformsSize(binding, data.size()), seq);
  bindingPasses(BindingType::UniformBuffer, binding, 0, "pushUniforms", seq);
  // Transient uniform memory: a uniform-buffer binding with no buffer behind it.
  bindings_[binding] =
      Bound{BindingType::UniformBuffer, {}, {}, {}, 0, data.size(), pass_ ? pass_->serial : 0};
}

void MockCommandList::transition(TextureHandle texture, ResourceState state) {
  const Ref<TextureHandle> ref = state_->ref(texture);
  const uint64_t seq = record(TransitionTextureCall{0, ref, state});
  if (!resolve(texture, "transition", seq)) return;
  if (!passes(checkTextureTransition(state, describe(ref)), seq)) return;
  textureStates_.transition(texture, state);
  // Transitioning to Undefined tells the driver the contents may be dropped.
  if (state == ResourceState::Undefined) contents_.discarded(texture);
}

void MockCommandList::transition(BufferHandle buffer, ResourceState state) {
  const Ref<BufferHandle> ref = state_->ref(buffer);
  const uint64_t seq = record(TransitionBufferCall{0, ref, state});
  if (!resolve(buffer, "transition", seq)) return;
  if (!passes(checkBufferTransition(state, describe(ref)), seq)) return;
  bufferStates_.transition(buffer, state);
}

void MockCommandList::writeTimestamp(QueryPoolHandle pool, uint32_t index) {
  const Ref<QueryPoolHandle> ref = state_->ref(pool);
  const uint64_t seq = record(WriteTimestampCall{0, ref, index});
  const QueryPoolRecord* p = resolve(pool, "writeTimestamp", seq);
  if (!p) return;
  if (index >= p->values.size()) {
    fault(MessageId::CmdQueryOutOfRange,
          "writeTimestamp: index " + std::to_string(index) + " is outside " + describe(ref) + " of " +
              std::to_string(p->values.size()) + " queries",
          seq);
    return;
  }
  ops_.push_back(TimestampOp{pool, index});
}

void MockCommandList::beginDebugLabel(std::string_view label) {
  const uint64_t seq = record(BeginDebugLabelCall{0, std::string(label)});
  if (passes(checkLabelDepth(labelDepth_, state_->limits, MockState::kLimitNames), seq)) ++labelDepth_;
}

void MockCommandList::endDebugLabel() {
  const uint64_t seq = record(EndDebugLabelCall{});
  if (labelDepth_ == 0) {
    fault(MessageId::CmdUnbalancedDebugLabel, "endDebugLabel: no debug label is open", seq);
    return;
  }
  if (pass_ && !passes(checkEndDebugLabel(labelDepth_, pass_->labelDepth), seq)) return;
  --labelDepth_;
}

}  // namespace dermis::rhi::mock
