// Stable message ids of the GLFW integration, dermis::glfw (who owns which numbers:
// dermis/foundation/message_id.h).
#pragma once

#include <cstdint>

#include "dermis/foundation/message_id.h"

namespace dermis::glfw {

// X(name, number, dotted.identifier)
#define DERMIS_GLFW_MESSAGE_IDS(X) \
  /* 3510-3519 */                  \
  X(GlfwInit, 3510, "glfw.init")   \
  X(GlfwWindow, 3511, "glfw.window")

DERMIS_DECLARE_MESSAGE_IDS(DERMIS_GLFW_MESSAGE_IDS);

}  // namespace dermis::glfw
