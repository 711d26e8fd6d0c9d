#include "dermis/integrations/gl_host_message_id.h"

namespace dermis::gl {

DERMIS_DEFINE_MESSAGE_ID_NAMES(DERMIS_GL_HOST_MESSAGE_IDS)

}  // namespace dermis::gl
