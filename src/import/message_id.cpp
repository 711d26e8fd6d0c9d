#include "dermis/import/message_id.h"

namespace dermis::import {

DERMIS_DEFINE_MESSAGE_ID_NAMES(DERMIS_IMPORT_MESSAGE_IDS)

}  // namespace dermis::import
