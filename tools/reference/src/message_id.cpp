#include "dermis/reference/message_id.h"

namespace dermis::reference {

DERMIS_DEFINE_MESSAGE_ID_NAMES(DERMIS_REFERENCE_MESSAGE_IDS)

}  // namespace dermis::reference
