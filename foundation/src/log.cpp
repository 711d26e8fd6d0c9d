#include "dermis/foundation/log.h"

#include <cstdio>

namespace dermis {

const char* logLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warning:
      return "warning";
    case LogLevel::Error:
      return "error";
  }
  return "unknown";
}

void logToStderr(const LogMessage& message) {
  if (message.level < LogLevel::Warning) return;
  std::fprintf(stderr, "dermis %s [%u %s] %.*s\n", logLevelName(message.level), message.id, message.idName,
               int(message.text.size()), message.text.data());
}

void emitLog(const LogCallback& callback, const LogMessage& message) {
  if (callback)
    callback(message);
  else
    logToStderr(message);
}

}  // namespace dermis
