// Shared plumbing of the compute passes: a pipeline from one embedded compute shader and the group count for
// a 1D dispatch.
#pragma once

#include <string>
#include <vector>

#include "gpu/gpu_types.h"
#include "gpu/shader_cache.h"

namespace dermis {

inline constexpr uint32_t kComputeGroupSize = gpu::kGroupSize1D;

inline uint32_t groupsFor(uint32_t items) {
  return (items + kComputeGroupSize - 1) / kComputeGroupSize;
}

Result<rhi::OwnedPipeline> createComputePipeline(rhi::Device& device, ShaderCache& shaders,
                                                 const char* shaderName,
                                                 std::vector<rhi::BindingSlot> bindings,
                                                 const std::vector<std::string>& defines = {});

}  // namespace dermis
