// Error and warning helpers shared by the glTF import steps.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dermis/result.h"

namespace dermis::import::detail {

inline Error importError(MessageId id, std::string message, ErrorCode code = ErrorCode::InvalidData) {
  return makeError(code, id, std::move(message));
}

// The same error with "context: " in front of its message, so inner steps can say what and outer steps where.
inline Error withContext(Error error, std::string_view context) {
  error.message = std::string(context) + ": " + error.message;
  return error;
}

struct Warning {
  MessageId id = MessageId::GltfWarning;
  std::string text;
};
using Warnings = std::vector<Warning>;

}  // namespace dermis::import::detail
