#include "dermis/reference/texel_surfaces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dermis::reference {
namespace {

// Barycentric margin (in units of the triangle) within which a texel centre counts as on an edge.
constexpr double kEdgeMargin = 1e-4;

glm::dvec3 unitOrZ(const glm::dvec3& v) {
  const double length = glm::length(v);
  return (length > 1e-12 && std::isfinite(length)) ? v / length : glm::dvec3(0, 0, 1);
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<uint32_t> triangleCharts(const RenderMesh& mesh) {
  std::vector<uint32_t> parent(mesh.vertexCount());
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 1; k < 3; ++k) {
      const uint32_t a = findRoot(parent, mesh.indices[3 * t]), b = findRoot(parent, mesh.indices[3 * t + k]);
      if (a != b) parent[b] = a;
    }
  std::vector<uint32_t> charts(mesh.triangleCount());
  for (size_t t = 0; t < charts.size(); ++t) charts[t] = findRoot(parent, mesh.indices[3 * t]);
  return charts;
}

std::vector<TexelSurface> rasterizeTexels(const RenderMesh& mesh, const glm::dmat4& modelToWorld,
                                          double millimetresPerUnit, uint32_t width, uint32_t height) {
  const glm::dmat4 toMm = glm::dmat4(glm::dmat3(millimetresPerUnit)) * modelToWorld;
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(modelToWorld)));
  const std::vector<uint32_t> charts = triangleCharts(mesh);
  const size_t count = size_t(width) * height;
  std::vector<TexelSurface> texels(count);
  std::vector<double> best(count, -std::numeric_limits<double>::infinity());
  std::vector<uint8_t> touching(count, 0);  // triangles whose margin at the centre is > -kEdgeMargin
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
    const glm::dvec2 size(width, height);
    const glm::dvec2 a = glm::dvec2(mesh.uvs[i0]) * size, b = glm::dvec2(mesh.uvs[i1]) * size,
                     c = glm::dvec2(mesh.uvs[i2]) * size;
    const double uvArea = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(uvArea) < 1e-12) continue;
    const glm::dvec3 pa = glm::dvec3(toMm * glm::dvec4(glm::dvec3(mesh.positions[i0]), 1.0));
    const glm::dvec3 pb = glm::dvec3(toMm * glm::dvec4(glm::dvec3(mesh.positions[i1]), 1.0));
    const glm::dvec3 pc = glm::dvec3(toMm * glm::dvec4(glm::dvec3(mesh.positions[i2]), 1.0));
    const double texelArea = 0.5 * glm::length(glm::cross(pb - pa, pc - pa)) / (0.5 * std::abs(uvArea));
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))) - 1);
    const int x1 = std::min(int(width) - 1, int(std::ceil(std::max({a.x, b.x, c.x}))) + 1);
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))) - 1);
    const int y1 = std::min(int(height) - 1, int(std::ceil(std::max({a.y, b.y, c.y}))) + 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / uvArea;
        const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / uvArea;
        const double l0 = 1.0 - l1 - l2;
        const double margin = std::min({l0, l1, l2});
        const size_t index = size_t(y) * width + x;
        if (margin > -kEdgeMargin && touching[index] < 255) ++touching[index];
        if (margin <= best[index]) continue;
        best[index] = margin;
        TexelSurface& s = texels[index];
        s.positionMm = l0 * pa + l1 * pb + l2 * pc;
        s.normal =
            unitOrZ(normalMatrix * (l0 * glm::dvec3(mesh.normals[i0]) + l1 * glm::dvec3(mesh.normals[i1]) +
                                    l2 * glm::dvec3(mesh.normals[i2])));
        s.chart = charts[t];
        s.areaMm2 = texelArea;
      }
  }
  for (size_t i = 0; i < count; ++i) {
    // A centre on an edge shared by two triangles is covered whichever wins the tie; on a chart border
    // (one triangle) the rasteriser's rules decide.
    if (best[i] > kEdgeMargin || (best[i] > -kEdgeMargin && touching[i] >= 2))
      texels[i].coverage = TexelCoverage::Covered;
    else if (best[i] > -kEdgeMargin)
      texels[i].coverage = TexelCoverage::Ambiguous;
    else
      texels[i] = TexelSurface{};
  }
  return texels;
}

}  // namespace dermis::reference
