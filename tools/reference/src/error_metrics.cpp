#include "dermis/reference/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dermis::reference {
namespace {

Error mismatch(std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::ReferenceMismatch, std::move(message));
}

glm::dvec3 rgbAt(std::span<const float> rgba, size_t texel) {
  return glm::dvec3(rgba[4 * texel], rgba[4 * texel + 1], rgba[4 * texel + 2]);
}

glm::dvec3 ratio(const glm::dvec3& numerator, const glm::dvec3& denominator) {
  glm::dvec3 r(0.0);
  for (int c = 0; c < 3; ++c) r[c] = denominator[c] > 0.0 ? numerator[c] / denominator[c] : 0.0;
  return r;
}

// Whether every texel within k of (x, y) is covered and on `chart`.
bool isInterior(const ReferenceLight& r, int x, int y, int k, uint32_t chart) {
  if (x < k || y < k || x + k >= int(r.width) || y + k >= int(r.height)) return false;
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx) {
      const size_t i = size_t(y + dy) * r.width + size_t(x + dx);
      if (r.coverage[i] != TexelCoverage::Covered || r.chart[i] != chart) return false;
    }
  return true;
}

}  // namespace

uint32_t seamBandTexels(uint32_t width, uint32_t height) {
  return std::max(2u, std::max(width, height) / 256u);
}

Result<LightTextureError> compareLightTexture(const ReferenceLight& r, std::span<const float> blurred,
                                              std::span<const float> light) {
  const size_t count = r.texelCount();
  if (blurred.size() != 4 * count || light.size() != 4 * count)
    return mismatch("GPU textures have " + std::to_string(blurred.size() / 4) + " and " +
                    std::to_string(light.size() / 4) + " texels, the reference " + std::to_string(count));
  const int k = int(seamBandTexels(r.width, r.height));
  glm::dvec3 errInterior(0.0), refInterior(0.0), errSeam(0.0), refSeam(0.0);
  glm::dvec3 gpuOut(0.0), gpuIn(0.0), refOut(0.0), refIn(0.0);
  LightTextureError e;
  for (uint32_t y = 0; y < r.height; ++y)
    for (uint32_t x = 0; x < r.width; ++x) {
      const size_t i = size_t(y) * r.width + x;
      if (r.coverage[i] != TexelCoverage::Covered) continue;
      const double a = r.areaMm2[i];
      const glm::dvec3 reference(r.exitance[i]);
      const glm::dvec3 gpu = rgbAt(blurred, i);
      const glm::dvec3 d = gpu - reference;
      if (isInterior(r, int(x), int(y), k, r.chart[i])) {
        errInterior += a * d * d;
        refInterior += a * reference * reference;
        ++e.interiorTexels;
      } else {
        errSeam += a * d * d;
        refSeam += a * reference * reference;
        ++e.seamTexels;
      }
      gpuOut += a * gpu;
      gpuIn += a * rgbAt(light, i);
      refOut += a * reference;
      refIn += a * glm::dvec3(r.irradiance[i]);
    }
  e.interior = glm::sqrt(ratio(errInterior, refInterior));
  e.seam = glm::sqrt(ratio(errSeam, refSeam));
  e.energyRatio = ratio(gpuOut, gpuIn);
  e.referenceEnergyRatio = ratio(refOut, refIn);
  return e;
}

Result<glm::dvec3> imageRelativeRmse(std::span<const float> a, std::span<const float> b) {
  if (a.size() != b.size() || a.size() % 4 != 0)
    return mismatch("images of " + std::to_string(a.size() / 4) + " and " + std::to_string(b.size() / 4) +
                    " pixels");
  glm::dvec3 err(0.0), ref(0.0);
  for (size_t i = 0; i < a.size() / 4; ++i) {
    if (!(a[4 * i + 3] > 0.0f && b[4 * i + 3] > 0.0f)) continue;
    const glm::dvec3 d = rgbAt(a, i) - rgbAt(b, i);
    err += d * d;
    ref += rgbAt(b, i) * rgbAt(b, i);
  }
  return glm::sqrt(ratio(err, ref));
}

}  // namespace dermis::reference
