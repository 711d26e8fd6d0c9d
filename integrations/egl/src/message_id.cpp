#include "dermis/integrations/egl_message_id.h"

namespace dermis::egl {

DERMIS_DEFINE_MESSAGE_ID_NAMES(DERMIS_EGL_MESSAGE_IDS)

}  // namespace dermis::egl
