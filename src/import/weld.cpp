#include "weld.h"

#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>

namespace dermis::import::detail {
namespace {

// Adding +0 turns -0 into +0, so values that compare equal also hash equal.
float canonical(float value) {
  return value + 0.0f;
}

struct VertexKey {
  glm::vec3 position;
  glm::uvec4 joints;
  glm::vec4 weights;
  bool operator==(const VertexKey&) const = default;
};

struct UvKey {
  uint32_t vertex;
  glm::vec2 uv;
  bool operator==(const UvKey&) const = default;
};

template <class T>
size_t hashBytes(const T& value) {
  // FNV-1a over the bytes; keys are built from canonical floats and have no padding (asserted below).
  const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
  uint64_t hash = 1469598103934665603ull;
  for (size_t i = 0; i < sizeof(T); ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  return size_t(hash);
}

static_assert(sizeof(VertexKey) == 44 && sizeof(UvKey) == 12, "hashed keys must have no padding");

struct VertexKeyHash {
  size_t operator()(const VertexKey& key) const { return hashBytes(key); }
};
struct UvKeyHash {
  size_t operator()(const UvKey& key) const { return hashBytes(key); }
};

}  // namespace

Result<ControlMesh> weld(const MeshSoup& soup, Warnings& warnings) {
  const size_t soupCount = soup.positions.size();
  const bool skinned = !soup.joints.empty();
  std::vector<bool> referenced(soupCount, false);
  for (uint32_t i : soup.indices) referenced[i] = true;

  ControlMesh cage;
  std::vector<uint32_t> weldedOf(soupCount, UINT32_MAX);
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> vertexOf;
  for (size_t v = 0; v < soupCount; ++v) {
    if (!referenced[v]) continue;
    const glm::vec3& p = soup.positions[v];
    VertexKey key{glm::vec3(canonical(p.x), canonical(p.y), canonical(p.z)), glm::uvec4(0), glm::vec4(0.0f)};
    if (skinned) {
      key.joints = soup.joints[v];
      const glm::vec4& w = soup.weights[v];
      key.weights = glm::vec4(canonical(w.x), canonical(w.y), canonical(w.z), canonical(w.w));
    }
    const auto [it, inserted] = vertexOf.try_emplace(key, uint32_t(cage.positions.size()));
    if (inserted) {
      cage.positions.push_back(p);
      if (skinned) {
        cage.joints.push_back(soup.joints[v]);
        cage.weights.push_back(soup.weights[v]);
      }
    }
    weldedOf[v] = it->second;
  }

  const bool hasUvs = !soup.uvs.empty();
  std::unordered_map<UvKey, uint32_t, UvKeyHash> uvOf;
  size_t degenerate = 0;
  for (size_t t = 0; t + 2 < soup.indices.size(); t += 3) {
    const uint32_t corners[3] = {soup.indices[t], soup.indices[t + 1], soup.indices[t + 2]};
    const uint32_t a = weldedOf[corners[0]], b = weldedOf[corners[1]], c = weldedOf[corners[2]];
    if (a == b || b == c || a == c) {
      ++degenerate;
      continue;
    }
    cage.faceVertexCounts.push_back(3);
    for (uint32_t corner : corners) {
      const uint32_t vertex = weldedOf[corner];
      cage.faceVertexIndices.push_back(vertex);
      if (!hasUvs) continue;
      const glm::vec2& uv = soup.uvs[corner];
      const UvKey key{vertex, glm::vec2(canonical(uv.x), canonical(uv.y))};
      const auto [it, inserted] = uvOf.try_emplace(key, uint32_t(cage.uvs.size()));
      if (inserted) cage.uvs.push_back(uv);
      cage.faceUvIndices.push_back(it->second);
    }
  }
  if (cage.faceVertexCounts.empty())
    return importError(dermis::MessageId::MeshEmpty,
                       "the mesh has no triangles with three distinct vertices");
  if (degenerate > 0)
    warnings.push_back(
        {MessageId::GltfWarning, std::to_string(degenerate) +
                                     " triangles collapse to a repeated vertex after welding and "
                                     "were dropped"});

  const std::vector<glm::vec3> computed = computeVertexNormals(cage.positions, cage.faceVertexIndices);
  if (soup.normals.empty()) {
    cage.normals = computed;
  } else {
    std::vector<glm::dvec3> sums(cage.positions.size(), glm::dvec3(0.0));
    for (size_t v = 0; v < soupCount; ++v)
      if (weldedOf[v] != UINT32_MAX) sums[weldedOf[v]] += glm::dvec3(soup.normals[v]);
    cage.normals.resize(cage.positions.size());
    for (size_t v = 0; v < sums.size(); ++v) {
      const double length = glm::length(sums[v]);
      cage.normals[v] = (length > 1e-12 && std::isfinite(length)) ? glm::vec3(sums[v] / length) : computed[v];
    }
  }
  DERMIS_TRY(validate(cage));
  return cage;
}

}  // namespace dermis::import::detail
