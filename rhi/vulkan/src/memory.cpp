// Device memory: one allocation per resource (Dermis creates tens of objects, far below any driver's
// allocation limit), host-visible staging buffers, and the one-shot command buffers of load-time transfers.
#include <string>

#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {

Result<VkDeviceMemory> VulkanDevice::allocate(const VkMemoryRequirements& requirements,
                                              VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                              const std::string& what, bool* coherent) {
  auto pick = [&](VkMemoryPropertyFlags flags) -> int {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
      if ((requirements.memoryTypeBits & (1u << i)) &&
          (memory_.memoryTypes[i].propertyFlags & flags) == flags)
        return int(i);
    return -1;
  };
  int type = pick(required | preferred);
  if (type < 0) type = pick(required);
  if (type < 0)
    return makeError(
        ErrorCode::OutOfMemory, MessageId::DeviceOutOfMemory,
        what + ": no memory type fits (type bits " + std::to_string(requirements.memoryTypeBits) + ")");
  if (coherent) *coherent = memory_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = uint32_t(type);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  DERMIS_TRY(
      noteLoss(check(vkAllocateMemory(device_, &info, allocator_, &memory), "vkAllocateMemory for " + what)));
  return memory;
}

Result<HostBuffer> VulkanDevice::createHostBuffer(uint64_t size, VkBufferUsageFlags usage,
                                                  const std::string& what) {
  HostBuffer host;
  host.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  DERMIS_TRY(noteLoss(
      check(vkCreateBuffer(device_, &info, allocator_, &host.buffer), "vkCreateBuffer for " + what)));
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device_, host.buffer, &requirements);
  Result<VkDeviceMemory> memory = allocate(
      requirements, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, 0, what);
  if (!memory.ok()) {
    vkDestroyBuffer(device_, host.buffer, allocator_);
    return memory.error();
  }
  host.memory = memory.value();
  void* mapped = nullptr;
  Status status =
      check(vkBindBufferMemory(device_, host.buffer, host.memory, 0), "vkBindBufferMemory for " + what);
  if (status)
    status =
        check(vkMapMemory(device_, host.memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory for " + what);
  if (!status) {
    destroyHostBuffer(host);
    return noteLoss(status).error();
  }
  host.mapped = static_cast<std::byte*>(mapped);
  return host;
}

void VulkanDevice::destroyHostBuffer(HostBuffer& buffer) {
  if (buffer.buffer) vkDestroyBuffer(device_, buffer.buffer, allocator_);
  if (buffer.memory) vkFreeMemory(device_, buffer.memory, allocator_);
  buffer = HostBuffer{};
}

Status VulkanDevice::runOneShot(const std::string& what, const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocateInfo.commandPool = commandPool_;
  allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocateInfo.commandBufferCount = 1;
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
  DERMIS_TRY(noteLoss(check(vkAllocateCommandBuffers(device_, &allocateInfo, &commandBuffer),
                            "vkAllocateCommandBuffers for " + what)));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(commandBuffer, &begin);
  record(commandBuffer);
  // Later submissions see the transfer's writes: a barrier's scopes reach every command in submission order.
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  barrier.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(commandBuffer, &dependency);
  Status status = check(vkEndCommandBuffer(commandBuffer), "vkEndCommandBuffer for " + what);
  if (status) {
    VkCommandBufferSubmitInfo buffer{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    buffer.commandBuffer = commandBuffer;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &buffer;
    status = check(vkQueueSubmit2(queue_, 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit2 for " + what);
  }
  // Load-time work: waiting here keeps the staging memory's lifetime trivial.
  if (status) status = check(vkQueueWaitIdle(queue_), "vkQueueWaitIdle for " + what);
  vkFreeCommandBuffers(device_, commandPool_, 1, &commandBuffer);
  return noteLoss(status);
}

}  // namespace dermis::rhi::vulkan
