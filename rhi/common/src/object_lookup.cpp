#include "dermis/rhi/common/object_lookup.h"

namespace dermis::rhi::common {

std::string describe(std::string_view kind, const std::string& debugName) {
  std::string text(kind);
  if (debugName.empty()) return text + " (unnamed)";
  return text + " '" + debugName + "'";
}

}  // namespace dermis::rhi::common
