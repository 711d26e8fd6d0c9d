#include "dermis/integrations/vulkan_host.h"

#include <memory>

namespace dermis::vulkan_host {

Result<uint64_t> recordFrame(rhi::Device& device, VkCommandBuffer commandBuffer,
                             std::span<const HostImageUse> images,
                             const std::function<Status(rhi::CommandList&)>& record) {
  if (device.info().backend != rhi::Backend::Vulkan)
    return rhi::makeError(rhi::ErrorCode::InvalidArgument, rhi::MessageId::CmdBadArgument,
                          "vulkan_host::recordFrame: the device is not a Vulkan device");
  // Layouts are declared first, so a failure below leaves the tracking as the host described it.
  for (const HostImageUse& use : images)
    DERMIS_TRY(rhi::vulkan::setCurrentLayout(device, use.texture, use.currentLayout));
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
  DERMIS_TRY(record(*list));
  DERMIS_ASSIGN_OR_RETURN(const uint64_t serial, rhi::vulkan::recordInto(device, *list, commandBuffer));
  for (const HostImageUse& use : images)
    DERMIS_TRY(rhi::vulkan::releaseToLayout(device, use.texture, commandBuffer, use.finalLayout));
  return serial;
}

void release(rhi::Device& device, uint64_t serial) {
  rhi::vulkan::releaseRecorded(device, serial);
}

}  // namespace dermis::vulkan_host
