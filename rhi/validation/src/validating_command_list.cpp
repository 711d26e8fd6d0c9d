// Record-time validation. Each check is a lookup or a comparison; nothing here calls an API.
#include "dermis/rhi/validation/validating_command_list.h"

#include <algorithm>
#include <string>

#include "dermis/rhi/format.h"
#include "dermis/rhi/validation/command_rules.h"
#include "dermis/rhi/validation/error_codes.h"

namespace dermis::rhi {
namespace {

std::string str(uint64_t value) {
  return std::to_string(value);
}

}  // namespace

ValidatingCommandList::ValidatingCommandList(const DeviceFacts& facts, std::unique_ptr<CommandList> inner)
    : facts_(facts), limits_(facts.deviceLimits()), names_(facts.limitNames()), inner_(std::move(inner)) {}

Status ValidatingCommandList::status() const {
  if (failed_) return error_;
  return inner_->status();
}

Status ValidatingCommandList::seal() {
  if (sealed_)
    return validationError(
        MessageId::CmdListReused,
        "submit: this command list was submitted before; record a new list for each submission");
  sealed_ = true;
  if (failed_) return error_;
  if (pass_)
    return validationError(MessageId::CmdUnclosedRenderPass,
                           "submit: a render pass is still open (missing endRenderPass)");
  if (labelDepth_)
    return validationError(
        MessageId::CmdUnbalancedDebugLabel,
        "submit: " + str(labelDepth_) + " debug label(s) still open (missing endDebugLabel)");
  DERMIS_TRY(checkLive(used_.buffers, "buffer"));
  DERMIS_TRY(checkLive(used_.textures, "texture"));
  DERMIS_TRY(checkLive(used_.samplers, "sampler"));
  DERMIS_TRY(checkLive(used_.pipelines, "pipeline"));
  DERMIS_TRY(checkLive(used_.queryPools, "timestamp pool"));
  return okStatus();
}

template <class HandleT>
Status ValidatingCommandList::checkLive(const std::vector<HandleT>& handles, const char* kind) const {
  for (HandleT handle : handles)
    if (!find(handle))
      return validationError(
          MessageId::CmdUseAfterDestroy,
          std::string("submit: a ") + kind + " the list uses was destroyed after it was recorded");
  return okStatus();
}

void ValidatingCommandList::fail(MessageId id, std::string message) {
  passes(validationError(id, std::move(message)));
}

bool ValidatingCommandList::passes(Status rule) {
  if (rule.ok()) return true;
  if (!failed_) {
    failed_ = true;
    error_ = rule.error();
  }
  return false;
}

template <class HandleT>
auto ValidatingCommandList::use(HandleT handle, const char* kind, const char* call) {
  auto object = find(handle);
  if (object)
    remember(handle);
  else
    fail(MessageId::CmdUseAfterDestroy,
         std::string(call) + ": " + (handle.isNull() ? "null " : "destroyed (stale) ") + kind + " handle");
  return object;
}

// ---- render passes ----------------------------------------------------------------------------------------

void ValidatingCommandList::beginRenderPass(const RenderPassDesc& desc) {
  if (!recording()) return;
  const char* call = "beginRenderPass";
  if (pass_)
    return fail(MessageId::CmdNestedRenderPass,
                "beginRenderPass inside an open render pass (end the previous pass first)");
  if (desc.colors.empty() && desc.depth.texture.isNull())
    return fail(MessageId::CmdBadArgument, "beginRenderPass: no attachments");
  if (desc.colors.size() > limits_.maxDrawBuffers)
    return fail(MessageId::CmdBadArgument, "beginRenderPass: " + str(desc.colors.size()) +
                                               " colour attachments, the " + names_.owner + " draws to " +
                                               str(limits_.maxDrawBuffers));

  PassState pass;
  pass.labelDepth = labelDepth_;
  uint32_t width = 0, height = 0;
  auto checkSize = [&](const TextureDesc& texture, uint32_t mip) {
    const uint32_t w = mipExtent(texture.width, mip), h = mipExtent(texture.height, mip);
    if (width == 0) width = w, height = h;
    if (w == width && h == height) return true;
    fail(MessageId::CmdAttachmentSizeMismatch,
         "beginRenderPass: " + describe("attachment", texture.debugName) + " is " + str(w) + "x" + str(h) +
             ", the pass's other attachments " + str(width) + "x" + str(height));
    return false;
  };
  for (const ColorAttachment& color : desc.colors) {
    const TextureDesc* texture = use(color.texture, "colour attachment texture", call);
    if (!texture) return;
    if (!hasFlag(texture->usage, TextureUsage::RenderTarget))
      return fail(MessageId::CmdWrongUsage, "beginRenderPass: colour attachment " +
                                                describe("texture", texture->debugName) +
                                                " was created without RenderTarget usage");
    if (color.mipLevel >= texture->mipLevels)
      return fail(MessageId::CmdBadArgument, "beginRenderPass: colour attachment " +
                                                 describe("texture", texture->debugName) +
                                                 " has no mip level " + str(color.mipLevel));
    if (!checkSize(*texture, color.mipLevel)) return;
    pass.colors.push_back(texture->format);
    pass.attachments.push_back(color.texture);
  }
  if (!desc.depth.texture.isNull()) {
    const TextureDesc* texture = use(desc.depth.texture, "depth attachment texture", call);
    if (!texture) return;
    if (!hasFlag(texture->usage, TextureUsage::DepthTarget))
      return fail(MessageId::CmdWrongUsage, "beginRenderPass: depth attachment " +
                                                describe("texture", texture->debugName) +
                                                " was created without DepthTarget usage");
    if (!checkSize(*texture, 0)) return;
    pass.depth = texture->format;
    pass.attachments.push_back(desc.depth.texture);
  }
  // The pass's own label (its debugName) takes one group of the label stack.
  if (!desc.debugName.empty() && labelDepth_ + 2 >= limits_.maxDebugGroupDepth)
    return fail(MessageId::CmdBadArgument,
                std::string("beginRenderPass: debug groups nest deeper than ") + names_.passLabelLimit);
  pass_ = std::move(pass);
  inner_->beginRenderPass(desc);
}

void ValidatingCommandList::endRenderPass() {
  if (!recording()) return;
  if (!pass_) return fail(MessageId::CmdEndWithoutBegin, "endRenderPass without beginRenderPass");
  if (!passes(checkPassLabelsClosed(labelDepth_, pass_->labelDepth))) return;
  pass_.reset();
  inner_->endRenderPass();
}

void ValidatingCommandList::setViewport(const Viewport& viewport) {
  if (!recording()) return;
  if (!passes(checkViewport(viewport))) return;
  inner_->setViewport(viewport);
}

void ValidatingCommandList::setScissor(const Rect& rect) {
  if (!recording()) return;
  inner_->setScissor(rect);
}

// ---- state ------------------------------------------------------------------------------------------------

void ValidatingCommandList::bindPipeline(PipelineHandle pipeline) {
  if (!recording() || !use(pipeline, "pipeline", "bindPipeline")) return;
  pipeline_ = pipeline;
  inner_->bindPipeline(pipeline);
}

void ValidatingCommandList::bindVertexBuffer(uint32_t slot, BufferHandle buffer, uint64_t offset) {
  if (!recording()) return;
  const BufferDesc* object = use(buffer, "vertex buffer", "bindVertexBuffer");
  if (!object) return;
  if (!passes(checkVertexSlot(slot, limits_, names_))) return;
  if (!hasFlag(object->usage, BufferUsage::Vertex))
    return fail(MessageId::CmdWrongUsage,
                "bindVertexBuffer: " + describe("buffer", object->debugName) + " lacks Vertex usage");
  if (offset >= object->size)
    return fail(MessageId::BufferOutOfRange, "bindVertexBuffer: offset " + str(offset) +
                                                 " is past the end of " +
                                                 describe("buffer", object->debugName));
  vertexSlots_ |= 1u << slot;
  inner_->bindVertexBuffer(slot, buffer, offset);
}

void ValidatingCommandList::bindIndexBuffer(BufferHandle buffer, IndexType type, uint64_t offset) {
  if (!recording()) return;
  const BufferDesc* object = use(buffer, "index buffer", "bindIndexBuffer");
  if (!object) return;
  if (!hasFlag(object->usage, BufferUsage::Index))
    return fail(MessageId::CmdWrongUsage,
                "bindIndexBuffer: " + describe("buffer", object->debugName) + " lacks Index usage");
  if (!passes(checkIndexBufferOffset(type, offset, *object))) return;
  indexType_ = type;
  inner_->bindIndexBuffer(buffer, type, offset);
}

bool ValidatingCommandList::checkBufferRange(BindingType type, uint32_t binding, BufferHandle buffer,
                                             uint64_t offset, uint64_t size, const char* call) {
  if (!recording()) return false;
  const bool uniform = type == BindingType::UniformBuffer;
  const BufferDesc* object = use(buffer, uniform ? "uniform buffer" : "storage buffer", call);
  if (!object || !passes(checkBindingNumber(type, binding, limits_, names_, call))) return false;
  auto name = [&] { return describe("buffer", object->debugName); };
  if (!hasFlag(object->usage, uniform ? BufferUsage::Uniform : BufferUsage::Storage)) {
    fail(MessageId::CmdWrongUsage,
         std::string(call) + ": " + name() + " lacks " + (uniform ? "Uniform" : "Storage") + " usage");
    return false;
  }
  if (!passes(checkBindingOffsetAlignment(type, offset, limits_, names_, call))) return false;
  if (offset >= object->size || size > object->size - offset) {
    fail(MessageId::BufferOutOfRange, std::string(call) + ": range at " + str(offset) + " of " + str(size) +
                                          " bytes is outside " + name() + " (" + str(object->size) +
                                          " bytes)");
    return false;
  }
  bindings_[binding] = Binding{type, {}};
  return true;
}

void ValidatingCommandList::bindUniformBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset,
                                              uint64_t size) {
  if (checkBufferRange(BindingType::UniformBuffer, binding, buffer, offset, size, "bindUniformBuffer"))
    inner_->bindUniformBuffer(binding, buffer, offset, size);
}

