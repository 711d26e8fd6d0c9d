#include "dermis/rhi/validation/error_codes.h"

#include <optional>
#include <utility>

namespace dermis::rhi {
namespace {

// Recording errors: a call out of order or against a declared usage is InvalidUsage; an argument out of
// range, or two arguments that do not fit together, is InvalidArgument.
std::optional<ErrorCode> commandErrorCode(MessageId id) {
  switch (id) {
    case MessageId::CmdUseAfterDestroy:
      return ErrorCode::InvalidHandle;
    case MessageId::CmdCopyOutOfRange:
    case MessageId::CmdQueryOutOfRange:
    case MessageId::CmdUniformTooLarge:
    case MessageId::CmdBadArgument:
    case MessageId::CmdAttachmentSizeMismatch:
    case MessageId::CmdFormatMismatch:
      return ErrorCode::InvalidArgument;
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
    case MessageId::CmdMissingBinding:
    case MessageId::CmdBindingTypeMismatch:
    case MessageId::CmdMissingVertexBuffer:
    case MessageId::CmdMissingIndexBuffer:
    case MessageId::CmdUnbalancedDebugLabel:
    case MessageId::CmdListReused:
    case MessageId::CmdHostImageInvalid:  // the Vulkan backend's host-image checks
      return ErrorCode::InvalidUsage;
    default:
      return std::nullopt;
  }
}

// Device, creation and transfer errors.
ErrorCode deviceErrorCode(MessageId id) {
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
    case MessageId::GlImportWrongDevice:  // the GL backend's host-texture imports
    case MessageId::GlImportNotTexture:
    case MessageId::GlImportMismatch:
      return ErrorCode::InvalidArgument;
    case MessageId::BufferNotReadable:
    case MessageId::QueryNotReady:
    case MessageId::GlImportChanged:
      return ErrorCode::InvalidUsage;
    default:
      return ErrorCode::Backend;
  }
}

}  // namespace

ErrorCode errorCodeFor(MessageId id) {
  if (std::optional<ErrorCode> code = commandErrorCode(id)) return *code;
  return deviceErrorCode(id);
}

Error validationError(MessageId id, std::string message) {
  return makeError(errorCodeFor(id), id, std::move(message));
}

}  // namespace dermis::rhi
