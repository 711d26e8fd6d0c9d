// Small helpers shared by the backend's files: VkResult translation and how objects are named in messages.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <string_view>

#include "dermis/rhi/common/object_lookup.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi::vulkan {

const char* vkResultName(VkResult result);

// VK_SUCCESS is ok; device loss becomes DeviceLost, host or device memory exhaustion DeviceOutOfMemory, and
// anything else DeviceBackendError. `what` names the call and the object ("vkCreateImage for texture 'a'").
Status check(VkResult result, std::string_view what);

using common::describe;

}  // namespace dermis::rhi::vulkan
