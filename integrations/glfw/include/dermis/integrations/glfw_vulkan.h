// A Vulkan surface on a GLFW window made with WindowApi::None, for hosts that present through their own
// swapchain (dermis-view --backend vulkan). Vulkan-specific, so unlike glfw_window.h it includes vulkan.h.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "dermis/foundation/result.h"
#include "dermis/integrations/glfw_window.h"

namespace dermis::glfw {

// The instance extensions GLFW needs for window surfaces on this platform (VK_KHR_surface and, under X11,
// VK_KHR_xlib_surface or VK_KHR_xcb_surface). Call after Window::create (GLFW is initialised then).
// Errors: DeviceNoVulkanDevice when GLFW finds no Vulkan loader, or no driver offers surfaces.
Result<std::vector<std::string>> requiredVulkanInstanceExtensions();

// glfwCreateWindowSurface on `window`, which must have been created with WindowApi::None, for an instance
// created with requiredVulkanInstanceExtensions(). The caller destroys the surface (vkDestroySurfaceKHR)
// before the instance and the window. Errors: GlfwWindow with GLFW's description and the VkResult.
Result<VkSurfaceKHR> createVulkanSurface(const Window& window, VkInstance instance);

}  // namespace dermis::glfw
