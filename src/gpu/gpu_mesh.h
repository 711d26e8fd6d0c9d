// A render mesh on the GPU: one interleaved vertex buffer (gpu::Vertex) and a 32-bit index buffer.
#pragma once

#include <cstdint>

#include "dermis/mesh.h"
#include "dermis/rhi/owned.h"

namespace dermis {

struct GpuMesh {
  rhi::OwnedBuffer vertices;
  rhi::OwnedBuffer indices;
  uint32_t vertexCount = 0;
  uint32_t indexCount = 0;

  static Result<GpuMesh> upload(rhi::Device& device, const RenderMesh& mesh, const std::string& name);
};

// The vertex input layout matching gpu::Vertex (locations 0 position, 1 normal, 2 uv, 3 tangent).
void describeVertexLayout(std::vector<rhi::VertexBufferLayout>& buffers,
                          std::vector<rhi::VertexAttribute>& attributes);

}  // namespace dermis
