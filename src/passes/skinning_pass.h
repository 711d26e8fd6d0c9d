// Linear-blend skinning on the GPU: rest vertices and per-vertex influences times the joint matrices give the
// skinned vertices, in the 12-float vertex layout (gpu::Vertex). Used on the control cage before refinement,
// or on the render vertices directly when there is no refinement.
#pragma once

#include "gpu/shader_cache.h"

namespace dermis {

class SkinningPass {
 public:
  static Result<SkinningPass> create(rhi::Device& device, ShaderCache& shaders);

  struct Inputs {
    rhi::BufferHandle restVertices;   // gpu::Vertex[vertexCount]
    rhi::BufferHandle influences;     // gpu::Influence[vertexCount]
    rhi::BufferHandle jointMatrices;  // mat4[jointCount]
    rhi::BufferHandle output;         // gpu::Vertex[vertexCount]
    uint32_t vertexCount = 0;
    uint32_t jointCount = 0;
  };

  // Leaves `output` in ShaderRead (as a storage buffer); callers transition it for their next use.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

 private:
  rhi::OwnedPipeline pipeline_;
};

}  // namespace dermis
