// Buffers: device-local memory, except Readback buffers, which live in host-visible (preferably cached)
// memory and stay mapped. writeBuffer goes through a staging buffer, in queue order after earlier work.
#include <cstring>
#include <string>

#include "dermis/rhi/common/description_checks.h"
#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {
namespace {

VkBufferUsageFlags bufferUsage(BufferUsage usage) {
  // Every buffer can take writeBuffer uploads and be copied from.
  VkBufferUsageFlags flags = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  if (hasFlag(usage, BufferUsage::Vertex)) flags |= VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  if (hasFlag(usage, BufferUsage::Index)) flags |= VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
  if (hasFlag(usage, BufferUsage::Uniform)) flags |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
  if (hasFlag(usage, BufferUsage::Storage)) flags |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  return flags;
}

}  // namespace

Result<BufferHandle> VulkanDevice::createBuffer(const BufferDesc& desc,
                                                std::span<const std::byte> initialData) {
  DERMIS_TRY(checkLost());
  DERMIS_TRY(common::checkBufferDesc(desc, initialData));
  const std::string name = describe("buffer", desc.debugName);

  VulkanBuffer buffer;
  buffer.desc = desc;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = desc.size;
  info.usage = bufferUsage(desc.usage);
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  DERMIS_TRY(noteLoss(
      check(vkCreateBuffer(device_, &info, allocator_, &buffer.buffer), "vkCreateBuffer for " + name)));
  auto fail = [&](Status status) {
    vkDestroyBuffer(device_, buffer.buffer, allocator_);
    if (buffer.memory) vkFreeMemory(device_, buffer.memory, allocator_);
    return status.error();
  };
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device_, buffer.buffer, &requirements);
  const bool readback = hasFlag(desc.usage, BufferUsage::Readback);
  Result<VkDeviceMemory> memory = readback
                                      ? allocate(requirements, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                                                 VK_MEMORY_PROPERTY_HOST_CACHED_BIT, name, &buffer.coherent)
                                      : allocate(requirements, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name);
  if (!memory.ok()) return fail(memory.error());
  buffer.memory = memory.value();
  if (Status s = check(vkBindBufferMemory(device_, buffer.buffer, buffer.memory, 0),
                       "vkBindBufferMemory for " + name);
      !s)
    return fail(s);
  if (readback) {
    if (Status s = check(vkMapMemory(device_, buffer.memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped),
                         "vkMapMemory for " + name);
        !s)
      return fail(s);
  }
  debug_.name(device_, VK_OBJECT_TYPE_BUFFER, uint64_t(buffer.buffer), desc.debugName);
  const BufferHandle handle = buffers_.insert(std::move(buffer));
  if (!initialData.empty()) {
    if (Status s = writeBuffer(handle, 0, initialData); !s) {
      destroy(handle);
      return s.error();
    }
  }
  return handle;
}

void VulkanDevice::destroy(BufferHandle handle) {
  if (handle.isNull()) return;
  VulkanBuffer buffer;
  if (!buffers_.erase(handle, &buffer)) return reportStale("buffer", buffers_.wasIssued(handle));
  deferDestroy([device = device_, allocator = allocator_, buffer] {
    vkDestroyBuffer(device, buffer.buffer, allocator);
    vkFreeMemory(device, buffer.memory, allocator);
  });
}

Status VulkanDevice::writeBuffer(BufferHandle handle, uint64_t offset, std::span<const std::byte> data) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(VulkanBuffer * buffer, findObject(*this, handle, "buffer", "writeBuffer"));
  DERMIS_TRY(common::checkBufferRange(buffer->desc, offset, data.size(), "writeBuffer"));
  if (data.empty()) return okStatus();
  const std::string name = "writeBuffer " + describe("buffer", buffer->desc.debugName);
  DERMIS_ASSIGN_OR_RETURN(HostBuffer staging,
                          createHostBuffer(data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, name));
  std::memcpy(staging.mapped, data.data(), data.size());
  const VkBuffer dst = buffer->buffer;
  const Status status = runOneShot(name, [&](VkCommandBuffer commandBuffer) {
    const VkBufferCopy region{0, offset, data.size()};
    vkCmdCopyBuffer(commandBuffer, staging.buffer, dst, 1, &region);
  });
  destroyHostBuffer(staging);
  return status;
}

Status VulkanDevice::readBuffer(BufferHandle handle, uint64_t offset, std::span<std::byte> out) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(VulkanBuffer * buffer, findObject(*this, handle, "buffer", "readBuffer"));
  if (!hasFlag(buffer->desc.usage, BufferUsage::Readback))
    return makeError(
        ErrorCode::InvalidUsage, MessageId::BufferNotReadable,
        "readBuffer " + describe("buffer", buffer->desc.debugName) + ": created without Readback usage");
  DERMIS_TRY(common::checkBufferRange(buffer->desc, offset, out.size(), "readBuffer"));
  if (out.empty()) return okStatus();
  if (!buffer->coherent) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = buffer->memory;
    range.size = VK_WHOLE_SIZE;
    DERMIS_TRY(check(vkInvalidateMappedMemoryRanges(device_, 1, &range), "vkInvalidateMappedMemoryRanges"));
  }
  std::memcpy(out.data(), static_cast<const std::byte*>(buffer->mapped) + offset, out.size());
  return okStatus();
}

}  // namespace dermis::rhi::vulkan
