// Submitting a list: the checks only the whole list or the device's state at submit can make, then the
// list's data operations and final resource states, applied in submit order.
#include <algorithm>
#include <cstring>
#include <string>

#include "mock_command_list.h"

namespace dermis::rhi::mock {

namespace {

// Fake GPU time per timestamp, so values are strictly increasing in write order.
constexpr uint64_t kTimestampStepNs = 1000;

}  // namespace

Status MockCommandList::execute(uint64_t seq) {
  submitted_ = true;
  const std::string subject = "submit list#" + std::to_string(id_);
  if (pass_) fault(MessageId::CmdUnclosedRenderPass, subject + ": " + passLabel() + " was never ended", seq);
  if (labelDepth_ != 0)
    fault(MessageId::CmdUnbalancedDebugLabel,
          subject + ": " + std::to_string(labelDepth_) + " debug label(s) were never ended", seq);
  checkStillLive(bufferUses_, seq);
  checkStillLive(textureUses_, seq);
  checkStillLive(samplerUses_, seq);
  checkStillLive(pipelineUses_, seq);
  checkStillLive(poolUses_, seq);
  checkEntryStates(textureStates_);
  checkEntryStates(bufferStates_);
  for (const ListContents::EntryNeed& need : contents_.entryNeeds()) {
    const TextureRecord* texture = state_->textures.get(need.texture);
    if (texture && !texture->defined)
      fault(MessageId::CmdMissingTransition, undefinedLoadMessage(need.use), need.seq);
  }
  if (!status_.ok()) return status_;

  ++state_->executedSubmits;
  runOps();
  applyFinalStates();
  return okStatus();
}

template <class H>
void MockCommandList::checkStillLive(const Uses<H>& uses, uint64_t submitSeq) {
  for (H handle : uses.ordered)
    if (state_->registry<H>().status(handle) != HandleStatus::Live)
      fault(MessageId::CmdUseAfterDestroy,
            "submit list#" + std::to_string(id_) + ": " + describe(state_->ref(handle)) +
                ", which the list uses, was destroyed before submit",
            submitSeq);
}

template <class H>
void MockCommandList::checkEntryStates(const ListStates<H>& states) {
  for (const auto& need : states.entryNeeds()) {
    const auto* object = state_->registry<H>().get(need.handle);
    if (object && !need.need.accepts(object->state))
      fault(MessageId::CmdMissingTransition,
            need.use + " is in state " + resourceStateName(object->state) + ", needs " + need.need.describe(),
            need.seq);
  }
}

void MockCommandList::runOps() {
  const uint64_t submit = state_->executedSubmits;
  for (const Op& op : ops_) {
    if (const auto* copy = std::get_if<CopyBufferOp>(&op)) {
      BufferRecord& src = *state_->buffers.get(copy->src);
      BufferRecord& dst = *state_->buffers.get(copy->dst);
      // memmove: source and destination may be one buffer (non-overlapping ranges were checked).
      std::memmove(materialize(dst).data() + copy->dstOffset, materialize(src).data() + copy->srcOffset,
                   size_t(copy->size));
      dst.lastGpuWrite = submit;
    } else if (const auto* update = std::get_if<UpdateBufferOp>(&op)) {
      BufferRecord& dst = *state_->buffers.get(update->dst);
      std::memcpy(materialize(dst).data() + update->offset, update->data.data(), update->data.size());
      dst.lastGpuWrite = submit;
    } else if (const auto* fill = std::get_if<ZeroFillOp>(&op)) {
      BufferRecord& buffer = *state_->buffers.get(fill->buffer);
      // The list's final states are applied after its operations, so `state` is still the entry state here.
      if (fill->ifEntryShaderWrite && buffer.state != ResourceState::ShaderWrite) continue;
      if (!buffer.bytes.empty())
        std::fill_n(buffer.bytes.begin() + ptrdiff_t(fill->offset), size_t(fill->size), std::byte{0});
      buffer.lastGpuWrite = submit;
    } else if (const auto* timestamp = std::get_if<TimestampOp>(&op)) {
      QueryPoolRecord& pool = *state_->queryPools.get(timestamp->pool);
      state_->clockNs += kTimestampStepNs;
      pool.values[timestamp->index] = state_->clockNs;
      pool.lastGpuWrite = submit;
    }
  }
}

void MockCommandList::applyFinalStates() {
  for (const auto& [handle, state] : textureStates_.finalStates())
    if (TextureRecord* texture = state_->textures.get(handle)) texture->state = state;
  for (const auto& [handle, state] : bufferStates_.finalStates())
    if (BufferRecord* buffer = state_->buffers.get(handle)) buffer->state = state;
  for (const auto& [handle, defined] : contents_.finalDefined())
    if (TextureRecord* texture = state_->textures.get(handle)) texture->defined = defined;
}

}  // namespace dermis::rhi::mock
