// Shared helpers of the subdivision tests: shapes, stencils applied by hand, point-set distances.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/subdiv.h"
#include "obj_reader.h"
#include "test_assets.h"

namespace dermis::test {

inline constexpr const char* kShapes = "opensubdiv-shapes/";

// A shape of ../shared/assets/opensubdiv-shapes (callers check DERMIS_REQUIRE_ASSET first).
inline ControlMesh loadShape(const std::string& file) {
  std::string error;
  std::optional<ControlMesh> mesh = readObj(assetPath(kShapes + file), error);
  if (!mesh) {
    ADD_FAILURE() << error;
    return {};
  }
  return *mesh;
}

// Stencils applied in double, independently of evaluate().
template <class Vec>
std::vector<Vec> applyByHand(const StencilTable& table, std::span<const Vec> control) {
  using Wide = glm::vec<Vec::length(), double>;
  std::vector<Vec> out;
  out.reserve(table.size());
  for (size_t i = 0; i < table.size(); ++i) {
    Wide sum(0.0);
    for (uint32_t k = table.offsets[i]; k < table.offsets[i + 1]; ++k)
      sum += double(table.weights[k]) * Wide(control[table.indices[k]]);
    out.push_back(Vec(sum));
  }
  return out;
}

inline std::vector<glm::vec3> refinedPositions(const RefinedTopology& topology, const ControlMesh& cage) {
  return applyByHand<glm::vec3>(topology.vertexStencils, cage.positions);
}

// The largest distance from a point of `from` to its nearest point of `to` (brute force; the sets are small).
template <class Vec>
double maxNearestDistance(const std::vector<Vec>& from, const std::vector<Vec>& to) {
  double worst = 0.0;
  for (const Vec& p : from) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec& q : to) best = std::min(best, double(glm::length(p - q)));
    worst = std::max(worst, best);
  }
  return worst;
}

// Index of the point of `points` nearest to p.
inline size_t nearestIndex(const std::vector<glm::vec3>& points, const glm::vec3& p) {
  size_t best = 0;
  for (size_t i = 1; i < points.size(); ++i)
    if (glm::length(points[i] - p) < glm::length(points[best] - p)) best = i;
  return best;
}

// The cage with every quad split along its (0, 2) diagonal (UVs kept), for the Loop scheme.
inline ControlMesh triangulatedQuads(const ControlMesh& cage) {
  ControlMesh out = cage;
  out.faceVertexCounts.clear();
  out.faceVertexIndices.clear();
  out.faceUvIndices.clear();
  size_t first = 0;
  for (uint32_t n : cage.faceVertexCounts) {
    for (uint32_t i = 1; i + 1 < n; ++i) {
      for (size_t c : {first, first + i, first + i + 1}) {
        out.faceVertexIndices.push_back(cage.faceVertexIndices[c]);
        if (!cage.faceUvIndices.empty()) out.faceUvIndices.push_back(cage.faceUvIndices[c]);
      }
      out.faceVertexCounts.push_back(3);
    }
    first += n;
  }
  return out;
}

// A closed prism over a regular n-gon: two n-gon caps and n quads, wound outward; no UVs.
inline ControlMesh prism(uint32_t n) {
  ControlMesh mesh;
  for (uint32_t z = 0; z < 2; ++z)
    for (uint32_t i = 0; i < n; ++i) {
      const float a = 2.0f * 3.14159265f * float(i) / float(n);
      mesh.positions.push_back({std::cos(a), std::sin(a), z == 0 ? -0.6f : 0.6f});
    }
  mesh.faceVertexCounts.push_back(n);
  for (uint32_t i = n; i-- > 0;) mesh.faceVertexIndices.push_back(i);  // bottom, seen from below
  mesh.faceVertexCounts.push_back(n);
  for (uint32_t i = 0; i < n; ++i) mesh.faceVertexIndices.push_back(n + i);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    mesh.faceVertexCounts.push_back(4);
    mesh.faceVertexIndices.insert(mesh.faceVertexIndices.end(), {i, j, n + j, n + i});
  }
  return mesh;
}

// A closed cage with every edge creased at `sharpness`.
inline ControlMesh withAllEdgesCreased(ControlMesh cage, float sharpness) {
  size_t first = 0;
  for (uint32_t n : cage.faceVertexCounts) {
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = cage.faceVertexIndices[first + i], b = cage.faceVertexIndices[first + (i + 1) % n];
      if (a < b) cage.creases.push_back({a, b, sharpness});  // each closed-mesh edge once
    }
    first += n;
  }
  return cage;
}

inline double rowSum(const StencilTable& table, size_t row) {
  double sum = 0.0;
  for (uint32_t k = table.offsets[row]; k < table.offsets[row + 1]; ++k) sum += table.weights[k];
  return sum;
}

}  // namespace dermis::test
