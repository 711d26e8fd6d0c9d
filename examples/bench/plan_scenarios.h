// dermis-bench --plan: GPU time, wall time and memory of frame-plan scenarios (plan_scenarios.cpp).
#pragma once

#include <cstdint>

#include "dermis/frame.h"
#include "dermis/result.h"
#include "dermis/rhi/device.h"

namespace dermis::bench {

// Prints one table row per scenario into stdout. `target` is an RGBA16F colour + D32F depth target.
Status runPlanScenarios(rhi::Device& device, const FrameTarget& target, uint32_t frames);

}  // namespace dermis::bench
