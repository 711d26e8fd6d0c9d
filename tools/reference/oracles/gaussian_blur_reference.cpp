#include "gaussian_blur_reference.h"

#include <algorithm>
#include <cmath>

namespace dermis::test {
namespace {

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<glm::dvec4> values;
  std::vector<bool> ambiguous;
  const glm::dvec4& at(int x, int y) const { return values[size_t(y) * width + size_t(x)]; }
  bool unsure(int x, int y) const { return ambiguous[size_t(y) * width + size_t(x)]; }
};

Image fromPixels(const TexturePixels& pixels) {
  Image image{pixels.width, pixels.height, {}, {}};
  image.values.resize(size_t(pixels.width) * pixels.height);
  image.ambiguous.assign(image.values.size(), false);
  for (size_t i = 0; i < image.values.size(); ++i)
    image.values[i] = glm::dvec4(pixels.values[i * 4], pixels.values[i * 4 + 1], pixels.values[i * 4 + 2],
                                 pixels.values[i * 4 + 3]);
  return image;
}

constexpr double kBoundary = 1e-4;       // texels: a tap this close to a texel centre may land on either side
constexpr double kSigmaBoundary = 1e-5;  // relative: float rounding of sigma at the sub-texel threshold

// One 1D pass; `direction` 0 along x (u), 1 along y (v).
Image pass(const Image& in, const TexturePixels& stretch, const glm::dvec3& sigmaMm, uint32_t taps,
           int direction) {
  Image out = in;
  const int half = int(taps / 2);
  const bool hermite = half == 1;  // the 3-point Gauss-Hermite rule, as gaussian_blur.glsl
  const double spacing =
      hermite ? double(kGaussHermite3Node) : double(kSeparableExtentSigmas) / std::max(half, 1);
  const int extent = int(direction == 0 ? in.width : in.height);
  for (int y = 0; y < int(in.height); ++y) {
    for (int x = 0; x < int(in.width); ++x) {
      const size_t index = size_t(y) * in.width + size_t(x);
      const glm::dvec4 centre = in.at(x, y);
      const float* s = &stretch.values[index * 4];
      bool unsure = in.unsure(x, y);
      if (!(centre.w > 0.0) || !(s[3] > 0.0f)) {
        out.ambiguous[index] = unsure;
        continue;
      }
      const double mmPerTexel = std::max(double(direction == 0 ? s[0] : s[1]), 1e-3);
      const int along = direction == 0 ? x : y;
      for (int c = 0; c < 3; ++c) {
        const double sigma = centre.w * sigmaMm[c] / mmPerTexel;
        if (std::abs(sigma - kSubTexelSigma) <= kSigmaBoundary * kSubTexelSigma) unsure = true;
        if (!(sigma >= kSubTexelSigma)) continue;
        double sum = 0.0, weightSum = 0.0;
        for (int i = -half; i <= half; ++i) {
          const double offset = i * spacing;
          const double f = along + offset * sigma;
          const double base = std::floor(f);
          const double t = f - base;
          const int i0 = std::clamp(int(base), 0, extent - 1), i1 = std::clamp(int(base) + 1, 0, extent - 1);
          const int ax = direction == 0 ? i0 : x, ay = direction == 0 ? y : i0;
          const int bx = direction == 0 ? i1 : x, by = direction == 0 ? y : i1;
          const glm::dvec4& a = in.at(ax, ay);
          const glm::dvec4& b = in.at(bx, by);
          const bool aCovered = a.w > 0.0, bCovered = b.w > 0.0;
          if (i != 0 && aCovered != bCovered && (t < kBoundary || t > 1.0 - kBoundary)) unsure = true;
          if (!aCovered || (t > 0.0 && !bCovered)) continue;
          unsure = unsure || in.unsure(ax, ay) || (t > 0.0 && in.unsure(bx, by));
          const double w = hermite ? (i == 0 ? double(kGaussHermite3CentreWeight) : 1.0)
                                   : std::exp(-0.5 * offset * offset);
          sum += w * (a[c] + t * (b[c] - a[c]));
          weightSum += w;
        }
        out.values[index][c] = sum / weightSum;
      }
      out.ambiguous[index] = unsure;
    }
  }
  return out;
}

}  // namespace

std::vector<ReferenceSeparableTexel> referenceSeparableBlur(const TexturePixels& source,
                                                            const TexturePixels& stretch,
                                                            const SeparableKernel& kernel, uint32_t taps) {
  const Image light = fromPixels(source);
  Image step = light;
  std::vector<glm::dvec3> sum(light.values.size());
  for (size_t i = 0; i < sum.size(); ++i)
    sum[i] = glm::dvec3(kernel.identityWeight) * glm::dvec3(light.values[i]);
  std::vector<bool> unsure(light.values.size(), false);
  for (const GaussianStep& g : kernel.steps) {
    const Image horizontal = pass(step, stretch, glm::dvec3(g.sigmaMm), taps, 0);
    step = pass(horizontal, stretch, glm::dvec3(g.sigmaMm), taps, 1);
    for (size_t i = 0; i < sum.size(); ++i) {
      sum[i] += glm::dvec3(g.weight) * glm::dvec3(step.values[i]);
      unsure[i] = unsure[i] || step.ambiguous[i];
    }
  }
  std::vector<ReferenceSeparableTexel> out(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) out[i] = {glm::dvec4(sum[i], light.values[i].w), unsure[i]};
  return out;
}

}  // namespace dermis::test
