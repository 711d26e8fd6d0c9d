// The RHI's errors are foundation's (dermis/foundation/result.h), with the RHI's own message ids.
#pragma once

#include "dermis/foundation/result.h"
#include "dermis/rhi/message_id.h"

namespace dermis::rhi {

using dermis::Error;
using dermis::ErrorCode;
using dermis::errorCodeName;
using dermis::makeError;
using dermis::okStatus;
using dermis::Result;
using dermis::Status;

}  // namespace dermis::rhi
