#include "vulkan_swapchain.h"

#include <algorithm>

namespace dermis::view {

Result<VkSurfaceFormatKHR> VulkanSwapchain::chooseFormat(const VulkanContext& vk) {
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(vk.physicalDevice, vk.surface, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  VIEW_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(vk.physicalDevice, vk.surface, &count, formats.data()));
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
    for (const VkSurfaceFormatKHR& format : formats)
      if (format.format == wanted && format.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return format;
  return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceMissingFeature,
                   "the window's surface offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM format (" +
                       std::to_string(count) + " formats offered)");
}

VulkanSwapchain::VulkanSwapchain(const VulkanContext& vk, VkSurfaceFormatKHR format, VkRenderPass renderPass,
                                 bool vsync)
    : vk_(vk), format_(format), renderPass_(renderPass), vsync_(vsync) {}

VulkanSwapchain::~VulkanSwapchain() {
  destroyImages();
  vkDestroySwapchainKHR(vk_.device, swapchain_, nullptr);
}

void VulkanSwapchain::destroyImages() {
  for (VkFramebuffer framebuffer : framebuffers_) vkDestroyFramebuffer(vk_.device, framebuffer, nullptr);
  for (VkImageView view : imageViews_) vkDestroyImageView(vk_.device, view, nullptr);
  for (VkSemaphore semaphore : rendered_) vkDestroySemaphore(vk_.device, semaphore, nullptr);
  framebuffers_.clear();
  imageViews_.clear();
  rendered_.clear();
  images_.clear();
}

Status VulkanSwapchain::recreate(uint32_t width, uint32_t height) {
  VkSurfaceCapabilitiesKHR caps;
  VIEW_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(vk_.physicalDevice, vk_.surface, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX)  // the surface takes the swapchain's size
    extent = {std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width),
              std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height)};
  uint32_t imageCount = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount != 0) imageCount = std::min(imageCount, caps.maxImageCount);
  uint32_t modeCount = 0;
  vkGetPhysicalDeviceSurfacePresentModesKHR(vk_.physicalDevice, vk_.surface, &modeCount, nullptr);
  std::vector<VkPresentModeKHR> modes(modeCount);
  vkGetPhysicalDeviceSurfacePresentModesKHR(vk_.physicalDevice, vk_.surface, &modeCount, modes.data());
  // FIFO (always there) waits for the display; batch runs (no vsync) go as fast as they can.
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  if (!vsync_)
    for (VkPresentModeKHR fast : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR})
      if (mode == VK_PRESENT_MODE_FIFO_KHR && std::find(modes.begin(), modes.end(), fast) != modes.end())
        mode = fast;
  canReadBack_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = vk_.surface;
  info.minImageCount = imageCount;
  info.imageFormat = format_.format;
  info.imageColorSpace = format_.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (canReadBack_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR))
    for (VkCompositeAlphaFlagBitsKHR alpha :
         {VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR, VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
          VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
      if (caps.supportedCompositeAlpha & alpha) {
        info.compositeAlpha = alpha;
        break;
      }
  info.presentMode = mode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  VIEW_VK(vkCreateSwapchainKHR(vk_.device, &info, nullptr, &created));
  destroyImages();
  vkDestroySwapchainKHR(vk_.device, swapchain_, nullptr);
  swapchain_ = created;
  extent_ = extent;
  requested_ = {width, height};
  outOfDate_ = false;

  uint32_t count = 0;
  VIEW_VK(vkGetSwapchainImagesKHR(vk_.device, swapchain_, &count, nullptr));
  images_.resize(count);
  VIEW_VK(vkGetSwapchainImagesKHR(vk_.device, swapchain_, &count, images_.data()));
  for (VkImage image : images_) {
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format_.format;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    VIEW_VK(vkCreateImageView(vk_.device, &viewInfo, nullptr, &view));
    imageViews_.push_back(view);
    VkFramebufferCreateInfo framebufferInfo{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    framebufferInfo.renderPass = renderPass_;
    framebufferInfo.attachmentCount = 1;
    framebufferInfo.pAttachments = &view;
    framebufferInfo.width = extent.width;
    framebufferInfo.height = extent.height;
    framebufferInfo.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VIEW_VK(vkCreateFramebuffer(vk_.device, &framebufferInfo, nullptr, &framebuffer));
    framebuffers_.push_back(framebuffer);
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    VIEW_VK(vkCreateSemaphore(vk_.device, &semaphoreInfo, nullptr, &semaphore));
    rendered_.push_back(semaphore);
  }
  return okStatus();
}

}  // namespace dermis::view
