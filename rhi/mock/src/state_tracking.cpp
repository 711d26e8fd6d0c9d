#include "state_tracking.h"

namespace dermis::rhi::mock {

std::string StateNeed::describe() const {
  if (single()) return resourceStateName(first);
  return std::string(resourceStateName(first)) + " or " + resourceStateName(second);
}

}  // namespace dermis::rhi::mock
