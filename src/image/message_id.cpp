#include "dermis/image_message_id.h"

namespace dermis::image {

DERMIS_DEFINE_MESSAGE_ID_NAMES(DERMIS_IMAGE_MESSAGE_IDS)

}  // namespace dermis::image
