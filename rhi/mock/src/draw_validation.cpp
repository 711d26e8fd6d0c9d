// Draws and dispatches: the checks that need everything bound at that moment (pipeline kind, the open
// render pass, vertex and index buffers, each binding the pipeline declares and the state of what is bound).
#include <algorithm>
#include <string>

#include "mock_command_list.h"

namespace dermis::rhi::mock {

void MockCommandList::draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                           uint32_t firstInstance) {
  const uint64_t seq = record(DrawCall{0, vertexCount, instanceCount, firstVertex, firstInstance});
  validateDraw("draw", false, seq);
}

void MockCommandList::drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                  int32_t vertexOffset, uint32_t firstInstance) {
  const uint64_t seq =
      record(DrawIndexedCall{0, indexCount, instanceCount, firstIndex, vertexOffset, firstInstance});
  validateDraw("drawIndexed", true, seq);
}

void MockCommandList::dispatch(uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) {
  const uint64_t seq = record(DispatchCall{0, groupsX, groupsY, groupsZ});
  validateDispatch(seq);
  passes(checkDispatchGroups(groupsX, groupsY, groupsZ, state_->limits, MockState::kLimitNames), seq);
}

void MockCommandList::validateDraw(const char* call, bool indexed, uint64_t seq) {
  const std::string subject = call;
  if (!pass_) fault(MessageId::CmdDrawOutsideRenderPass, subject + ": no render pass is open", seq);
  if (pipeline_.isNull()) {
    fault(MessageId::CmdDrawWithoutPipeline, subject + ": no pipeline is bound", seq);
    return;
  }
  const PipelineRecord* pipeline = resolve(pipeline_, subject, seq);
  if (!pipeline) return;
  const std::string pipelineName = describe(state_->ref(pipeline_));
  if (pipeline->kind != PipelineKind::Graphics) {
    fault(MessageId::CmdPipelineKindMismatch, subject + ": " + pipelineName + " is a compute pipeline", seq);
    return;
  }
  if (pass_) validateAttachmentFormats(*pipeline, subject, seq);

  for (uint32_t slot = 0; slot < pipeline->vertexBufferCount; ++slot) {
    auto it = vertexBuffers_.find(slot);
    if (it == vertexBuffers_.end()) {
      fault(MessageId::CmdMissingVertexBuffer,
            subject + ": " + pipelineName + " reads vertex buffer slot " + std::to_string(slot) +
                ", which has no buffer bound",
            seq);
      continue;
    }
    if (resolve(it->second, subject, seq))
      requireState(
          it->second, StateNeed::of(ResourceState::VertexBuffer), seq,
          subject + ": " + describe(state_->ref(it->second)) + " at vertex slot " + std::to_string(slot));
  }
  if (indexed) {
    if (indexBuffer_.isNull())
      fault(MessageId::CmdMissingIndexBuffer, subject + ": no index buffer is bound", seq);
    else if (resolve(indexBuffer_, subject, seq))
      requireState(indexBuffer_, StateNeed::of(ResourceState::IndexBuffer), seq,
                   subject + ": " + describe(state_->ref(indexBuffer_)) + " as index buffer");
  }
  validateBindings(*pipeline, subject, seq);
}

void MockCommandList::validateDispatch(uint64_t seq) {
  const std::string subject = "dispatch";
  if (pass_) fault(MessageId::CmdDispatchInsideRenderPass, subject + ": " + passLabel() + " is open", seq);
  if (pipeline_.isNull()) {
    fault(MessageId::CmdDispatchWithoutPipeline, subject + ": no pipeline is bound", seq);
    return;
  }
  const PipelineRecord* pipeline = resolve(pipeline_, subject, seq);
  if (!pipeline) return;
  if (pipeline->kind != PipelineKind::Compute) {
    fault(MessageId::CmdPipelineKindMismatch,
          subject + ": " + describe(state_->ref(pipeline_)) + " is a graphics pipeline", seq);
    return;
  }
  validateBindings(*pipeline, subject, seq);
}

