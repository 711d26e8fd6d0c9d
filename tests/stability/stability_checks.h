// Texel checks shared by the stability cases: finiteness of every texel, statistics over the covered (alpha >
// 0) texels, and a bilinear lookup for comparing the two sides of a UV seam.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "dermis/readback.h"

namespace dermis::stability {

// Success when every value of every texel is finite; else the count and the first offending texel.
::testing::AssertionResult allFinite(const TexturePixels& pixels, const std::string& what);

// Per channel over texels with alpha > 0 (for a 4-channel texture; every texel for fewer channels).
struct CoveredStats {
  size_t texels = 0;
  glm::dvec3 sum{0.0};
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
};
CoveredStats coveredStats(const TexturePixels& pixels);

inline const float* texel(const TexturePixels& pixels, uint32_t x, uint32_t y) {
  return &pixels.values[(size_t(y) * pixels.width + x) * pixels.channels];
}
inline bool covered(const TexturePixels& pixels, uint32_t x, uint32_t y) {
  return texel(pixels, x, y)[3] > 0.0f;
}

// rgb at uv, bilinear between texel centres ((x + 0.5) / width), clamp to edge: what the final pass's
// sampler reads.
glm::dvec3 sampleBilinear(const TexturePixels& pixels, glm::dvec2 uv);

// Half-float rounding: |x - half(x)| <= kHalfUlp * |x| for normal halves (2^-11, round to nearest).
inline constexpr double kHalfUlp = 1.0 / 2048.0;

}  // namespace dermis::stability
