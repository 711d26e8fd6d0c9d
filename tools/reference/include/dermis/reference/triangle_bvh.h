// A bounding-volume hierarchy over triangles for exact visibility (shadow rays) in the CPU reference: the
// ground truth the GPU shadow map is measured against.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace dermis::reference {

class TriangleBvh {
 public:
  // Triangles are corners (a, b, c) of `positions` taken three indices at a time.
  static TriangleBvh build(std::span<const glm::dvec3> positions, std::span<const uint32_t> indices);

  // True when the segment origin + t * direction, t in (tMin, tMax), hits a triangle (either side).
  bool occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tMin, double tMax) const;

  size_t triangleCount() const { return triangles_.size(); }

 private:
  struct Triangle {
    glm::dvec3 a, edge1, edge2;
  };
  struct Node {
    glm::dvec3 lo, hi;
    uint32_t first = 0;  // leaf: first triangle; inner: first child (the second is first + 1)
    uint32_t count = 0;  // triangles in a leaf, 0 for an inner node
  };
  std::vector<Triangle> triangles_;
  std::vector<Node> nodes_;
};

}  // namespace dermis::reference
