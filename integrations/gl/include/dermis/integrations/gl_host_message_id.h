// Stable message ids of the GL host integration, dermis::gl_host (who owns which numbers:
// dermis/foundation/message_id.h).
#pragma once

#include <cstdint>

#include "dermis/foundation/message_id.h"

namespace dermis::gl {

// X(name, number, dotted.identifier)
#define DERMIS_GL_HOST_MESSAGE_IDS(X)     \
  /* 3520-3549 */                         \
  X(GlHostLoader, 3520, "gl_host.loader") \
  X(GlHostTarget, 3521, "gl_host.target")

DERMIS_DECLARE_MESSAGE_IDS(DERMIS_GL_HOST_MESSAGE_IDS);

}  // namespace dermis::gl
