// dermis-view's swapchain on the window's surface: its images, their views and framebuffers for the viewer's
// render pass, and one "rendered" semaphore per image (the frame's submit signals it, the present waits for
// it). Recreated when the window's size changes or the surface reports it out of date.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "dermis/result.h"
#include "vulkan_context.h"

namespace dermis::view {

class VulkanSwapchain {
 public:
  // An 8-bit UNORM format (B8G8R8A8 or R8G8B8A8, sRGB non-linear colour space) the surface offers. UNORM, not
  // sRGB: the presenter encodes sRGB itself (its shader is shared with GL, whose window may not be
  // sRGB-capable), and Dear ImGui's colours are meant for a UNORM target. Errors: DeviceMissingFeature.
  static Result<VkSurfaceFormatKHR> chooseFormat(const VulkanContext& vk);

  // No swapchain yet: recreate() makes the first. `renderPass` draws into images of `format`; `vsync` picks
  // FIFO, otherwise IMMEDIATE or MAILBOX where the surface has them.
  VulkanSwapchain(const VulkanContext& vk, VkSurfaceFormatKHR format, VkRenderPass renderPass, bool vsync);
  ~VulkanSwapchain();
  VulkanSwapchain(const VulkanSwapchain&) = delete;
  VulkanSwapchain& operator=(const VulkanSwapchain&) = delete;

  // A swapchain for a window of width x height pixels, replacing the current one. The GPU must be done with
  // the current one's images (the caller waits for the queue).
  Status recreate(uint32_t width, uint32_t height);
  bool needsRecreate(uint32_t width, uint32_t height) const {
    return outOfDate_ || requested_.width != width || requested_.height != height;
  }
  // An acquire or present returned VK_ERROR_OUT_OF_DATE_KHR or VK_SUBOPTIMAL_KHR.
  void markOutOfDate() { outOfDate_ = true; }

  VkSwapchainKHR handle() const { return swapchain_; }
  VkFormat format() const { return format_.format; }
  // The surface may choose a size other than the window's; everything drawn uses this one.
  VkExtent2D extent() const { return extent_; }
  // The images allow TRANSFER_SRC: screenshots can copy them.
  bool canReadBack() const { return canReadBack_; }
  VkImage image(uint32_t index) const { return images_[index]; }
  VkFramebuffer framebuffer(uint32_t index) const { return framebuffers_[index]; }
  VkSemaphore rendered(uint32_t index) const { return rendered_[index]; }

 private:
  void destroyImages();

  const VulkanContext& vk_;
  VkSurfaceFormatKHR format_;
  VkRenderPass renderPass_;
  bool vsync_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  VkExtent2D requested_{};  // the window size the swapchain was made for
  bool canReadBack_ = false;
  bool outOfDate_ = true;
  std::vector<VkImage> images_;
  std::vector<VkImageView> imageViews_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> rendered_;
};

}  // namespace dermis::view
