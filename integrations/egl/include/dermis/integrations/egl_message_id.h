// Stable message ids of the EGL integration, dermis::egl (who owns which numbers:
// dermis/foundation/message_id.h).
#pragma once

#include <cstdint>

#include "dermis/foundation/message_id.h"

namespace dermis::egl {

// X(name, number, dotted.identifier)
#define DERMIS_EGL_MESSAGE_IDS(X)          \
  /* 3500-3509 */                          \
  X(EglNoDisplay, 3500, "egl.no_display")  \
  X(EglInitialize, 3501, "egl.initialize") \
  X(EglNoConfig, 3502, "egl.no_config")    \
  X(EglContext, 3503, "egl.context")       \
  X(EglMakeCurrent, 3504, "egl.make_current")

DERMIS_DECLARE_MESSAGE_IDS(DERMIS_EGL_MESSAGE_IDS);

}  // namespace dermis::egl
