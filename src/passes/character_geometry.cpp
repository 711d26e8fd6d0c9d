#include "passes/character_geometry.h"

#include <cmath>

#include "gpu/gpu_types.h"

namespace dermis {
namespace {

Error geometryError(MessageId id, std::string message) {
  return makeError(ErrorCode::InvalidData, id, std::move(message));
}

gpu::Vertex positionOnlyVertex(const glm::vec3& p) {
  gpu::Vertex v{};
  v.position[0] = p.x;
  v.position[1] = p.y;
  v.position[2] = p.z;
  return v;
}

glm::vec3 applyRow(const StencilTable& table, uint32_t row, std::span<const glm::vec3> control) {
  glm::dvec3 sum(0.0);
  for (uint32_t k = table.offsets[row]; k < table.offsets[row + 1]; ++k)
    sum += double(table.weights[k]) * glm::dvec3(control[table.indices[k]]);
  return glm::vec3(sum);
}

// Coefficients (a, b, c) with tangent = a du + b dv + c n at rest, so the GPU can carry the tangent through
// any deformation of the surface's local frame. A degenerate frame gets zeros: the shader then picks a
// perpendicular.
glm::vec3 tangentCoefficients(const glm::vec3& du, const glm::vec3& dv, const glm::vec3& n,
                              const glm::vec3& tangent) {
  const glm::mat3 frame(du, dv, n);
  const float det = glm::determinant(frame);
  const float scale = glm::length(du) * glm::length(dv) * glm::length(n);
  if (!(std::abs(det) > 1e-6f * scale) || !std::isfinite(det)) return glm::vec3(0.0f);
  return glm::inverse(frame) * tangent;
}

template <class T>
Result<rhi::OwnedBuffer> storageBuffer(rhi::Device& device, const std::vector<T>& data,
                                       const std::string& name,
                                       rhi::BufferUsage extra = rhi::BufferUsage::None) {
  rhi::BufferDesc desc{std::max<uint64_t>(data.size() * sizeof(T), 4), rhi::BufferUsage::Storage | extra,
                       name};
  return rhi::own(device, device.createBuffer(desc, std::as_bytes(std::span(data))));
}

Status checkSkin(const ControlMesh& cage, uint32_t jointCount, const std::string& name) {
  if (cage.isSkinned() != (jointCount > 0))
    return geometryError(MessageId::MeshBadWeights,
                         "'" + name + "': " +
                             (cage.isSkinned() ? "the cage has skin weights but no joints were given"
                                               : "joints were given but the cage has no skin weights"));
  for (size_t v = 0; v < cage.joints.size(); ++v)
    for (int k = 0; k < 4; ++k)
      if (cage.joints[v][k] >= jointCount)
        return geometryError(MessageId::MeshIndexOutOfRange,
                             "'" + name + "': vertex " + std::to_string(v) + " names joint " +
                                 std::to_string(cage.joints[v][k]) + " of a skin with " +
                                 std::to_string(jointCount));
  return okStatus();
}

// Render vertex r of the rest mesh as the skinning pass reads it.
gpu::Vertex restVertex(const RenderMesh& m, size_t r) {
  gpu::Vertex v = positionOnlyVertex(m.positions[r]);
  for (int c = 0; c < 3; ++c) {
    v.normal[c] = m.normals[r][c];
    v.tangent[c] = m.tangents[r][c];
  }
  v.uv[0] = m.uvs[r].x;
  v.uv[1] = m.uvs[r].y;
  v.tangent[3] = m.tangents[r].w;
  return v;
}

}  // namespace

Result<CharacterGeometry> CharacterGeometry::create(rhi::Device& device, const ControlMesh& cage,
                                                    const SubdivOptions& subdiv, uint32_t jointCount,
                                                    const std::string& name) {
  DERMIS_TRY(validate(cage));
  DERMIS_TRY(checkSkin(cage, jointCount, name));
  CharacterGeometry g;
  g.jointCount_ = jointCount;
  g.controlCount_ = uint32_t(cage.positions.size());
  DERMIS_ASSIGN_OR_RETURN(g.topology_, refine(cage, subdiv));
  DERMIS_ASSIGN_OR_RETURN(g.restMesh_, evaluate(g.topology_, cage.positions, cage.uvs));
  DERMIS_ASSIGN_OR_RETURN(g.mesh_, GpuMesh::upload(device, g.restMesh_, name));
  if (!g.isSkinned()) return g;

  const RefinedTopology& topo = g.topology_;
  DERMIS_ASSIGN_OR_RETURN(
      g.jointMatrices_,
      rhi::own(device, device.createBuffer({uint64_t(jointCount) * sizeof(glm::mat4),
                                            rhi::BufferUsage::Storage | rhi::BufferUsage::CopyDst,
                                            name + ".joint_matrices"})));
  std::vector<gpu::Influence> influences;
  std::vector<gpu::Vertex> rest;
  if (topo.level == 0) {
    // Skin the render vertices themselves: at level 0 each is a cage vertex (split at UV seams).
    g.skinnedCount_ = uint32_t(topo.renderVertexCount());
    for (size_t r = 0; r < topo.renderVertexCount(); ++r) {
      const uint32_t control = topo.renderVertexToVertex[r];
      influences.push_back({cage.joints[control], cage.weights[control]});
      rest.push_back(restVertex(g.restMesh_, r));
    }
  } else {
    g.skinnedCount_ = g.controlCount_;
    for (size_t c = 0; c < cage.positions.size(); ++c) {
      influences.push_back({cage.joints[c], cage.weights[c]});
      rest.push_back(positionOnlyVertex(cage.positions[c]));
    }
    DERMIS_TRY(g.uploadRefinement(device, cage, name));
  }
  DERMIS_ASSIGN_OR_RETURN(g.influences_, storageBuffer(device, influences, name + ".influences"));
  DERMIS_ASSIGN_OR_RETURN(g.restVertices_, storageBuffer(device, rest, name + ".rest_vertices"));
  return g;
}

Status CharacterGeometry::uploadRefinement(rhi::Device& device, const ControlMesh& cage,
                                           const std::string& name) {
  const RefinedTopology& topo = topology_;
  DERMIS_ASSIGN_OR_RETURN(
      skinnedCage_,
      rhi::own(device, device.createBuffer({cage.positions.size() * sizeof(gpu::Vertex),
                                            rhi::BufferUsage::Storage, name + ".skinned_cage"})));
  // The three stencil tables back to back; each keeps its closing offset so rows never straddle tables.
  std::vector<uint32_t> offsets, indices;
  std::vector<float> weights;
  auto append = [&](const StencilTable& table) {
    const uint32_t firstRow = uint32_t(offsets.size());
    const uint32_t base = uint32_t(indices.size());
    for (uint32_t o : table.offsets) offsets.push_back(base + o);
    indices.insert(indices.end(), table.indices.begin(), table.indices.end());
    weights.insert(weights.end(), table.weights.begin(), table.weights.end());
    return firstRow;
  };
  append(topo.vertexStencils);
  duTableRow_ = append(topo.duStencils);
  dvTableRow_ = append(topo.dvStencils);
  DERMIS_ASSIGN_OR_RETURN(rowOffsets_, storageBuffer(device, offsets, name + ".stencil_offsets"));
  DERMIS_ASSIGN_OR_RETURN(stencilIndices_, storageBuffer(device, indices, name + ".stencil_indices"));
  DERMIS_ASSIGN_OR_RETURN(stencilWeights_, storageBuffer(device, weights, name + ".stencil_weights"));

  std::vector<gpu::RenderVertexInfo> info(topo.renderVertexCount());
  for (size_t r = 0; r < info.size(); ++r) {
    const uint32_t row = topo.renderVertexToVertex[r];
    const glm::vec3 du = applyRow(topo.duStencils, row, cage.positions);
    const glm::vec3 dv = applyRow(topo.dvStencils, row, cage.positions);
    const glm::vec3 n = glm::normalize(glm::cross(du, dv));
    const glm::vec4 t = restMesh_.tangents[r];
    info[r].tangentCoefficients = glm::vec4(tangentCoefficients(du, dv, n, glm::vec3(t)), t.w);
    info[r].refinedVertex = glm::uvec4(row, 0, 0, 0);
  }
  DERMIS_ASSIGN_OR_RETURN(renderVertexInfo_, storageBuffer(device, info, name + ".render_vertex_info"));
  return okStatus();
}

Status CharacterGeometry::record(rhi::CommandList& list, const SkinningPass& skinning,
                                 const RefinePass& refine, std::span<const glm::mat4> jointMatrices) const {
  DERMIS_TRY(recordSkinning(list, skinning, jointMatrices));
  recordRefinement(list, refine);
  return okStatus();
}

Status CharacterGeometry::recordSkinning(rhi::CommandList& list, const SkinningPass& skinning,
                                         std::span<const glm::mat4> jointMatrices) const {
  if (!isSkinned()) return okStatus();
  if (jointMatrices.size() != jointCount_)
    return geometryError(MessageId::MeshAttributeCount, std::to_string(jointMatrices.size()) +
                                                            " joint matrices given for a skin of " +
                                                            std::to_string(jointCount_) + " joints");
  for (size_t j = 0; j < jointMatrices.size(); ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(jointMatrices[j][c][r]))
          return geometryError(MessageId::MeshNonFinite,
                               "joint matrix " + std::to_string(j) + " is not finite");

  list.transition(jointMatrices_.get(), rhi::ResourceState::CopyDst);
  list.updateBuffer(jointMatrices_.get(), 0, std::as_bytes(jointMatrices));
  const rhi::BufferHandle skinTarget = isRefinedPerFrame() ? skinnedCage_.get() : mesh_.vertices.get();
  skinning.record(list, {restVertices_.get(), influences_.get(), jointMatrices_.get(), skinTarget,
                         skinnedCount_, jointCount_});
  return okStatus();
}

void CharacterGeometry::recordRefinement(rhi::CommandList& list, const RefinePass& refine) const {
  if (!isRefinedPerFrame()) return;
  RefinePass::Inputs inputs;
  inputs.controlVertices = skinnedCage_.get();
  inputs.rowOffsets = rowOffsets_.get();
  inputs.stencilIndices = stencilIndices_.get();
  inputs.stencilWeights = stencilWeights_.get();
  inputs.renderVertices = renderVertexInfo_.get();
  inputs.output = mesh_.vertices.get();
  inputs.renderVertexCount = mesh_.vertexCount;
  inputs.positionTableRow = 0;
  inputs.duTableRow = duTableRow_;
  inputs.dvTableRow = dvTableRow_;
  refine.record(list, inputs);
}

}  // namespace dermis
