// CPU references (double precision) of the dilation and blur passes. The blur mirrors
// shaders/include/dermis/blur.glsl step by step: the same Poisson-disc tables (model/poisson_disc.h),
// rotation hash, bilinear rule (texel centres at +0.5, clamp-to-edge) and drop rule.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/readback.h"

namespace dermis::test {

// The exact Euclidean distance, in texels between texel centres, from every texel to its nearest chart texel
// (alpha > 0): 0 on charts, +infinity where none lies within maxDistance. An exact distance transform.
std::vector<double> referenceChartDistance(const TexturePixels& light, double maxDistance);

struct BlurSettings {
  float maxRadiusTexels = 0.0f;  // mm on the stretch map (texels without one)
  glm::vec3 channelScale{1.0f};
  uint32_t taps = 16;
  bool rotate = true;
  const TexturePixels* stretch = nullptr;  // mm per texel along u, v (alpha 0: no blur); null: 1 everywhere
};

struct ReferenceBlurTexel {
  glm::dvec4 value{0.0};
  // Some tap lies within 1e-4 texel of a footprint boundary across which its drop decision changes: float
  // rounding on the GPU may decide either way there, so the texel has no single right answer.
  bool ambiguous = false;
};

// The blur of `dilated` (the pass's input as the GPU holds it), texel by texel.
std::vector<ReferenceBlurTexel> referenceBlur(const TexturePixels& dilated, const BlurSettings& settings);

}  // namespace dermis::test
