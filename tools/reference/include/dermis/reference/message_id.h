// Stable message ids of the CPU reference, dermis::reference (who owns which numbers:
// dermis/foundation/message_id.h).
#pragma once

#include <cstdint>

#include "dermis/foundation/message_id.h"

namespace dermis::reference {

// X(name, number, dotted.identifier)
#define DERMIS_REFERENCE_MESSAGE_IDS(X)            \
  /* 3601-3624 */                                  \
  X(ReferenceSettings, 3601, "reference.settings") \
  X(ReferenceCache, 3602, "reference.cache")       \
  X(ReferenceMismatch, 3603, "reference.mismatch")

DERMIS_DECLARE_MESSAGE_IDS(DERMIS_REFERENCE_MESSAGE_IDS);

}  // namespace dermis::reference
