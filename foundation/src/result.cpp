#include "dermis/foundation/result.h"

#include <string>

namespace dermis {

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

}  // namespace dermis
