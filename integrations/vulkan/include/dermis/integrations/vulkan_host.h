// Dropping Dermis into a host that owns its Vulkan device and its frame.
//
// Contract, per call:
//   the host passes  VkInstance, VkPhysicalDevice, VkDevice, a graphics+compute queue family and its queue,
//                    VkAllocationCallbacks (adoptDevice, rhi/vulkan/vulkan_device.h); per frame, a
//                    VkCommandBuffer it has begun, outside any render pass, and the host images Dermis reads
//                    or writes with the layout each is in at that point and the layout it wants back.
//   Dermis           records into that command buffer and nothing else: it never begins, ends, submits or
//                    presents it and never touches the host's queue during the frame. After the call every
//                    declared host image is in its requested final layout (the last command Dermis recorded
//                    for it is that barrier), the command buffer is still recording, and Dermis's own
//                    transient memory stays alive until the host calls release() with the returned serial
//                    once the GPU has finished the command buffer (e.g. after its fence).
//   On failure nothing the host can see has changed except the command buffer, which may hold part of the
//   frame: the host must not submit it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <span>

#include "dermis/foundation/result.h"
#include "dermis/rhi/vulkan/vulkan_device.h"

namespace dermis::vulkan_host {

// A host image used in one frame. `texture` comes from rhi::vulkan::importImage (once per image).
struct HostImageUse {
  rhi::TextureHandle texture;
  VkImageLayout currentLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // when the command buffer reaches Dermis
  VkImageLayout finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;  // what the host wants afterwards
};

// Records one frame of Dermis work into `commandBuffer`: `record` fills a Dermis command list (typically
// Renderer::recordFrame with FrameTarget naming imported host images), which is translated into the host's
// buffer, then every image in `images` is moved to its finalLayout. Returns the serial for release().
Result<uint64_t> recordFrame(rhi::Device& device, VkCommandBuffer commandBuffer,
                             std::span<const HostImageUse> images,
                             const std::function<Status(rhi::CommandList&)>& record);

// The GPU has finished every command buffer recorded up to `serial`: Dermis frees their transient memory.
void release(rhi::Device& device, uint64_t serial);

}  // namespace dermis::vulkan_host
