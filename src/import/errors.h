// Error and warning helpers shared by the glTF import steps.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dermis/foundation/result.h"
#include "dermis/import/message_id.h"
#include "dermis/result.h"

namespace dermis::import::detail {

// `id` is the import library's own (MessageId) or, for faults of the core's data types, the core's.
template <MessageIdEnum Id>
Error importError(Id id, std::string message, ErrorCode code = ErrorCode::InvalidData) {
  return makeError(code, id, std::move(message));
}

// The same error with "context: " in front of its message, so inner steps can say what and outer steps where.
inline Error withContext(Error error, std::string_view context) {
  error.message = std::string(context) + ": " + error.message;
  return error;
}

struct Warning {
  template <MessageIdEnum Id>
  Warning(Id messageId, std::string message)
      : id(uint32_t(messageId)), idName(messageIdName(messageId)), text(std::move(message)) {}

  uint32_t id = 0;
  const char* idName = "none";
  std::string text;
};
using Warnings = std::vector<Warning>;

}  // namespace dermis::import::detail
