#include "dermis/rhi/validation/command_rules.h"

#include <string>

#include "dermis/rhi/validation/error_codes.h"

namespace dermis::rhi {
namespace {

std::string str(uint64_t value) {
  return std::to_string(value);
}

// "buffer 'verts'", or "buffer (unnamed)".
std::string bufferName(const BufferDesc& buffer) {
  return buffer.debugName.empty() ? std::string("buffer (unnamed)") : "buffer '" + buffer.debugName + "'";
}

}  // namespace

Status checkOutsideRenderPass(bool passOpen, const char* call) {
  if (!passOpen) return okStatus();
  return validationError(MessageId::CmdBadArgument,
                         std::string(call) + " inside a render pass; copies and transfers go between passes");
}

Status checkBindingNumber(BindingType type, uint32_t binding, const DeviceLimits& limits,
                          const LimitNames& names, const char* call) {
  const uint32_t limit = type == BindingType::UniformBuffer    ? limits.maxUniformBindings
                         : type == BindingType::StorageBuffer  ? limits.maxStorageBindings
                         : type == BindingType::SampledTexture ? limits.maxTextureUnits
                                                               : limits.maxImageUnits;
  if (binding < limit) return okStatus();
  return validationError(MessageId::CmdBadArgument, std::string(call) + ": binding " + str(binding) +
                                                        " is beyond the " + names.owner + "'s " + str(limit) +
                                                        " " + bindingTypeName(type) + " binding points");
}

Status checkBindingOffsetAlignment(BindingType type, uint64_t offset, const DeviceLimits& limits,
                                   const LimitNames& names, const char* call) {
  const uint32_t alignment =
      type == BindingType::UniformBuffer ? limits.uniformAlignment : limits.storageAlignment;
  if (offset % alignment == 0) return okStatus();
  return validationError(MessageId::CmdBadArgument, std::string(call) + ": offset " + str(offset) +
                                                        " is not a multiple of the " + names.owner + "'s " +
                                                        str(alignment) + "-byte offset alignment");
}

Status checkVertexSlot(uint32_t slot, const DeviceLimits& limits, const LimitNames& names) {
  if (slot < limits.maxVertexBindings) return okStatus();
  return validationError(MessageId::CmdBadArgument, "bindVertexBuffer: slot " + str(slot) +
                                                        " is beyond the " + names.owner + "'s " +
                                                        str(limits.maxVertexBindings));
}

Status checkIndexBufferOffset(IndexType type, uint64_t offset, const BufferDesc& buffer) {
  const uint32_t indexBytes = type == IndexType::UInt16 ? 2 : 4;
  if (offset % indexBytes == 0 && offset < buffer.size) return okStatus();
  return validationError(MessageId::CmdBadArgument,
                         "bindIndexBuffer: offset " + str(offset) +
                             " is unaligned for the index type or past the end of " + bufferName(buffer));
}

Status checkPushUniformsSize(uint32_t binding, size_t bytes) {
  if (bytes == 0) return validationError(MessageId::CmdBadArgument, "pushUniforms: no data");
  if (bytes <= kMaxPushUniformBytes) return okStatus();
  return validationError(MessageId::CmdUniformTooLarge, "pushUniforms: " + str(bytes) + " bytes at binding " +
                                                            str(binding) + " exceed the " +
                                                            str(kMaxPushUniformBytes) +
                                                            "-byte limit; use a uniform buffer");
}

Status checkViewport(const Viewport& viewport) {
  if (viewport.width >= 0 && viewport.height >= 0) return okStatus();
  return validationError(MessageId::CmdBadArgument, "setViewport: negative width or height");
}

Status checkCopySize(uint64_t size) {
  if (size != 0) return okStatus();
  return validationError(MessageId::CmdBadArgument, "copyBuffer: size is 0");
}

Status checkLabelDepth(uint32_t openLabels, const DeviceLimits& limits, const LimitNames& names) {
  if (openLabels + 3 < limits.maxDebugGroupDepth) return okStatus();
  return validationError(MessageId::CmdBadArgument,
                         std::string("beginDebugLabel: labels nest deeper than ") + names.labelLimit);
}

Status checkEndDebugLabel(uint32_t openLabels, std::optional<uint32_t> labelsAtPassBegin) {
  if (openLabels != 0 && openLabels != labelsAtPassBegin) return okStatus();
  return validationError(MessageId::CmdUnbalancedDebugLabel,
                         labelsAtPassBegin
                             ? "endDebugLabel inside a render pass closes a label opened before the pass"
                             : "endDebugLabel without beginDebugLabel");
}

Status checkPassLabelsClosed(uint32_t openLabels, uint32_t labelsAtPassBegin) {
  if (openLabels == labelsAtPassBegin) return okStatus();
  return validationError(MessageId::CmdUnbalancedDebugLabel,
                         "endRenderPass: a debug label opened inside the pass is still open");
}

Status checkTextureTransition(ResourceState state, const std::string& what) {
  if (state != ResourceState::VertexBuffer && state != ResourceState::IndexBuffer &&
      state != ResourceState::UniformBuffer)
    return okStatus();
  return validationError(MessageId::CmdBadArgument, "transition: " + what + " cannot be in " +
                                                        resourceStateName(state) + ", a buffer state");
}

Status checkBufferTransition(ResourceState state, const std::string& what) {
  if (state != ResourceState::RenderTarget && state != ResourceState::DepthWrite) return okStatus();
  return validationError(MessageId::CmdBadArgument, "transition: " + what + " cannot be in " +
                                                        resourceStateName(state) + ", a texture state");
}

Status checkDispatchGroups(uint32_t x, uint32_t y, uint32_t z, const DeviceLimits& limits,
                           const LimitNames& names) {
  const auto& limit = limits.maxComputeGroups;
  if (x <= limit[0] && y <= limit[1] && z <= limit[2]) return okStatus();
  return validationError(MessageId::CmdBadArgument, "dispatch: " + str(x) + "x" + str(y) + "x" + str(z) +
                                                        " groups exceed " + names.maxComputeGroups + " " +
                                                        str(limit[0]) + "x" + str(limit[1]) + "x" +
                                                        str(limit[2]));
}

}  // namespace dermis::rhi
