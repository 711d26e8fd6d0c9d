#include "dermis/mesh.h"

#include <cmath>
#include <string>
#include <unordered_map>

namespace dermis {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

Error meshError(MessageId id, std::string message) {
  return makeError(ErrorCode::InvalidData, id, std::move(message));
}

template <class Vec>
Status checkFinite(const std::vector<Vec>& values, const char* what) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!finite(values[i]))
      return meshError(MessageId::MeshNonFinite,
                       std::string(what) + " " + std::to_string(i) + " is not finite (NaN or Inf)");
  return okStatus();
}

}  // namespace

Status validate(const ControlMesh& mesh) {
  if (mesh.positions.empty() || mesh.faceVertexCounts.empty())
    return meshError(MessageId::MeshEmpty, "control mesh has no vertices or no faces");
  if (mesh.positions.size() >= (1ull << 31))
    return meshError(MessageId::MeshTooLarge, "control mesh has more than 2^31 vertices");
  DERMIS_TRY(checkFinite(mesh.positions, "position"));
  uint64_t corners = 0;
  for (size_t f = 0; f < mesh.faceVertexCounts.size(); ++f) {
    if (mesh.faceVertexCounts[f] < 3)
      return meshError(MessageId::MeshBadFace, "face " + std::to_string(f) + " has " +
                                                   std::to_string(mesh.faceVertexCounts[f]) +
                                                   " vertices (< 3)");
    corners += mesh.faceVertexCounts[f];
  }
  if (corners != mesh.faceVertexIndices.size())
    return meshError(MessageId::MeshAttributeCount,
                     "face vertex counts add up to " + std::to_string(corners) + " but there are " +
                         std::to_string(mesh.faceVertexIndices.size()) + " face vertex indices");
  for (size_t i = 0; i < mesh.faceVertexIndices.size(); ++i)
    if (mesh.faceVertexIndices[i] >= mesh.positions.size())
      return meshError(MessageId::MeshIndexOutOfRange,
                       "face vertex index " + std::to_string(i) + " = " +
                           std::to_string(mesh.faceVertexIndices[i]) + " is out of range (" +
                           std::to_string(mesh.positions.size()) + " vertices)");
  if (!mesh.faceUvIndices.empty()) {
    if (mesh.faceUvIndices.size() != mesh.faceVertexIndices.size())
      return meshError(MessageId::MeshAttributeCount, "faceUvIndices must be parallel to faceVertexIndices");
    DERMIS_TRY(checkFinite(mesh.uvs, "uv"));
    for (size_t i = 0; i < mesh.faceUvIndices.size(); ++i)
      if (mesh.faceUvIndices[i] >= mesh.uvs.size())
        return meshError(MessageId::MeshIndexOutOfRange,
                         "face uv index " + std::to_string(i) + " is out of range");
  }
  if (!mesh.normals.empty()) {
    if (mesh.normals.size() != mesh.positions.size())
      return meshError(MessageId::MeshAttributeCount, "normals must be one per control vertex");
    DERMIS_TRY(checkFinite(mesh.normals, "normal"));
  }
  if (mesh.joints.size() != mesh.weights.size() ||
      (!mesh.joints.empty() && mesh.joints.size() != mesh.positions.size()))
    return meshError(MessageId::MeshAttributeCount,
                     "joints and weights must both be one per control vertex, or empty");
  for (size_t i = 0; i < mesh.weights.size(); ++i) {
    const glm::vec4 w = mesh.weights[i];
    const float sum = w.x + w.y + w.z + w.w;
    if (!std::isfinite(sum) || w.x < 0 || w.y < 0 || w.z < 0 || w.w < 0 || std::abs(sum - 1.0f) > 1e-3f)
      return meshError(MessageId::MeshBadWeights, "skin weights of vertex " + std::to_string(i) +
                                                      " are negative, non-finite or do not sum to 1");
  }
  for (const EdgeCrease& crease : mesh.creases)
    if (crease.v0 >= mesh.positions.size() || crease.v1 >= mesh.positions.size() || !(crease.sharpness >= 0))
      return meshError(MessageId::MeshIndexOutOfRange,
                       "crease names a vertex out of range or a negative sharpness");
  return okStatus();
}

