// The stretch map (StretchPass's contract: RGBA16F, x = mm per texel along u, y = along v, a = 1 where the
// blur reads it) from the texel -> surface map instead of rasterising the mesh: each texel of a listed tile
// takes its triangle's stretch in the posed mesh (the triangle's constant, as the raster pass's derivatives
// give it). Gutter texels take the triangle of their nearest chart texel, which the map chose, so the result
// is already dilated: where the compute light pass serves, the stretch map needs neither the raster pass nor
// the dilation's seeds. Empty texels of listed tiles get 0; tiles the map does not list are not touched.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"
#include "passes/texel_surface_map.h"

namespace dermis {

class StretchComputePass {
 public:
  static Result<StretchComputePass> create(rhi::Device& device, ShaderCache& shaders);

  struct Inputs {
    const GpuMesh* mesh = nullptr;  // its posed vertices (the map's triangles index them)
    glm::mat4 modelToWorld{1.0f};
    float millimetresPerUnit = 1000.0f;
    TexelSurfaceMapBuffers map;
    rhi::TextureHandle target;  // StretchPass::kFormat, Storage usage, the map's size
    uint32_t width = 0, height = 0;
  };

  // Leaves `target` in ShaderRead.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

 private:
  rhi::OwnedPipeline pipeline_;
};

}  // namespace dermis
