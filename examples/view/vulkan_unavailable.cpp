// dermis-view built without the Vulkan backend (DERMIS_WITH_VULKAN=OFF): --backend vulkan is an error.
#include "view_backend.h"

namespace dermis::view {

Result<std::unique_ptr<ViewBackend>> createVulkanBackend(const glfw::WindowDesc&, bool) {
  return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                   "this dermis-view was built without the Vulkan backend (DERMIS_WITH_VULKAN=OFF)");
}

}  // namespace dermis::view