Status validate(const RenderMesh& mesh) {
  const size_t n = mesh.positions.size();
  if (n == 0 || mesh.indices.empty())
    return meshError(MessageId::MeshEmpty, "render mesh has no vertices or no triangles");
  if (mesh.indices.size() % 3 != 0)
    return meshError(MessageId::MeshAttributeCount, "render mesh index count is not a multiple of 3");
  if (mesh.normals.size() != n || mesh.uvs.size() != n ||
      (!mesh.tangents.empty() && mesh.tangents.size() != n))
    return meshError(MessageId::MeshAttributeCount,
                     "render mesh attributes must all have one entry per vertex");
  DERMIS_TRY(checkFinite(mesh.positions, "position"));
  DERMIS_TRY(checkFinite(mesh.normals, "normal"));
  DERMIS_TRY(checkFinite(mesh.uvs, "uv"));
  for (size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= n)
      return meshError(MessageId::MeshIndexOutOfRange,
                       "index " + std::to_string(i) + " = " + std::to_string(mesh.indices[i]) +
                           " is out of range (" + std::to_string(n) + " vertices)");
  return okStatus();
}

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    // The cross product's length is twice the area: summing unnormalised face normals weights by area.
    const glm::vec3 faceNormal = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    normals[a] += faceNormal;
    normals[b] += faceNormal;
    normals[c] += faceNormal;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = (length > 0.0f && std::isfinite(length)) ? n / length : glm::vec3(0, 0, 1);
  }
  return normals;
}

Result<RenderMesh> triangulate(const ControlMesh& mesh) {
  DERMIS_TRY(validate(mesh));
  RenderMesh out;
  const bool hasUvs = !mesh.faceUvIndices.empty();
  // One render vertex per distinct (control vertex, uv index) pair.
  std::unordered_map<uint64_t, uint32_t> vertexOf;
  std::vector<uint32_t> controlVertexOf;
  auto renderVertex = [&](size_t corner) {
    const uint32_t v = mesh.faceVertexIndices[corner];
    const uint32_t uv = hasUvs ? mesh.faceUvIndices[corner] : 0;
    const uint64_t key = (uint64_t(v) << 32) | uv;
    auto [it, inserted] = vertexOf.try_emplace(key, uint32_t(out.positions.size()));
    if (inserted) {
      out.positions.push_back(mesh.positions[v]);
      out.uvs.push_back(hasUvs ? mesh.uvs[uv] : glm::vec2(0.0f));
      controlVertexOf.push_back(v);
    }
    return it->second;
  };
  size_t corner = 0;
  for (uint32_t count : mesh.faceVertexCounts) {
    const uint32_t first = renderVertex(corner);
    for (uint32_t i = 1; i + 1 < count; ++i) {
      out.indices.push_back(first);
      out.indices.push_back(renderVertex(corner + i));
      out.indices.push_back(renderVertex(corner + i + 1));
    }
    corner += count;
  }
  // Normals are computed on the welded cage so UV seams do not show as shading seams. A host normal of zero
  // length has no direction to normalise (it would turn NaN): that vertex takes the computed one instead.
  std::vector<uint32_t> weldedIndices;
  weldedIndices.reserve(out.indices.size());
  for (uint32_t i : out.indices) weldedIndices.push_back(controlVertexOf[i]);
  const std::vector<glm::vec3> welded = computeVertexNormals(mesh.positions, weldedIndices);
  out.normals.reserve(out.positions.size());
  for (uint32_t v : controlVertexOf) {
    const float length = mesh.normals.empty() ? 0.0f : glm::length(mesh.normals[v]);
    out.normals.push_back(length > 0.0f && std::isfinite(length) ? mesh.normals[v] / length : welded[v]);
  }
  return out;
}

}  // namespace dermis
