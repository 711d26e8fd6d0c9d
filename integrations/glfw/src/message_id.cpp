#include "dermis/integrations/glfw_message_id.h"

namespace dermis::glfw {

DERMIS_DEFINE_MESSAGE_ID_NAMES(DERMIS_GLFW_MESSAGE_IDS)

}  // namespace dermis::glfw
