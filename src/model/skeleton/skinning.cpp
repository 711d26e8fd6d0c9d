#include <cmath>
#include <string>
#include <utility>

#include "dermis/skeleton.h"

namespace dermis {
namespace {

Error skinningError(MessageId id, std::string message) {
  return makeError(ErrorCode::InvalidArgument, id, std::move(message));
}

// The cofactor matrix is det(M) * inverse-transpose(M). Scaled by sign(det) it points normals the same way as
// the inverse-transpose, and it stays defined (and renormalisable) where M is nearly singular.
glm::dmat3 normalMatrix(const glm::dmat3& m) {
  glm::dmat3 cofactor;
  cofactor[0] = glm::cross(m[1], m[2]);
  cofactor[1] = glm::cross(m[2], m[0]);
  cofactor[2] = glm::cross(m[0], m[1]);
  return glm::determinant(m) < 0.0 ? -cofactor : cofactor;
}

glm::vec3 unitOrZAxis(const glm::dvec3& n) {
  const double length = glm::length(n);
  return (length > 0.0 && std::isfinite(length)) ? glm::vec3(n / length) : glm::vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

Result<SkinnedVertices> skinVertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                     std::span<const glm::uvec4> joints, std::span<const glm::vec4> weights,
                                     std::span<const glm::mat4> jointMatrices) {
  const size_t count = positions.size();
  if (joints.size() != count || weights.size() != count || (!normals.empty() && normals.size() != count))
    return skinningError(MessageId::MeshAttributeCount,
                         "skinVertices: " + std::to_string(count) + " positions, " +
                             std::to_string(normals.size()) + " normals, " + std::to_string(joints.size()) +
                             " joints and " + std::to_string(weights.size()) +
                             " weights; all must match (normals may be empty)");
  for (size_t v = 0; v < count; ++v)
    for (int i = 0; i < 4; ++i)
      if (joints[v][i] >= jointMatrices.size())
        return skinningError(MessageId::MeshIndexOutOfRange,
                             "skinVertices: vertex " + std::to_string(v) + " names joint " +
                                 std::to_string(joints[v][i]) + ", beyond the " +
                                 std::to_string(jointMatrices.size()) + " joint matrices");

  SkinnedVertices out;
  out.positions.reserve(count);
  out.normals.reserve(normals.size());
  for (size_t v = 0; v < count; ++v) {
    glm::dmat4 blended(0.0);
    for (int i = 0; i < 4; ++i) blended += double(weights[v][i]) * glm::dmat4(jointMatrices[joints[v][i]]);
    out.positions.push_back(glm::vec3(blended * glm::dvec4(glm::dvec3(positions[v]), 1.0)));
    if (!normals.empty())
      out.normals.push_back(unitOrZAxis(normalMatrix(glm::dmat3(blended)) * glm::dvec3(normals[v])));
  }
  return out;
}

}  // namespace dermis
