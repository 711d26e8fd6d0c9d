#include "submissions.h"

#include <array>

#include "vk_util.h"

namespace dermis::rhi::vulkan {

namespace {
constexpr uint32_t kSetsPerPool = 256;
// Dermis's pipelines declare at most a handful of bindings of each type.
constexpr uint32_t kDescriptorsPerType = kSetsPerPool * 8;
}  // namespace

Status DescriptorAllocator::grow(VkDevice device, const VkAllocationCallbacks* allocator) {
  const std::array<VkDescriptorPoolSize, 4> sizes = {{
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kDescriptorsPerType},
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kDescriptorsPerType},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kDescriptorsPerType},
      {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kDescriptorsPerType},
  }};
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = kSetsPerPool;
  info.poolSizeCount = uint32_t(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  DERMIS_TRY(check(vkCreateDescriptorPool(device, &info, allocator, &pool), "vkCreateDescriptorPool"));
  pools_.push_back(pool);
  return okStatus();
}

Result<VkDescriptorSet> DescriptorAllocator::allocate(VkDevice device, const VkAllocationCallbacks* allocator,
                                                      VkDescriptorSetLayout layout) {
  if (pools_.empty()) DERMIS_TRY(grow(device, allocator));
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pools_[current_];
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkResult result = vkAllocateDescriptorSets(device, &info, &set);
  if (result == VK_ERROR_OUT_OF_POOL_MEMORY || result == VK_ERROR_FRAGMENTED_POOL) {
    if (++current_ == pools_.size()) DERMIS_TRY(grow(device, allocator));
    info.descriptorPool = pools_[current_];
    result = vkAllocateDescriptorSets(device, &info, &set);
  }
  DERMIS_TRY(check(result, "vkAllocateDescriptorSets"));
  return set;
}

Status DescriptorAllocator::reset(VkDevice device) {
  current_ = 0;
  for (VkDescriptorPool pool : pools_)
    DERMIS_TRY(check(vkResetDescriptorPool(device, pool, 0), "vkResetDescriptorPool"));
  return okStatus();
}

void DescriptorAllocator::release(VkDevice device, const VkAllocationCallbacks* allocator) {
  for (VkDescriptorPool pool : pools_) vkDestroyDescriptorPool(device, pool, allocator);
  pools_.clear();
  current_ = 0;
}

}  // namespace dermis::rhi::vulkan
