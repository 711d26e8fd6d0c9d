#include "dermis/result.h"

namespace dermis {

DERMIS_DEFINE_MESSAGE_ID_NAMES(DERMIS_MESSAGE_IDS)

}  // namespace dermis
