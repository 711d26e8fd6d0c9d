#include "dermis/rhi/message_id.h"

namespace dermis::rhi {

const char* messageIdName(MessageId id) {
  switch (id) {
#define DERMIS_RHI_MESSAGE_CASE(name, number, text) \
  case MessageId::name:                             \
    return text;
    DERMIS_RHI_MESSAGE_IDS(DERMIS_RHI_MESSAGE_CASE)
#undef DERMIS_RHI_MESSAGE_CASE
  }
  return "unknown";
}

}  // namespace dermis::rhi
