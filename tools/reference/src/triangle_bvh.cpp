#include "dermis/reference/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dermis::reference {
namespace {

constexpr uint32_t kLeafSize = 4;

bool hitsBox(const glm::dvec3& origin, const glm::dvec3& inverse, double tMin, double tMax,
             const glm::dvec3& lo, const glm::dvec3& hi) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (lo[a] - origin[a]) * inverse[a];
    double t1 = (hi[a] - origin[a]) * inverse[a];
    if (t0 > t1) std::swap(t0, t1);
    // NaN (0 * inf on a slab face) compares false and leaves the interval unchanged: conservative.
    tMin = t0 > tMin ? t0 : tMin;
    tMax = t1 < tMax ? t1 : tMax;
    if (tMin > tMax) return false;
  }
  return true;
}

}  // namespace

TriangleBvh TriangleBvh::build(std::span<const glm::dvec3> positions, std::span<const uint32_t> indices) {
  TriangleBvh bvh;
  const size_t count = indices.size() / 3;
  std::vector<glm::dvec3> centroids(count), lo(count), hi(count);
  std::vector<Triangle> source(count);
  for (size_t t = 0; t < count; ++t) {
    const glm::dvec3 a = positions[indices[3 * t]], b = positions[indices[3 * t + 1]],
                     c = positions[indices[3 * t + 2]];
    source[t] = {a, b - a, c - a};
    lo[t] = glm::min(a, glm::min(b, c));
    hi[t] = glm::max(a, glm::max(b, c));
    centroids[t] = (a + b + c) / 3.0;
  }
  std::vector<uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  bvh.nodes_.reserve(2 * count / kLeafSize + 2);
  // Median split on the longest axis of the centroids' bounds; an explicit stack of (node, begin, end).
  struct Task {
    uint32_t node, begin, end;
  };
  std::vector<Task> stack;
  bvh.nodes_.push_back({});
  stack.push_back({0, 0, uint32_t(count)});
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    glm::dvec3 boxLo(1e300), boxHi(-1e300), cLo(1e300), cHi(-1e300);
    for (uint32_t i = task.begin; i < task.end; ++i) {
      boxLo = glm::min(boxLo, lo[order[i]]);
      boxHi = glm::max(boxHi, hi[order[i]]);
      cLo = glm::min(cLo, centroids[order[i]]);
      cHi = glm::max(cHi, centroids[order[i]]);
    }
    bvh.nodes_[task.node].lo = boxLo;
    bvh.nodes_[task.node].hi = boxHi;
    if (task.end - task.begin <= kLeafSize) {
      bvh.nodes_[task.node].first = task.begin;
      bvh.nodes_[task.node].count = task.end - task.begin;
      continue;
    }
    const glm::dvec3 extent = cHi - cLo;
    const int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
    const uint32_t mid = task.begin + (task.end - task.begin) / 2;
    std::nth_element(order.begin() + task.begin, order.begin() + mid, order.begin() + task.end,
                     [&](uint32_t x, uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
    const uint32_t left = uint32_t(bvh.nodes_.size());
    bvh.nodes_.push_back({});
    const uint32_t right = uint32_t(bvh.nodes_.size());
    bvh.nodes_.push_back({});
    bvh.nodes_[task.node].first = left;
    bvh.nodes_[task.node].count = 0;
    stack.push_back({right, mid, task.end});
    stack.push_back({left, task.begin, mid});
  }
  bvh.triangles_.resize(count);
  for (size_t i = 0; i < count; ++i) bvh.triangles_[i] = source[order[i]];
  return bvh;
}

bool TriangleBvh::occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tMin,
                           double tMax) const {
  if (nodes_.empty() || triangles_.empty()) return false;
  const glm::dvec3 inverse(1.0 / direction.x, 1.0 / direction.y, 1.0 / direction.z);
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!hitsBox(origin, inverse, tMin, tMax, node.lo, node.hi)) continue;
    if (node.count == 0) {
      if (top + 2 > 128) return true;  // deeper than any balanced tree of < 2^60 triangles; never reached
      stack[top++] = node.first + 1;
      stack[top++] = node.first;
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      // Möller-Trumbore, both sides.
      const Triangle& tri = triangles_[i];
      const glm::dvec3 p = glm::cross(direction, tri.edge2);
      const double det = glm::dot(tri.edge1, p);
      if (std::abs(det) < 1e-300) continue;
      const double inv = 1.0 / det;
      const glm::dvec3 s = origin - tri.a;
      const double u = glm::dot(s, p) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const glm::dvec3 q = glm::cross(s, tri.edge1);
      const double v = glm::dot(direction, q) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = glm::dot(tri.edge2, q) * inv;
      if (t > tMin && t < tMax) return true;
    }
  }
  return false;
}

}  // namespace dermis::reference
