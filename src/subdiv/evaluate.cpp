// evaluate(): the CPU reference of the GPU stencil pass.
#include <cmath>
#include <string>

#include "dermis/subdiv.h"
#include "dermis/tangents.h"

namespace dermis {
namespace {

Error inputError(MessageId id, std::string message) {
  return makeError(ErrorCode::InvalidArgument, id, std::move(message));
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

template <class Vec>
Status checkInput(std::span<const Vec> values, size_t expected, const char* what) {
  if (values.size() != expected)
    return inputError(MessageId::MeshAttributeCount,
                      std::string("evaluate: ") + std::to_string(values.size()) + " " + what +
                          " given, the topology was refined from " + std::to_string(expected));
  for (size_t i = 0; i < values.size(); ++i)
    if (!finite(values[i]))
      return inputError(MessageId::MeshNonFinite, std::string("evaluate: ") + what + " " + std::to_string(i) +
                                                      " is not finite (NaN or Inf)");
  return okStatus();
}

template <class Vec>
std::vector<Vec> apply(const StencilTable& stencils, std::span<const Vec> control) {
  std::vector<Vec> refined(stencils.size(), Vec(0.0f));
  for (size_t i = 0; i < refined.size(); ++i)
    for (uint32_t k = stencils.offsets[i]; k < stencils.offsets[i + 1]; ++k)
      refined[i] += stencils.weights[k] * control[stencils.indices[k]];
  return refined;
}

// Limit normals from the derivative stencils; where they vanish (degenerate geometry, or level 0 where there
// are none) the area-weighted normal of the refined triangles, as triangulate() computes the cage's.
std::vector<glm::vec3> refinedNormals(const RefinedTopology& topology,
                                      const std::vector<glm::vec3>& positions,
                                      std::span<const glm::vec3> control) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  bool needFaceNormals = topology.duStencils.size() != positions.size();
  if (!needFaceNormals) {
    const std::vector<glm::vec3> du = apply(topology.duStencils, control);
    const std::vector<glm::vec3> dv = apply(topology.dvStencils, control);
    for (size_t i = 0; i < normals.size(); ++i) {
      const glm::vec3 n = glm::cross(du[i], dv[i]);
      const float length = glm::length(n);
      if (length > 0.0f && std::isfinite(length)) {
        normals[i] = n / length;
      } else {
        needFaceNormals = true;
      }
    }
  }
  if (needFaceNormals) {
    const std::vector<glm::vec3> faceNormals = computeVertexNormals(positions, topology.triangleVertices);
    for (size_t i = 0; i < normals.size(); ++i)
      if (normals[i] == glm::vec3(0.0f)) normals[i] = faceNormals[i];
  }
  return normals;
}

}  // namespace

Result<RenderMesh> evaluate(const RefinedTopology& topology, std::span<const glm::vec3> controlPositions,
                            std::span<const glm::vec2> controlUvs) {
  DERMIS_TRY(checkInput(controlPositions, topology.controlVertexCount, "control positions"));
  DERMIS_TRY(checkInput(controlUvs, topology.controlUvCount, "control UVs"));

  const std::vector<glm::vec3> positions = apply(topology.vertexStencils, controlPositions);
  const std::vector<glm::vec3> normals = refinedNormals(topology, positions, controlPositions);
  const std::vector<glm::vec2> uvs = apply(topology.uvStencils, controlUvs);

  RenderMesh mesh;
  const size_t count = topology.renderVertexCount();
  mesh.positions.reserve(count);
  mesh.normals.reserve(count);
  mesh.uvs.reserve(count);
  for (size_t r = 0; r < count; ++r) {
    const uint32_t v = topology.renderVertexToVertex[r];
    mesh.positions.push_back(positions[v]);
    mesh.normals.push_back(normals[v]);
    mesh.uvs.push_back(topology.renderVertexToUv.empty() ? glm::vec2(0.0f)
                                                         : uvs[topology.renderVertexToUv[r]]);
  }
  mesh.indices = topology.renderIndices;
  DERMIS_TRY(computeTangents(mesh));
  return mesh;
}

}  // namespace dermis
