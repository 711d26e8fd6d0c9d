// The Vulkan objects dermis-view owns for the window's lifetime: instance (with GLFW's surface extensions
// and, with validation, VK_EXT_debug_utils), the window's surface, a Vulkan 1.3 device whose queue does
// graphics, compute and presents to that surface, and the features Dermis needs enabled. Dermis adopts the
// device.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>

#include "dermis/integrations/glfw_window.h"
#include "dermis/result.h"

namespace dermis::view {

class VulkanContext {
 public:
  // Errors: DeviceNoVulkanDevice (no loader, driver or device that presents to the window),
  // DeviceVersionTooLow (below Vulkan 1.3), DeviceMissingFeature (no dynamic rendering, synchronization2 or
  // VK_KHR_swapchain), DeviceBackendError (a failed Vulkan call, with its VkResult). Nothing is left behind
  // on failure.
  static Result<std::unique_ptr<VulkanContext>> create(const glfw::Window& window, bool validate);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkInstance instance = VK_NULL_HANDLE;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkQueue queue = VK_NULL_HANDLE;
  VkPhysicalDeviceFeatures enabledFeatures{};
  std::string deviceName;
  bool debugUtils = false;  // VK_EXT_debug_utils is on (validation): Dermis names its objects

  // Validation messages seen so far (warnings and errors; each is printed to stderr as it arrives).
  uint32_t validationMessages() const { return *validationMessages_; }

 private:
  VulkanContext() = default;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  // Where the messenger counts; heap-held so its address stays put.
  std::unique_ptr<uint32_t> validationMessages_ = std::make_unique<uint32_t>(0);
};

// A failed Vulkan call as an error: what was called and its VkResult.
Error vulkanError(const std::string& what, VkResult result);

// Returns vulkanError from the enclosing function when `call` does not return VK_SUCCESS.
#define VIEW_VK(call)                                                              \
  do {                                                                             \
    const VkResult view_vk_result_ = (call);                                       \
    if (view_vk_result_ != VK_SUCCESS) return vulkanError(#call, view_vk_result_); \
  } while (0)

}  // namespace dermis::view
