// Per-submission transient memory: one host-visible buffer holding a list's pushUniforms and updateBuffer
// bytes, and the descriptor pools its draws and dispatches allocate from. A submission keeps them until the
// GPU has finished it (its fence, or the host's releaseRecorded() for lists recorded into host buffers); then
// the device keeps them for a later submission, so a steady frame loop creates no Vulkan objects.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "dermis/rhi/result.h"

namespace dermis::rhi::vulkan {

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  std::byte* mapped = nullptr;
  uint64_t size = 0;
};

// Descriptor sets come from pools of a fixed size; a full pool is followed by the next one, made when none is
// left. reset() frees every set but keeps the pools for the next submission.
class DescriptorAllocator {
 public:
  Result<VkDescriptorSet> allocate(VkDevice device, const VkAllocationCallbacks* allocator,
                                   VkDescriptorSetLayout layout);
  Status reset(VkDevice device);
  void release(VkDevice device, const VkAllocationCallbacks* allocator);

 private:
  Status grow(VkDevice device, const VkAllocationCallbacks* allocator);
  std::vector<VkDescriptorPool> pools_;
  size_t current_ = 0;  // the pool sets are allocated from
};

struct Submission {
  uint64_t serial = 0;
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;  // null for host-recorded lists
  VkFence fence = VK_NULL_HANDLE;                  // null for host-recorded lists
  bool released = false;                           // host-recorded: the host reported it finished
  HostBuffer transient;                            // uniforms and update bytes
  DescriptorAllocator descriptors;
};

}  // namespace dermis::rhi::vulkan
