// What each RHI resource state means to Vulkan: the pipeline stages and accesses of its uses, and the image
// layout. transition() becomes one synchronization2 barrier from the tracked state to the new one.
#pragma once

#include <vulkan/vulkan.h>

#include "dermis/rhi/descriptions.h"

namespace dermis::rhi::vulkan {

struct StateUse {
  VkPipelineStageFlags2 stages;
  VkAccessFlags2 access;
  VkImageLayout layout;  // images only
};

StateUse stateUse(ResourceState state, bool depth);
// Transitions between the same state need a barrier only when that state writes (storage writes, attachment
// writes, copies), so one write is finished before the next use.
bool needsBarrier(ResourceState from, ResourceState to);
// The RHI state matching a host image layout (integrations), Undefined for layouts without one.
ResourceState stateOfLayout(VkImageLayout layout);

}  // namespace dermis::rhi::vulkan
