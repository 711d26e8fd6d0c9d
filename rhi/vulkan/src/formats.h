// RHI formats as Vulkan formats, and the aspect and feature bits each needs.
#pragma once

#include <vulkan/vulkan.h>

#include "dermis/rhi/descriptions.h"

namespace dermis::rhi::vulkan {

VkFormat vkFormat(Format format);  // VK_FORMAT_UNDEFINED for Format::Undefined
VkImageAspectFlags aspectOf(Format format);
VkFormat vkVertexFormat(VertexFormat format);
// The format features a texture of `usage` needs (optimal tiling).
VkFormatFeatureFlags requiredFeatures(TextureUsage usage, Format format);
VkImageUsageFlags imageUsage(TextureUsage usage, Format format);
VkCompareOp vkCompareOp(CompareOp op);

}  // namespace dermis::rhi::vulkan
