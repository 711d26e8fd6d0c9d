// Each message id has one error code, whichever backend raises it: a host that branches on the code of a
// usage error (InvalidArgument, InvalidUsage, ...) sees the same on GL, Vulkan and the mock.
#pragma once

#include <string>

#include "dermis/rhi/message_id.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi {

ErrorCode errorCodeFor(MessageId id);

// makeError with the id's own code.
Error validationError(MessageId id, std::string message);

}  // namespace dermis::rhi
