// Subdivision on the GPU: OpenSubdiv's stencils (computed once at load) applied every frame to the skinned
// control cage, giving limit positions, limit normals and tangents of the render vertices.
#pragma once

#include "gpu/shader_cache.h"

namespace dermis {

class RefinePass {
 public:
  static Result<RefinePass> create(rhi::Device& device, ShaderCache& shaders);

  struct Inputs {
    rhi::BufferHandle controlVertices;  // gpu::Vertex[controlCount] (positions used)
    rhi::BufferHandle
        rowOffsets;  // uint: position, du and dv tables back to back, each with a closing offset
    rhi::BufferHandle stencilIndices;  // uint
    rhi::BufferHandle stencilWeights;  // float
    rhi::BufferHandle renderVertices;  // gpu::RenderVertexInfo[renderCount]
    rhi::BufferHandle output;          // gpu::Vertex[renderCount]; its UVs are left as they are
    uint32_t renderVertexCount = 0;
    uint32_t positionTableRow = 0, duTableRow = 0, dvTableRow = 0;  // first row of each table in rowOffsets
  };

  // Leaves `output` in ShaderRead (as a storage buffer).
  void record(rhi::CommandList& list, const Inputs& inputs) const;

 private:
  rhi::OwnedPipeline pipeline_;
};

}  // namespace dermis
