// The Vulkan backend's command list: the shared recorder (rhi/common) over the Vulkan device's objects.
// Recording touches no Vulkan object; the executor (execute.cpp) translates the recorded commands.
#pragma once

#include "dermis/rhi/common/command_recorder.h"

namespace dermis::rhi::vulkan {

class VulkanDevice;

using VulkanCommandList = common::DeviceCommandList<VulkanDevice>;
using common::RecordedList;
namespace cmd = common::cmd;

}  // namespace dermis::rhi::vulkan