void MockCommandList::validateAttachmentFormats(const PipelineRecord& pipeline, const std::string& subject,
                                                uint64_t seq) {
  const std::string pipelineName = describe(state_->ref(pipeline_));
  const std::string prefix = subject + ": " + pipelineName;
  auto attached = [&](const Attachment& a) {
    return describe(state_->ref(a.texture)) + " (" + formatName(a.format) + ")";
  };
  if (pipeline.colorFormats.size() != pass_->colors.size()) {
    fault(MessageId::CmdAttachmentFormatMismatch,
          prefix + " writes " + std::to_string(pipeline.colorFormats.size()) + " colour attachments, " +
              passLabel() + " has " + std::to_string(pass_->colors.size()),
          seq);
  } else {
    for (size_t i = 0; i < pass_->colors.size(); ++i) {
      const Attachment& a = pass_->colors[i];
      // An attachment that was invalid at beginRenderPass has been reported already.
      if (a.texture.isNull() || a.format == pipeline.colorFormats[i]) continue;
      fault(MessageId::CmdAttachmentFormatMismatch,
            prefix + " writes colour attachment " + std::to_string(i) + " as " +
                formatName(pipeline.colorFormats[i]) + ", " + passLabel() + " has " + attached(a),
            seq);
    }
  }
  const Attachment* depth = pass_->depth ? &*pass_->depth : nullptr;
  if (depth && depth->texture.isNull()) return;
  const Format passDepth = depth ? depth->format : Format::Undefined;
  if (passDepth != pipeline.depthFormat)
    fault(MessageId::CmdAttachmentFormatMismatch,
          prefix + " has depth format " + formatName(pipeline.depthFormat) + ", " + passLabel() + " has " +
              (depth ? attached(*depth) : std::string("no depth attachment")),
          seq);
}

void MockCommandList::validateBindings(const PipelineRecord& pipeline, const std::string& subject,
                                       uint64_t seq) {
  const std::string pipelineName = describe(state_->ref(pipeline_));
  for (const BindingSlot& slot : pipeline.bindings) {
    auto it = bindings_.find(slot.binding);
    const std::string declared =
        "binding " + std::to_string(slot.binding) + " (" + bindingTypeName(slot.type) + ")";
    if (it == bindings_.end()) {
      fault(MessageId::CmdMissingBinding,
            subject + ": " + pipelineName + " declares " + declared + ", which is not bound", seq);
      continue;
    }
    if (it->second.type != slot.type) {
      fault(MessageId::CmdBindingTypeMismatch,
            subject + ": " + pipelineName + " declares " + declared + ", but a " +
                bindingTypeName(it->second.type) + " is bound there",
            seq);
      continue;
    }
    validateBound(slot, it->second, subject, seq);
  }
}

void MockCommandList::validateBound(const BindingSlot& slot, const Bound& bound, const std::string& subject,
                                    uint64_t seq) {
  const std::string at = " at binding " + std::to_string(slot.binding);
  switch (slot.type) {
    case BindingType::UniformBuffer: {
      if (bound.buffer.isNull()) return;  // pushUniforms' transient memory
      if (resolve(bound.buffer, subject, seq))
        requireState(bound.buffer, StateNeed::of(ResourceState::UniformBuffer), seq,
                     subject + ": " + describe(state_->ref(bound.buffer)) + at);
      return;
    }
    case BindingType::StorageBuffer: {
      const BufferRecord* buffer = resolve(bound.buffer, subject, seq);
      if (!buffer) return;
      const std::optional<ResourceState> known = bufferStates_.current(bound.buffer);
      requireState(bound.buffer, {ResourceState::ShaderRead, ResourceState::ShaderWrite}, seq,
                   subject + ": " + describe(state_->ref(bound.buffer)) + at);
      if (bound.offset >= buffer->desc.size || (known && *known != ResourceState::ShaderWrite)) return;
      const uint64_t size = bound.size ? std::min(bound.size, buffer->desc.size - bound.offset)
                                       : buffer->desc.size - bound.offset;
      ops_.push_back(ZeroFillOp{bound.buffer, bound.offset, size, !known.has_value()});
      return;
    }
    case BindingType::SampledTexture:
    case BindingType::StorageTexture: {
      if (!resolve(bound.texture, subject, seq)) return;
      const bool storage = slot.type == BindingType::StorageTexture;
      if (!storage) resolve(bound.sampler, subject, seq);
      const std::string what = subject + ": " + describe(state_->ref(bound.texture)) + at;
      if (isAttachment(bound.texture)) {
        // Bound inside this pass: bindTexture already reported it.
        if (bound.passSerial != pass_->serial)
          fault(MessageId::CmdSampledWhileTarget, what + " is an attachment of the open " + passLabel(), seq);
        return;
      }
      requireState(bound.texture,
                   StateNeed::of(storage ? ResourceState::ShaderWrite : ResourceState::ShaderRead), seq,
                   what);
      if (storage) contents_.written(bound.texture);
      return;
    }
  }
}

}  // namespace dermis::rhi::mock
