// The stretch map: per texel of a character's light texture, the millimetres of skin it spans along u and
// v (d'Eon & Luebke, GPU Gems 3 ch. 14), so the blur kernels can size themselves in millimetres on the skin
// rather than in texels. Rasterised in texture space from the posed (refined) mesh, like the light texture,
// so both cover exactly the same texels; the renderer dilates it with the light's band, so every texel the
// blur reads has a stretch, and texels outside the band keep alpha 0 (the kernels copy them unblurred).
//
// RGBA16F: x = mm per texel along u, y = along v, z = 0, a = 1 on covered texels (0 elsewhere).
//
// The renderer runs it once for a static character (on the first frame that blurs, and again if its
// transform or the blur's band changes) and whenever a skinned character's pose changes.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "dermis/mesh.h"
#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"

namespace dermis {

class StretchPass {
 public:
  static constexpr rhi::Format kFormat = rhi::Format::RGBA16F;

  static Result<StretchPass> create(rhi::Device& device, ShaderCache& shaders);

  struct Inputs {
    const GpuMesh* mesh = nullptr;
    glm::mat4 modelToWorld{1.0f};
    float millimetresPerUnit = 1000.0f;
    rhi::TextureHandle target;  // kFormat, RenderTarget usage
    uint32_t width = 0, height = 0;
  };

  // Clears `target` to 0, writes every covered texel, leaves it in ShaderRead.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

  // The same stretch on the CPU, per triangle (world position is affine in uv): mm per texel along u and v,
  // or (0, 0) for a triangle with no uv area.
  static glm::dvec2 triangleStretch(const glm::dvec3 positions[3], const glm::dvec2 uvs[3], double mmPerUnit,
                                    uint32_t width, uint32_t height);

  // The finest texel of a mesh, for the kernels' sub-texel rule and the dilation band: the smaller of the
  // two stretches at the 1st percentile by uv area (so slivers do not decide it). 0 if no triangle has uv
  // area.
  static double finestMmPerTexel(const RenderMesh& mesh, double mmPerUnit, uint32_t width, uint32_t height);

 private:
  rhi::OwnedPipeline pipeline_;
};

}  // namespace dermis
