#include "dermis/rhi/result.h"

#include <string>

namespace dermis::rhi {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument:
      return "invalid argument";
    case ErrorCode::UnsupportedFormat:
      return "unsupported format";
    case ErrorCode::Unsupported:
      return "unsupported";
    case ErrorCode::InvalidHandle:
      return "invalid handle";
    case ErrorCode::InvalidUsage:
      return "invalid usage";
    case ErrorCode::ShaderCompile:
      return "shader compile";
    case ErrorCode::OutOfMemory:
      return "out of memory";
    case ErrorCode::DeviceLost:
      return "device lost";
    case ErrorCode::Backend:
      return "backend";
    case ErrorCode::Io:
      return "i/o";
    case ErrorCode::InvalidData:
      return "invalid data";
  }
  return "unknown";
}

std::string Error::describe() const {
  // Built with append(): GCC 12 reports a false -Wrestrict on chained operator+ here.
  std::string text = "[";
  text.append(std::to_string(id)).append(" ").append(idName).append("] ").append(message);
  return text;
}

Error makeError(ErrorCode code, MessageId id, std::string message) {
  return Error{code, uint32_t(id), messageIdName(id), std::move(message)};
}

const char* messageIdName(MessageId id) {
  switch (id) {
#define DERMIS_RHI_MESSAGE_CASE(name, number, text) \
  case MessageId::name:                             \
    return text;
    DERMIS_RHI_MESSAGE_IDS(DERMIS_RHI_MESSAGE_CASE)
#undef DERMIS_RHI_MESSAGE_CASE
  }
  return "unknown";
}

}  // namespace dermis::rhi