void ValidatingCommandList::bindStorageBuffer(uint32_t binding, BufferHandle buffer, uint64_t offset,
                                              uint64_t size) {
  if (checkBufferRange(BindingType::StorageBuffer, binding, buffer, offset, size, "bindStorageBuffer"))
    inner_->bindStorageBuffer(binding, buffer, offset, size);
}

void ValidatingCommandList::bindTexture(uint32_t binding, TextureHandle texture, SamplerHandle sampler) {
  if (!recording()) return;
  const char* call = "bindTexture";
  const TextureDesc* object = use(texture, "texture", call);
  if (!object || !use(sampler, "sampler", call) ||
      !passes(checkBindingNumber(BindingType::SampledTexture, binding, limits_, names_, call)))
    return;
  if (!hasFlag(object->usage, TextureUsage::Sampled))
    return fail(MessageId::CmdWrongUsage,
                "bindTexture: " + describe("texture", object->debugName) + " lacks Sampled usage");
  bindings_[binding] = Binding{BindingType::SampledTexture, texture};
  inner_->bindTexture(binding, texture, sampler);
}

void ValidatingCommandList::bindStorageTexture(uint32_t binding, TextureHandle texture, uint32_t mipLevel) {
  if (!recording()) return;
  const char* call = "bindStorageTexture";
  const TextureDesc* object = use(texture, "texture", call);
  if (!object || !passes(checkBindingNumber(BindingType::StorageTexture, binding, limits_, names_, call)))
    return;
  if (!hasFlag(object->usage, TextureUsage::Storage))
    return fail(MessageId::CmdWrongUsage,
                "bindStorageTexture: " + describe("texture", object->debugName) + " lacks Storage usage");
  if (mipLevel >= object->mipLevels)
    return fail(MessageId::CmdBadArgument, "bindStorageTexture: " + describe("texture", object->debugName) +
                                               " has no mip level " + str(mipLevel));
  bindings_[binding] = Binding{BindingType::StorageTexture, {}};
  inner_->bindStorageTexture(binding, texture, mipLevel);
}

