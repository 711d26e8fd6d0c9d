// The RHI logs through foundation's sink (dermis/foundation/log.h), with the RHI's own message ids.
#pragma once

#include "dermis/foundation/log.h"
#include "dermis/rhi/message_id.h"

namespace dermis::rhi {

using dermis::emitLog;
using dermis::LogCallback;
using dermis::LogLevel;
using dermis::logLevelName;
using dermis::LogMessage;
using dermis::logToStderr;

}  // namespace dermis::rhi
