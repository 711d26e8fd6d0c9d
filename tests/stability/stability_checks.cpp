#include "stability_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dermis::stability {

::testing::AssertionResult allFinite(const TexturePixels& pixels, const std::string& what) {
  if (pixels.values.empty()) return ::testing::AssertionFailure() << what << ": nothing was read back";
  size_t bad = 0, first = 0;
  for (size_t i = 0; i < pixels.values.size(); ++i)
    if (!std::isfinite(pixels.values[i]) && bad++ == 0) first = i;
  if (bad == 0) return ::testing::AssertionSuccess();
  const size_t texelIndex = first / pixels.channels;
  return ::testing::AssertionFailure()
         << what << ": " << bad << " non-finite values; first at texel (" << texelIndex % pixels.width << ", "
         << texelIndex / pixels.width << ") channel " << first % pixels.channels << " = "
         << pixels.values[first];
}

CoveredStats coveredStats(const TexturePixels& pixels) {
  CoveredStats stats;
  stats.min = glm::dvec3(std::numeric_limits<double>::infinity());
  stats.max = glm::dvec3(-std::numeric_limits<double>::infinity());
  for (uint32_t y = 0; y < pixels.height; ++y)
    for (uint32_t x = 0; x < pixels.width; ++x) {
      const float* t = texel(pixels, x, y);
      if (pixels.channels == 4 && !(t[3] > 0.0f)) continue;
      ++stats.texels;
      for (int c = 0; c < 3 && c < int(pixels.channels); ++c) {
        stats.sum[c] += t[c];
        stats.min[c] = std::min(stats.min[c], double(t[c]));
        stats.max[c] = std::max(stats.max[c], double(t[c]));
      }
    }
  return stats;
}

glm::dvec3 sampleBilinear(const TexturePixels& pixels, glm::dvec2 uv) {
  const double fx = uv.x * pixels.width - 0.5, fy = uv.y * pixels.height - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const double tx = fx - x0, ty = fy - y0;
  auto at = [&](double x, double y) {
    const uint32_t cx = uint32_t(std::clamp(x, 0.0, double(pixels.width - 1)));
    const uint32_t cy = uint32_t(std::clamp(y, 0.0, double(pixels.height - 1)));
    const float* t = texel(pixels, cx, cy);
    return glm::dvec3(t[0], t[1], t[2]);
  };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), tx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), tx),
                  ty);
}

}  // namespace dermis::stability