void ValidatingCommandList::pushUniforms(uint32_t binding, std::span<const std::byte> data) {
  if (!recording()) return;
  const char* call = "pushUniforms";
  if (!passes(checkPushUniformsSize(binding, data.size()))) return;
  if (!passes(checkBindingNumber(BindingType::UniformBuffer, binding, limits_, names_, call))) return;
  // Counted as the backend's list lays the blocks out: each at the device's uniform offset alignment.
  const uint64_t alignment = limits_.uniformAlignment;
  const uint64_t offset = (uniformBytes_ + alignment - 1) / alignment * alignment;
  if (offset + data.size() > UINT32_MAX)
    return fail(MessageId::CmdBadArgument, "pushUniforms: the list holds 4 GiB already");
  uniformBytes_ = offset + data.size();
  bindings_[binding] = Binding{BindingType::UniformBuffer, {}};
  inner_->pushUniforms(binding, data);
}

// ---- work -------------------------------------------------------------------------------------------------

bool ValidatingCommandList::checkBindings(const PipelineInterface& pipeline, const char* call) {
  // Names are built only on failure: these checks run for every draw.
  auto name = [&] { return describe("pipeline", pipeline.debugName); };
  for (const BindingSlot& slot : pipeline.bindings) {
    auto it = bindings_.find(slot.binding);
    if (it == bindings_.end()) {
      fail(MessageId::CmdMissingBinding, std::string(call) + ": " + name() + " declares " +
                                             bindingTypeName(slot.type) + " binding " + str(slot.binding) +
                                             ", but nothing is bound there");
      return false;
    }
    if (it->second.type != slot.type) {
      fail(MessageId::CmdBindingTypeMismatch, std::string(call) + ": " + name() + " declares binding " +
                                                  str(slot.binding) + " as " + bindingTypeName(slot.type) +
                                                  ", but a " + bindingTypeName(it->second.type) +
                                                  " is bound there");
      return false;
    }
  }
  return true;
}

