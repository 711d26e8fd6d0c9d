#include "gpu/gpu_mesh.h"

#include <cstddef>
#include <span>

#include "gpu/gpu_types.h"

namespace dermis {

Result<GpuMesh> GpuMesh::upload(rhi::Device& device, const RenderMesh& mesh, const std::string& name) {
  DERMIS_TRY(validate(mesh));
  std::vector<gpu::Vertex> vertices(mesh.vertexCount());
  for (size_t i = 0; i < vertices.size(); ++i) {
    gpu::Vertex& v = vertices[i];
    const glm::vec4 tangent = mesh.tangents.empty() ? glm::vec4(1, 0, 0, 1) : mesh.tangents[i];
    for (int c = 0; c < 3; ++c) {
      v.position[c] = mesh.positions[i][c];
      v.normal[c] = mesh.normals[i][c];
    }
    v.uv[0] = mesh.uvs[i].x;
    v.uv[1] = mesh.uvs[i].y;
    for (int c = 0; c < 4; ++c) v.tangent[c] = tangent[c];
  }

  GpuMesh out;
  rhi::BufferDesc vertexDesc{vertices.size() * sizeof(gpu::Vertex),
                             rhi::BufferUsage::Vertex | rhi::BufferUsage::Storage |
                                 rhi::BufferUsage::CopySrc | rhi::BufferUsage::CopyDst,
                             name + ".vertices"};
  DERMIS_ASSIGN_OR_RETURN(
      out.vertices, rhi::own(device, device.createBuffer(vertexDesc, std::as_bytes(std::span(vertices)))));
  rhi::BufferDesc indexDesc{mesh.indices.size() * sizeof(uint32_t),
                            rhi::BufferUsage::Index | rhi::BufferUsage::CopyDst, name + ".indices"};
  DERMIS_ASSIGN_OR_RETURN(
      out.indices, rhi::own(device, device.createBuffer(indexDesc, std::as_bytes(std::span(mesh.indices)))));
  out.vertexCount = uint32_t(vertices.size());
  out.indexCount = uint32_t(mesh.indices.size());
  return out;
}

void describeVertexLayout(std::vector<rhi::VertexBufferLayout>& buffers,
                          std::vector<rhi::VertexAttribute>& attributes) {
  buffers = {{sizeof(gpu::Vertex), false}};
  attributes = {
      {0, 0, rhi::VertexFormat::Float3, offsetof(gpu::Vertex, position)},
      {1, 0, rhi::VertexFormat::Float3, offsetof(gpu::Vertex, normal)},
      {2, 0, rhi::VertexFormat::Float2, offsetof(gpu::Vertex, uv)},
      {3, 0, rhi::VertexFormat::Float4, offsetof(gpu::Vertex, tangent)},
  };
}

}  // namespace dermis
