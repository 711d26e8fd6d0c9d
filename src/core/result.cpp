#include "dermis/result.h"

namespace dermis {

const char* messageIdName(MessageId id) {
  switch (id) {
#define DERMIS_MESSAGE_CASE(name, number, text) \
  case MessageId::name:                         \
    return text;
    DERMIS_MESSAGE_IDS(DERMIS_MESSAGE_CASE)
#undef DERMIS_MESSAGE_CASE
  }
  return "unknown";
}

Error makeError(ErrorCode code, MessageId id, std::string message) {
  return Error{code, uint32_t(id), messageIdName(id), std::move(message)};
}

}  // namespace dermis
