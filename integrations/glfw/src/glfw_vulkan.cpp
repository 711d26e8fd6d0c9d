// Vulkan surfaces on GLFW windows: GLFW's platform code picks the WSI extension (X11: xlib or xcb).
#define GLFW_INCLUDE_NONE
#include <vulkan/vulkan.h>
// After vulkan.h, so glfw3.h declares its Vulkan functions (glfwCreateWindowSurface) with Vulkan's types.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "dermis/integrations/glfw_vulkan.h"

namespace dermis::glfw {
namespace {

// ": " and GLFW's description of its last error, or nothing when it reported none.
std::string glfwDescription() {
  const char* description = nullptr;
  return glfwGetError(&description) != GLFW_NO_ERROR && description ? std::string(": ") + description : "";
}

}  // namespace

Result<std::vector<std::string>> requiredVulkanInstanceExtensions() {
  if (!glfwVulkanSupported())
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                     "GLFW found no Vulkan loader (libvulkan.so.1; Debian: libvulkan1)" + glfwDescription());
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names || count == 0)
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                     "no Vulkan driver offers window surfaces on this display (is one installed, such as "
                     "Mesa's lavapipe from mesa-vulkan-drivers, and not hidden by VK_ICD_FILENAMES?)" +
                         glfwDescription());
  return std::vector<std::string>(names, names + count);
}

Result<VkSurfaceKHR> createVulkanSurface(const Window& window, VkInstance instance) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance, window.handle(), nullptr, &surface);
  if (result != VK_SUCCESS)
    return makeError(
        ErrorCode::Backend, MessageId::GlfwWindow,
        "glfwCreateWindowSurface failed (VkResult " + std::to_string(int(result)) + ")" + glfwDescription());
  return surface;
}

}  // namespace dermis::glfw
