// dermis-render --stats: the scene's mesh sizes per subdivision level, and for skinned scenes the time of
// skinning plus refinement on the CPU reference against the GPU passes.
#pragma once

#include "dermis/rhi/device.h"
#include "scene.h"

namespace dermis::render {

Status printStats(rhi::Device& device, const Scene& scene, uint32_t maxLevel);

}  // namespace dermis::render
