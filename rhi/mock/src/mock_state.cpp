#include "mock_state.h"

#include <algorithm>
#include <utility>

namespace dermis::rhi::mock {

MockState::MockState(const MockDeviceDesc& desc) : info(desc.info), log(desc.log), injection(desc.faults) {
  info.backend = Backend::Mock;
  if (info.name.empty()) info.name = "Dermis mock device";
  if (info.version.empty()) info.version = "mock";
}

uint64_t MockState::record(RecordedCall call) {
  calls.push_back(std::move(call));
  return clearedCalls + calls.size() - 1;
}

void MockState::setCallError(uint64_t seq, MessageId error) {
  if (seq < clearedCalls || seq - clearedCalls >= calls.size()) return;
  std::visit(
      [&](auto& call) {
        if constexpr (requires { call.error; }) call.error = error;
      },
      calls[seq - clearedCalls]);
}

void MockState::clearCalls() {
  clearedCalls += calls.size();
  calls.clear();
  faults.clear();
}

void MockState::report(MessageId id, std::string message, uint64_t seq, ListId list) {
  // A fault about a call recorded before clearCalls() points at the newest call (the submit finding it).
  const size_t index =
      seq >= clearedCalls ? size_t(seq - clearedCalls) : (calls.empty() ? 0 : calls.size() - 1);
  // Recorded before it is logged, so a log callback that looks at faults() sees it.
  faults.push_back({id, std::move(message), index, list});
  emitLog(log, LogLevel::Error, id, faults.back().message);
}

void MockState::logError(MessageId id, std::string_view message) const {
  emitLog(log, LogLevel::Error, id, message);
}

Error MockState::failCall(uint64_t seq, MessageId id, std::string message, ListId list) {
  if (id == MessageId::DeviceOutOfMemory)
    logError(id, message);
  else if (id != MessageId::DeviceLost)
    report(id, message, seq, list);
  setCallError(seq, id);
  return makeError(errorCodeFor(id), id, std::move(message));
}

Error MockState::failLost(uint64_t seq, const char* call) {
  return failCall(seq, MessageId::DeviceLost, std::string(call) + ": the device is lost");
}

MessageId MockState::allocationFailure(uint64_t bytes) {
  ++allocationsSinceArmed;
  if (injection.failAllocation != 0 && allocationsSinceArmed == injection.failAllocation)
    return MessageId::DeviceOutOfMemory;
  if (injection.memoryBudget != 0 && textureBytes + bufferBytes + bytes > injection.memoryBudget)
    return MessageId::DeviceOutOfMemory;
  return MessageId::None;
}

void MockState::loseDevice() {
  if (lost) return;
  lost = true;
  logError(MessageId::DeviceLost, "device lost (mock fault injection)");
}

void MockState::addBytes(uint64_t textureAdded, uint64_t bufferAdded) {
  textureBytes += textureAdded;
  bufferBytes += bufferAdded;
  peakBytes = std::max(peakBytes, textureBytes + bufferBytes);
}

void MockState::removeBytes(uint64_t textureRemoved, uint64_t bufferRemoved) {
  textureBytes -= textureRemoved;
  bufferBytes -= bufferRemoved;
}

ErrorCode errorCodeFor(MessageId id) {
  switch (id) {
    case MessageId::DeviceLost:
      return ErrorCode::DeviceLost;
    case MessageId::DeviceOutOfMemory:
      return ErrorCode::OutOfMemory;
    case MessageId::DeviceVersionTooLow:
    case MessageId::DeviceNoVulkanDevice:
    case MessageId::DeviceMissingFeature:
    case MessageId::QueryUnsupported:
      return ErrorCode::Unsupported;
    case MessageId::ShaderCompileFailed:
    case MessageId::ShaderLinkFailed:
    case MessageId::ShaderNoSpirv:
      return ErrorCode::ShaderCompile;
    case MessageId::TextureUnsupportedFormat:
    case MessageId::TextureFormatUsage:
      return ErrorCode::UnsupportedFormat;
    case MessageId::HandleNull:
    case MessageId::HandleStale:
    case MessageId::CmdUseAfterDestroy:
      return ErrorCode::InvalidHandle;
    case MessageId::BufferZeroSize:
    case MessageId::BufferNoUsage:
    case MessageId::BufferOutOfRange:
    case MessageId::BufferInitialDataSize:
    case MessageId::TextureZeroSize:
    case MessageId::TextureTooLarge:
    case MessageId::TextureBadMip:
    case MessageId::TextureUploadSize:
    case MessageId::TextureNoUsage:
    case MessageId::TextureBlockAlignment:
    case MessageId::SamplerInvalid:
    case MessageId::ShaderEmpty:
    case MessageId::ShaderWrongStage:
    case MessageId::PipelineInvalid:
    case MessageId::PipelineBindingConflict:
    case MessageId::QueryPoolInvalid:
    case MessageId::CmdCopyOutOfRange:
    case MessageId::CmdQueryOutOfRange:
    case MessageId::CmdUniformTooLarge:
    case MessageId::CmdBadArgument:
      return ErrorCode::InvalidArgument;
    case MessageId::BufferNotReadable:
    case MessageId::QueryNotReady:
    case MessageId::CmdDrawWithoutPipeline:
    case MessageId::CmdDispatchWithoutPipeline:
    case MessageId::CmdPipelineKindMismatch:
    case MessageId::CmdDrawOutsideRenderPass:
    case MessageId::CmdDispatchInsideRenderPass:
    case MessageId::CmdNestedRenderPass:
    case MessageId::CmdEndWithoutBegin:
    case MessageId::CmdUnclosedRenderPass:
    case MessageId::CmdSampledWhileTarget:
    case MessageId::CmdMissingTransition:
    case MessageId::CmdWrongUsage:
    case MessageId::CmdAttachmentFormatMismatch:
    case MessageId::CmdAttachmentSizeMismatch:
    case MessageId::CmdMissingBinding:
    case MessageId::CmdBindingTypeMismatch:
    case MessageId::CmdMissingVertexBuffer:
    case MessageId::CmdMissingIndexBuffer:
    case MessageId::CmdUnbalancedDebugLabel:
    case MessageId::CmdFormatMismatch:
    case MessageId::CmdListReused:
      return ErrorCode::InvalidUsage;
    // The GL backend's host-texture imports; the mock raises none of them.
    case MessageId::GlImportWrongDevice:
    case MessageId::GlImportNotTexture:
    case MessageId::GlImportMismatch:
      return ErrorCode::InvalidArgument;
    case MessageId::GlImportChanged:
      return ErrorCode::InvalidUsage;
    // The Vulkan backend's host-image checks and validation-layer reports; the mock raises none of them.
    case MessageId::CmdHostImageInvalid:
      return ErrorCode::InvalidUsage;
    case MessageId::DeviceValidationMessage:
      return ErrorCode::Backend;
    case MessageId::None:
    case MessageId::DeviceLoaderFailed:
    case MessageId::DeviceBackendError:
    case MessageId::DeviceDebugMessage:
    case MessageId::DeviceInfo:
    case MessageId::DeviceContextFailed:
      return ErrorCode::Backend;
  }
  return ErrorCode::Backend;
}

}  // namespace dermis::rhi::mock