bool ValidatingCommandList::checkDrawTargets(const PipelineInterface& pipeline, const char* call) {
  auto name = [&] { return describe("pipeline", pipeline.debugName); };
  if (pipeline.colorFormats != pass_->colors || pipeline.depthFormat != pass_->depth) {
    auto list = [](const std::vector<Format>& colors, Format depth) {
      std::string text = "[";
      for (Format f : colors) text.append(text.size() > 1 ? ", " : "").append(formatName(f));
      return text.append("] depth ").append(formatName(depth));
    };
    fail(MessageId::CmdAttachmentFormatMismatch, std::string(call) + ": " + name() + " renders to " +
                                                     list(pipeline.colorFormats, pipeline.depthFormat) +
                                                     ", the render pass has " +
                                                     list(pass_->colors, pass_->depth));
    return false;
  }
  // Sampling a texture while rendering into it is a feedback loop: undefined in GL, an error in Vulkan.
  for (const BindingSlot& slot : pipeline.bindings) {
    if (slot.type != BindingType::SampledTexture) continue;
    const TextureHandle sampled = bindings_.at(slot.binding).texture;
    if (std::find(pass_->attachments.begin(), pass_->attachments.end(), sampled) !=
        pass_->attachments.end()) {
      fail(MessageId::CmdSampledWhileTarget, std::string(call) + ": the texture at binding " +
                                                 str(slot.binding) +
                                                 " is also an attachment of the current render pass");
      return false;
    }
  }
  for (uint32_t slot = 0; slot < pipeline.vertexBuffers.size(); ++slot) {
    if (vertexSlots_ & (1u << slot)) continue;
    fail(MessageId::CmdMissingVertexBuffer, std::string(call) + ": " + name() + " reads vertex buffer slot " +
                                                str(slot) + ", but none is bound");
    return false;
  }
  return true;
}

const PipelineInterface* ValidatingCommandList::pipelineFor(bool compute, const char* call) {
  if (pipeline_.isNull()) {
    fail(compute ? MessageId::CmdDispatchWithoutPipeline : MessageId::CmdDrawWithoutPipeline,
         std::string(call) + " without a bound " + (compute ? "compute" : "graphics") + " pipeline");
    return nullptr;
  }
  const PipelineInterface* pipeline = use(pipeline_, "pipeline", call);
  if (!pipeline) return nullptr;
  if (pipeline->compute != compute) {
    fail(MessageId::CmdPipelineKindMismatch, std::string(call) + ": the bound " +
                                                 describe("pipeline", pipeline->debugName) + " is a " +
                                                 (pipeline->compute ? "compute" : "graphics") + " pipeline");
    return nullptr;
  }
  if (compute && pass_) {
    fail(MessageId::CmdDispatchInsideRenderPass,
         std::string(call) + " inside a render pass; end the pass first");
    return nullptr;
  }
  if (!compute && !pass_) {
    fail(MessageId::CmdDrawOutsideRenderPass, std::string(call) + " outside a render pass");
    return nullptr;
  }
  if (!checkBindings(*pipeline, call)) return nullptr;
  if (!compute && !checkDrawTargets(*pipeline, call)) return nullptr;
  return pipeline;
}

void ValidatingCommandList::draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                                 uint32_t firstInstance) {
  if (!recording() || !pipelineFor(false, "draw")) return;
  inner_->draw(vertexCount, instanceCount, firstVertex, firstInstance);
}

