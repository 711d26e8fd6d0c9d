// The final image against the reference: the renderer's final pass (diffuse only, so specular cannot differ)
// run twice on the same mesh, material and camera, once with the GPU's blurred light texture and once with
// the reference exitance uploaded. Uses the core's internal FinalPass, so no public API is needed for it.
#pragma once

#include <span>

#include "dermis/reference/reference_light.h"
#include "dermis/renderer.h"

namespace dermis::compare {

// `posedMesh` is what posedRenderMesh() returned for `character`; the GPU's blurred light texture is the one
// the renderer's last frame left for `id` (DebugView::BlurredLight). Uncovered reference texels are filled
// from the nearest covered texel (as dilation does on the GPU) so bilinear sampling at chart borders reads
// light, not black. Returns the relative RMSE per channel over pixels the mesh covers.
Result<glm::dvec3> finalImageError(rhi::Device& device, const Renderer& renderer, CharacterId id,
                                   const CharacterDesc& character, const RenderMesh& posedMesh,
                                   const Camera& camera, std::span<const Light> lights,
                                   const reference::ReferenceLight& reference, uint32_t width,
                                   uint32_t height);

}  // namespace dermis::compare
