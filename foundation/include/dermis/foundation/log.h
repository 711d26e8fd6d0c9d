// A host-installable log sink. Every line carries a stable message id (dermis/foundation/message_id.h) so
// hosts can filter or count them.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>

#include "dermis/foundation/message_id.h"

namespace dermis {

enum class LogLevel : uint8_t { Debug, Info, Warning, Error };

const char* logLevelName(LogLevel level);

struct LogMessage {
  LogLevel level = LogLevel::Info;
  uint32_t id = 0;              // stable number (see Error::id)
  const char* idName = "none";  // its dotted name
  std::string_view text;
};

using LogCallback = std::function<void(const LogMessage&)>;

// Writes "dermis warning [1200 rhi.texture.zero_size] ..." to stderr; the default sink (warnings and errors).
void logToStderr(const LogMessage& message);

// Sends `message` to `callback`, or to the default sink when it is empty.
void emitLog(const LogCallback& callback, const LogMessage& message);

// Sends `text` with any library's message `id` to `callback` (or the default sink when it is empty).
template <MessageIdEnum Id>
void emitLog(const LogCallback& callback, LogLevel level, Id id, std::string_view text) {
  emitLog(callback, LogMessage{level, uint32_t(id), messageIdName(id), text});
}

}  // namespace dermis