void ValidatingCommandList::drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                        int32_t vertexOffset, uint32_t firstInstance) {
  if (!recording() || !pipelineFor(false, "drawIndexed")) return;
  if (!indexType_) return fail(MessageId::CmdMissingIndexBuffer, "drawIndexed without an index buffer");
  inner_->drawIndexed(indexCount, instanceCount, firstIndex, vertexOffset, firstInstance);
}

void ValidatingCommandList::dispatch(uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) {
  if (!recording() || !pipelineFor(true, "dispatch")) return;
  if (!passes(checkDispatchGroups(groupsX, groupsY, groupsZ, limits_, names_))) return;
  inner_->dispatch(groupsX, groupsY, groupsZ);
}

// ---- copies -----------------------------------------------------------------------------------------------

void ValidatingCommandList::updateBuffer(BufferHandle dst, uint64_t offset, std::span<const std::byte> data) {
  const char* call = "updateBuffer";
  if (!recording() || !passes(checkOutsideRenderPass(pass_.has_value(), call))) return;
  const BufferDesc* to = use(dst, "buffer", call);
  if (!to) return;
  auto name = [&] { return describe("buffer", to->debugName); };
  if (!hasFlag(to->usage, BufferUsage::CopyDst))
    return fail(MessageId::CmdWrongUsage, "updateBuffer: " + name() + " lacks CopyDst usage");
  if (data.empty() || data.size() > kMaxUpdateBufferBytes)
    return fail(MessageId::CmdBadArgument,
                "updateBuffer: " + str(data.size()) + " bytes; 1 to " + str(kMaxUpdateBufferBytes) +
                    " are allowed (larger data goes through a staging buffer and copyBuffer)");
  if (offset > to->size || data.size() > to->size - offset)
    return fail(MessageId::CmdCopyOutOfRange, "updateBuffer: " + str(data.size()) + " bytes at offset " +
                                                  str(offset) + " do not fit " + name() + " (" +
                                                  str(to->size) + " bytes)");
  if (updateBytes_ + data.size() > UINT32_MAX)
    return fail(MessageId::CmdBadArgument, "updateBuffer: the list holds 4 GiB already");
  updateBytes_ += data.size();
  inner_->updateBuffer(dst, offset, data);
}

void ValidatingCommandList::copyBuffer(BufferHandle src, uint64_t srcOffset, BufferHandle dst,
                                       uint64_t dstOffset, uint64_t size) {
  if (!recording() || !passes(checkOutsideRenderPass(pass_.has_value(), "copyBuffer"))) return;
  const BufferDesc* from = use(src, "source buffer", "copyBuffer");
  const BufferDesc* to = from ? use(dst, "destination buffer", "copyBuffer") : nullptr;
  if (!to) return;
  if (!hasFlag(from->usage, BufferUsage::CopySrc) || !hasFlag(to->usage, BufferUsage::CopyDst))
    return fail(MessageId::CmdWrongUsage,
                "copyBuffer: the source needs CopySrc and the destination CopyDst usage (" +
                    describe("buffer", from->debugName) + " to " + describe("buffer", to->debugName) + ")");
  auto outside = [size](const BufferDesc& b, uint64_t offset) {
    return offset > b.size || size > b.size - offset;
  };
  if (outside(*from, srcOffset) || outside(*to, dstOffset))
    return fail(MessageId::CmdCopyOutOfRange, "copyBuffer: " + str(size) + " bytes from offset " +
                                                  str(srcOffset) + " of " + str(from->size) + " to offset " +
                                                  str(dstOffset) + " of " + str(to->size) +
                                                  " is out of range");
  if (!passes(checkCopySize(size))) return;
  if (src == dst && srcOffset < dstOffset + size && dstOffset < srcOffset + size)
    return fail(MessageId::CmdBadArgument,
                "copyBuffer: source and destination ranges overlap in the same buffer");
  inner_->copyBuffer(src, srcOffset, dst, dstOffset, size);
}

