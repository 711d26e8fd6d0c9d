// dermis-render --compare-reference: the render just made, measured against the CPU reference of its light
// transport (docs/accuracy.md), with the GPU time of each pass.
#pragma once

#include "dermis/renderer.h"
#include "options.h"
#include "scene.h"

namespace dermis::render {

Status printReferenceComparison(rhi::Device& device, Renderer& renderer, CharacterId id, const Scene& scene,
                                const Camera& camera, const RenderSettings& settings,
                                const FrameTarget& target, const Options& options);

}  // namespace dermis::render
