#include "headless_device.h"

#include <string>

#include "cli.h"
#ifdef DERMIS_HAS_VULKAN
#include "dermis/rhi/vulkan/vulkan_device.h"
#endif

namespace dermis::cli {

Result<Backend> parseBackend(std::string_view name) {
  if (name == "gl") return Backend::Gl;
  if (name == "vulkan") return Backend::Vulkan;
  return optionError("--backend '" + std::string(name) + "' is neither gl nor vulkan");
}

Result<HeadlessDevice> createHeadlessDevice(Backend backend) {
  HeadlessDevice made;
  if (backend == Backend::Gl) {
    DERMIS_ASSIGN_OR_RETURN(made.gl_, egl::createHeadlessGlDevice());
    return made;
  }
#ifdef DERMIS_HAS_VULKAN
  DERMIS_ASSIGN_OR_RETURN(made.vulkan_, rhi::vulkan::createDevice({}));
  return made;
#else
  return rhi::makeError(rhi::ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                        "this build has no Vulkan backend (configure with -DDERMIS_WITH_VULKAN=ON)");
#endif
}

}  // namespace dermis::cli