void ValidatingCommandList::copyTextureToBuffer(TextureHandle src, uint32_t mipLevel, BufferHandle dst,
                                                uint64_t dstOffset) {
  const char* call = "copyTextureToBuffer";
  if (!recording() || !passes(checkOutsideRenderPass(pass_.has_value(), call))) return;
  const TextureDesc* from = use(src, "texture", call);
  const BufferDesc* to = from ? use(dst, "buffer", call) : nullptr;
  if (!to) return;
  if (!hasFlag(from->usage, TextureUsage::CopySrc) || !hasFlag(to->usage, BufferUsage::CopyDst))
    return fail(MessageId::CmdWrongUsage,
                "copyTextureToBuffer: the texture needs CopySrc and the buffer CopyDst usage (" +
                    describe("texture", from->debugName) + " to " + describe("buffer", to->debugName) + ")");
  if (mipLevel >= from->mipLevels)
    return fail(MessageId::CmdBadArgument, "copyTextureToBuffer: " + describe("texture", from->debugName) +
                                               " has no mip level " + str(mipLevel));
  const uint64_t bytes =
      textureLevelBytes(from->format, mipExtent(from->width, mipLevel), mipExtent(from->height, mipLevel));
  if (dstOffset > to->size || bytes > to->size - dstOffset || bytes > uint64_t(INT32_MAX))
    return fail(MessageId::CmdCopyOutOfRange,
                "copyTextureToBuffer: mip " + str(mipLevel) + " of " + describe("texture", from->debugName) +
                    " takes " + str(bytes) + " bytes, which do not fit at offset " + str(dstOffset) + " of " +
                    describe("buffer", to->debugName) + " (" + str(to->size) + " bytes)");
  inner_->copyTextureToBuffer(src, mipLevel, dst, dstOffset);
}

void ValidatingCommandList::copyTexture(TextureHandle src, TextureHandle dst) {
  const char* call = "copyTexture";
  if (!recording() || !passes(checkOutsideRenderPass(pass_.has_value(), call))) return;
  const TextureDesc* from = use(src, "source texture", call);
  const TextureDesc* to = from ? use(dst, "destination texture", call) : nullptr;
  if (!to) return;
  auto names = [&] {
    return describe("texture", from->debugName) + " to " + describe("texture", to->debugName);
  };
  if (src == dst)
    return fail(MessageId::CmdBadArgument, "copyTexture: source and destination are one texture");
  if (!hasFlag(from->usage, TextureUsage::CopySrc) || !hasFlag(to->usage, TextureUsage::CopyDst))
    return fail(MessageId::CmdWrongUsage,
                "copyTexture: the source needs CopySrc and the destination CopyDst usage (" + names() + ")");
  if (from->format != to->format)
    return fail(MessageId::CmdFormatMismatch, "copyTexture: " + names() + ": formats " +
                                                  formatName(from->format) + " and " +
                                                  formatName(to->format) + " differ");
  if (from->width != to->width || from->height != to->height || from->mipLevels != to->mipLevels)
    return fail(MessageId::CmdCopyOutOfRange,
                "copyTexture: " + names() + ": sizes or mip counts differ (whole textures are copied)");
  inner_->copyTexture(src, dst);
}

// ---- synchronisation and instrumentation ------------------------------------------------------------------

void ValidatingCommandList::transition(TextureHandle texture, ResourceState state) {
  if (!recording()) return;
  const TextureDesc* object = use(texture, "texture", "transition");
  if (!object || !passes(checkTextureTransition(state, describe("texture", object->debugName)))) return;
  inner_->transition(texture, state);
}

void ValidatingCommandList::transition(BufferHandle buffer, ResourceState state) {
  if (!recording()) return;
  const BufferDesc* object = use(buffer, "buffer", "transition");
  if (!object || !passes(checkBufferTransition(state, describe("buffer", object->debugName)))) return;
  inner_->transition(buffer, state);
}

void ValidatingCommandList::writeTimestamp(QueryPoolHandle pool, uint32_t index) {
  if (!recording()) return;
  const std::optional<uint32_t> count = use(pool, "timestamp pool", "writeTimestamp");
  if (!count) return;
  if (index >= *count)
    return fail(MessageId::CmdQueryOutOfRange,
                "writeTimestamp: index " + str(index) + " in a pool of " + str(*count));
  inner_->writeTimestamp(pool, index);
}

void ValidatingCommandList::beginDebugLabel(std::string_view label) {
  if (!recording()) return;
  // Two groups stay free: a render pass's own label, and whatever the host pushed around submit.
  if (!passes(checkLabelDepth(labelDepth_, limits_, names_))) return;
  ++labelDepth_;
  inner_->beginDebugLabel(label);
}

void ValidatingCommandList::endDebugLabel() {
  if (!recording()) return;
  const std::optional<uint32_t> labelsAtPassBegin = pass_ ? std::optional(pass_->labelDepth) : std::nullopt;
  if (!passes(checkEndDebugLabel(labelDepth_, labelsAtPassBegin))) return;
  --labelDepth_;
  inner_->endDebugLabel();
}

}  // namespace dermis::rhi
