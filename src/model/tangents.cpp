// Per-vertex tangent frames following MikkTSpace's construction (Morten Mikkelsen's reference implementation
// is not packaged for Debian): per-triangle tangent and bitangent from the UV derivatives, each projected
// into the vertex's tangent plane, normalised and accumulated weighted by the triangle's angle at that
// corner, then Gram-Schmidt against the normal. The reference additionally splits a vertex whose triangles
// disagree on UV orientation (a folded UV layout); here such a vertex takes the sign of its accumulated
// bitangent. Where UV orientation is consistent around each render vertex, which UV seams guarantee for
// mirrored islands, the frames match what MikkTSpace bakers use.
#include "dermis/tangents.h"

#include <cmath>

namespace dermis {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// v / |v|, or zero when v has no usable direction.
glm::vec3 normalizedOrZero(const glm::vec3& v) {
  const float length = glm::length(v);
  return (length > 0.0f && std::isfinite(length)) ? v / length : glm::vec3(0.0f);
}

// v without its component along the unit normal n, normalised (zero if v is along n).
glm::vec3 tangentPlane(const glm::vec3& v, const glm::vec3& n) {
  return normalizedOrZero(v - glm::dot(v, n) * n);
}

// Any unit vector orthogonal to the unit normal n: n crossed with the axis it is least aligned with.
glm::vec3 anyOrthogonal(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.x) < 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(n, axis));
}

// The angle of a triangle at corner p between edges to a and b; zero for a degenerate corner.
float cornerAngle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ea = normalizedOrZero(a - p), eb = normalizedOrZero(b - p);
  if (ea == glm::vec3(0.0f) || eb == glm::vec3(0.0f)) return 0.0f;
  return std::acos(glm::clamp(glm::dot(ea, eb), -1.0f, 1.0f));
}

}  // namespace

Status computeTangents(RenderMesh& mesh) {
  DERMIS_TRY(validate(mesh));
  const size_t n = mesh.positions.size();
  std::vector<glm::vec3> normals(n);
  for (size_t i = 0; i < n; ++i) {
    normals[i] = normalizedOrZero(mesh.normals[i]);
    if (normals[i] == glm::vec3(0.0f)) normals[i] = glm::vec3(0, 0, 1);
  }

  std::vector<glm::vec3> tangentSum(n, glm::vec3(0.0f)), bitangentSum(n, glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t corner[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::vec3 e1 = mesh.positions[corner[1]] - mesh.positions[corner[0]];
    const glm::vec3 e2 = mesh.positions[corner[2]] - mesh.positions[corner[0]];
    const glm::vec2 d1 = mesh.uvs[corner[1]] - mesh.uvs[corner[0]];
    const glm::vec2 d2 = mesh.uvs[corner[2]] - mesh.uvs[corner[0]];
    // Twice the signed UV area; zero means the UVs give no direction, and the triangle is skipped.
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (det == 0.0f || !std::isfinite(det)) continue;
    // dP/du and dP/dv of the triangle's affine map from UV to position.
    const glm::vec3 faceTangent = normalizedOrZero((e1 * d2.y - e2 * d1.y) / det);
    const glm::vec3 faceBitangent = normalizedOrZero((e2 * d1.x - e1 * d2.x) / det);
    if (!finite(faceTangent) || !finite(faceBitangent)) continue;
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = corner[c];
      const float angle = cornerAngle(mesh.positions[v], mesh.positions[corner[(c + 1) % 3]],
                                      mesh.positions[corner[(c + 2) % 3]]);
      tangentSum[v] += angle * tangentPlane(faceTangent, normals[v]);
      bitangentSum[v] += angle * tangentPlane(faceBitangent, normals[v]);
    }
  }

  mesh.tangents.resize(n);
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 tangent = tangentPlane(tangentSum[i], normals[i]);
    if (tangent == glm::vec3(0.0f)) tangent = anyOrthogonal(normals[i]);
    const float sign = glm::dot(glm::cross(normals[i], tangent), bitangentSum[i]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[i] = glm::vec4(tangent, sign);
  }
  return okStatus();
}

}  // namespace dermis
