// The Vulkan backend of the RHI (Vulkan 1.3, or 1.2 with VK_KHR_dynamic_rendering and
// VK_KHR_synchronization2). It either creates its own instance and device (tests, tools) or adopts a host's.
//
// Host contract for an adopted device (adoptDevice): the host keeps ownership of the instance, the device and
// the queue; they must outlive the Dermis device. Dermis allocates with the host's allocation callbacks,
// creates its own command pool on the host's queue family, and uses the host's queue only inside submit(),
// writeBuffer(), writeTexture() and waitIdle() (load-time work), which the host must not call while another
// thread uses that queue. Per frame a host records Dermis's commands into its own VkCommandBuffer with
// recordInto() (integrations/vulkan wraps this): Dermis never submits or presents that buffer.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>

#include "dermis/rhi/device.h"

namespace dermis::rhi::vulkan {

struct VulkanDeviceDesc {
  LogCallback log;  // empty: warnings and errors go to stderr
  // Enables VK_LAYER_KHRONOS_validation (when installed) and a debug messenger that forwards every message
  // to the log as DeviceValidationMessage; validationMessageCount() counts the warnings and errors.
  bool validation = false;
  // Picks the first physical device whose name contains this text (empty: the first with a graphics and
  // compute queue, discrete GPUs first).
  const char* deviceNameContains = nullptr;
  // Wraps the device in the RHI's validation layer (rhi/validation), which refuses misuse with the message
  // ids and codes every backend shares. Off: the bare backend device, for a release host that vouches for
  // its calls and wants no checking per command; misuse is then undefined, as with Vulkan itself.
  bool validateUsage = true;
};

// Creates an instance, picks a physical device, creates a device and a queue. Fails with
// DeviceNoVulkanDevice when no Vulkan driver exists or no device has the name asked for, DeviceVersionTooLow
// when the devices there are (of that name) are below 1.3 or lack a graphics + compute queue,
// DeviceMissingFeature when dynamic rendering or synchronization2 is absent.
Result<std::unique_ptr<Device>> createDevice(const VulkanDeviceDesc& desc);

// What a host that owns the device passes. The device must have been created with dynamicRendering and
// synchronization2 enabled (Vulkan 1.3 features or the KHR extensions) and, for BC5 textures,
// textureCompressionBC; `apiVersion` is the version the instance was created with.
struct VulkanHostDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;        // must support graphics and compute
  VkQueue queue = VK_NULL_HANDLE;  // of queueFamily; used for load-time uploads, submit() and waitIdle()
  uint32_t apiVersion = VK_API_VERSION_1_3;
  const VkAllocationCallbacks* allocator = nullptr;  // null: the driver's; must outlive the Dermis device
  bool debugUtils = false;  // VK_EXT_debug_utils is enabled on the instance: labels and object names
  // The core features the host enabled on the device: Dermis uses samplerAnisotropy and textureCompressionBC
  // (BC5 normal maps) only when they are on.
  VkPhysicalDeviceFeatures enabledFeatures{};
  LogCallback log;
  bool validateUsage = true;  // as VulkanDeviceDesc::validateUsage
};

Result<std::unique_ptr<Device>> adoptDevice(const VulkanHostDevice& host);

// Validation warnings and errors the device's own debug messenger has seen (0 without validation, for
// adopted devices and for devices of other backends).
uint32_t validationMessageCount(const Device& device);

// Records `list` into `commandBuffer`, which the host has begun (and will end and submit itself), instead of
// submitting it: the list is spent as by Device::submit. The transient memory it uses (uniforms, updates,
// descriptor sets) is kept until the host calls releaseRecorded() with a serial at least this call's return
// value, after the GPU has finished the command buffer. Fails as submit() does; on failure nothing was
// recorded. Must not be called inside a host render pass.
Result<uint64_t> recordInto(Device& device, CommandList& list, VkCommandBuffer commandBuffer);
// Frees the transient memory of every recordInto() up to and including `serial`.
void releaseRecorded(Device& device, uint64_t serial);

// A host image made usable as a Dermis texture for the lists recorded next. `layout` is the layout the
// image is in when the host's command buffer reaches Dermis's commands; it maps to an RHI ResourceState
// (see integrations/vulkan). The texture is a view of the image: destroying it does not destroy the image.
struct HostImage {
  VkImage image = VK_NULL_HANDLE;
  TextureDesc desc;  // width, height, mipLevels, format and the usage the image was created with
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};
Result<TextureHandle> importImage(Device& device, const HostImage& image);
// The layout the device's tracking says `texture` is in after the lists recorded so far, for a host that
// takes its image back.
Result<VkImageLayout> currentLayout(const Device& device, TextureHandle texture);
// Tells the device that the host moved an image to `layout` between Dermis's lists.
Status setCurrentLayout(Device& device, TextureHandle texture, VkImageLayout layout);

// Records into `commandBuffer` a barrier that moves `texture` from the layout the device tracks to `layout`
// (any layout, PRESENT_SRC_KHR included), waiting for all earlier work on it, and tracks the new layout.
// Hosts use it to take their images back after Dermis's commands.
Status releaseToLayout(Device& device, TextureHandle texture, VkCommandBuffer commandBuffer,
                       VkImageLayout layout);

// The VkImage behind `texture` (VK_NULL_HANDLE for other backends or stale handles), for hosts that blit or
// sample a device texture themselves; see currentLayout() for its layout.
VkImage nativeImage(const Device& device, TextureHandle texture);

}  // namespace dermis::rhi::vulkan
