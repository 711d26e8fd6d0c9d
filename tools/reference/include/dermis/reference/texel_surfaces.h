// Texture space on the CPU: for every texel of a W x H light texture, the surface point the GPU's
// texture-space pass shades there (the refined mesh rasterised with its UVs as positions, texel (x, y)
// centred at uv ((x + 0.5) / W, (y + 0.5) / H), row 0 is v = 0; docs/architecture.md), the UV chart it lies
// on and the surface area it stands for.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/mesh.h"

namespace dermis::reference {

enum class TexelCoverage : uint8_t {
  Uncovered,
  Covered,
  Ambiguous,  // the centre lies within a hair of a triangle edge on a chart border: the rasteriser's tie
              // rules decide, so metrics leave it out
};

struct TexelSurface {
  TexelCoverage coverage = TexelCoverage::Uncovered;
  glm::dvec3 positionMm{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  // unit shading normal, world space
  uint32_t chart = 0;                // connected component of the render mesh (UV seams split vertices)
  double areaMm2 = 0.0;              // surface area per texel of the covering triangle
};

std::vector<TexelSurface> rasterizeTexels(const RenderMesh& mesh, const glm::dmat4& modelToWorld,
                                          double millimetresPerUnit, uint32_t width, uint32_t height);

// Chart id per triangle: triangles sharing a render vertex are on the same chart.
std::vector<uint32_t> triangleCharts(const RenderMesh& mesh);

}  // namespace dermis::reference
