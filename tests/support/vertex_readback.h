// Reads a GpuMesh's vertex buffer back after `list` (which wrote it) is submitted: the GPU skinning and
// refinement tests compare these vertices with their CPU references. Needs the core's internal headers
// (src/).
#pragma once

#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/rhi/owned.h"
#include "gpu/gpu_mesh.h"
#include "gpu/gpu_types.h"

namespace dermis::test {

// Appends a copy of the vertices to `list`, submits it and waits; failures are test failures (empty result).
inline std::vector<gpu::Vertex> readVertices(rhi::Device& device, const GpuMesh& mesh,
                                             rhi::CommandList& list) {
  const uint64_t bytes = uint64_t(mesh.vertexCount) * sizeof(gpu::Vertex);
  auto readback =
      device.createBuffer({bytes, rhi::BufferUsage::Readback | rhi::BufferUsage::CopyDst, "readback"});
  EXPECT_TRUE(readback.ok());
  if (!readback.ok()) return {};
  rhi::OwnedBuffer buffer(device, readback.value());
  list.transition(mesh.vertices.get(), rhi::ResourceState::CopySrc);
  list.transition(buffer.get(), rhi::ResourceState::CopyDst);
  list.copyBuffer(mesh.vertices.get(), 0, buffer.get(), 0, bytes);
  auto submitted = device.submit(list);
  EXPECT_TRUE(submitted.ok()) << (submitted.ok() ? "" : submitted.error().describe());
  EXPECT_TRUE(device.waitIdle().ok());
  std::vector<gpu::Vertex> vertices(mesh.vertexCount);
  EXPECT_TRUE(device.readBuffer(buffer.get(), 0, std::as_writable_bytes(std::span(vertices))).ok());
  return vertices;
}

}  // namespace dermis::test
