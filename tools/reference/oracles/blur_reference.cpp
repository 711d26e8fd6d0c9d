#include "blur_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/poisson_disc.h"

namespace dermis::test {
namespace {

// Farther than any float rounding of a tap position on the GPU (about 1e-5 texel at 256 texels).
constexpr double kBoundaryMargin = 1e-4;

struct Texels {
  const TexturePixels& image;
  glm::dvec4 at(int x, int y) const {
    x = std::clamp(x, 0, int(image.width) - 1);
    y = std::clamp(y, 0, int(image.height) - 1);
    const float* t = &image.values[(size_t(y) * image.width + size_t(x)) * 4];
    return {t[0], t[1], t[2], t[3]};
  }
};

uint32_t pcgHash(uint32_t v) {
  const uint32_t state = v * 747796405u + 2891336453u;
  const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

glm::dvec2 rotation(int x, int y) {
  const uint32_t h = pcgHash(uint32_t(x) + pcgHash(uint32_t(y)));
  const double angle = double(h >> 8u) * (2.0 * std::numbers::pi / 16777216.0);
  return {std::cos(angle), std::sin(angle)};
}

// dermisCoveredBilinear: false when a texel of the footprint with a non-zero weight is uncovered.
bool coveredBilinear(const Texels& texels, glm::dvec2 position, int channel, double& value) {
  const glm::dvec2 f = position - 0.5;
  const glm::dvec2 base = glm::floor(f);
  const glm::dvec2 t = f - base;
  const int x0 = int(base.x), y0 = int(base.y);
  const glm::dvec4 corners[4] = {texels.at(x0, y0), texels.at(x0 + 1, y0), texels.at(x0, y0 + 1),
                                 texels.at(x0 + 1, y0 + 1)};
  const double weights[4] = {(1 - t.x) * (1 - t.y), t.x * (1 - t.y), (1 - t.x) * t.y, t.x * t.y};
  const double bottom = corners[0][channel] + t.x * (corners[1][channel] - corners[0][channel]);
  const double top = corners[2][channel] + t.x * (corners[3][channel] - corners[2][channel]);
  value = bottom + t.y * (top - bottom);
  bool covered = true;
  for (int i = 0; i < 4; ++i)
    if (weights[i] > 0.0 && !(corners[i].w > 0.0)) covered = false;
  return covered;
}

// Whether moving the tap by the margin can flip its drop decision.
bool nearDecisionBoundary(const Texels& texels, glm::dvec2 position, int channel, bool covered) {
  const glm::dvec2 t = glm::fract(position - 0.5);
  if (std::min({t.x, 1.0 - t.x, t.y, 1.0 - t.y}) > kBoundaryMargin) return false;
  double ignored;
  for (const glm::dvec2 nudge : {glm::dvec2(1, 1), glm::dvec2(1, -1), glm::dvec2(-1, 1), glm::dvec2(-1, -1)})
    if (coveredBilinear(texels, position + kBoundaryMargin * nudge, channel, ignored) != covered) return true;
  return false;
}

// Stands in for infinity in the distance transform, whose parabola intersections need finite arithmetic.
constexpr double kFar = 1e20;

// The exact 1D squared distance transform of Felzenszwalb and Huttenlocher ("Distance Transforms of Sampled
// Functions", 2012): out[q] = min over p of (q - p)^2 + f[p], by the lower envelope of parabolas. Applied to
// columns and then rows it gives exact 2D squared Euclidean distances; all values are integers, exact in
// doubles.
void squaredDistance1d(const std::vector<double>& f, size_t n, std::vector<double>& out) {
  std::vector<size_t> vertex(n);
  std::vector<double> boundary(n + 1);
  size_t k = 0;
  boundary[0] = -std::numeric_limits<double>::infinity();
  boundary[1] = std::numeric_limits<double>::infinity();
  for (size_t q = 1; q < n; ++q) {
    auto intersection = [&](size_t p) {
      return ((f[q] + double(q * q)) - (f[p] + double(p * p))) / (2.0 * double(q) - 2.0 * double(p));
    };
    double s = intersection(vertex[k]);
    while (s <= boundary[k]) s = intersection(vertex[--k]);
    vertex[++k] = q;
    boundary[k] = s;
    boundary[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (size_t q = 0; q < n; ++q) {
    while (boundary[k + 1] < double(q)) ++k;
    const double d = double(q) - double(vertex[k]);
    out[q] = d * d + f[vertex[k]];
  }
}

}  // namespace

std::vector<double> referenceChartDistance(const TexturePixels& light, double maxDistance) {
  const size_t width = light.width, height = light.height;
  // Squared distances: 0 on charts, "infinite" elsewhere, transformed by columns and then by rows.
  std::vector<double> squared(width * height);
  for (size_t i = 0; i < squared.size(); ++i) squared[i] = light.values[i * 4 + 3] > 0.0f ? 0.0 : kFar;
  std::vector<double> line(std::max(width, height)), transformed(line.size());
  for (size_t x = 0; x < width; ++x) {
    for (size_t y = 0; y < height; ++y) line[y] = squared[y * width + x];
    squaredDistance1d(line, height, transformed);
    for (size_t y = 0; y < height; ++y) squared[y * width + x] = transformed[y];
  }
  for (size_t y = 0; y < height; ++y) {
    std::copy_n(squared.begin() + std::ptrdiff_t(y * width), width, line.begin());
    squaredDistance1d(line, width, transformed);
    std::copy_n(transformed.begin(), width, squared.begin() + std::ptrdiff_t(y * width));
  }
  std::vector<double> distance(squared.size());
  for (size_t i = 0; i < squared.size(); ++i) {
    const double d = std::sqrt(squared[i]);
    distance[i] = d <= maxDistance ? d : std::numeric_limits<double>::infinity();
  }
  return distance;
}

std::vector<ReferenceBlurTexel> referenceBlur(const TexturePixels& dilated, const BlurSettings& settings) {
  const Texels texels{dilated};
  const std::span<const PoissonTap> taps = poissonDisc(settings.taps);
  const double maxRadius = std::max(double(settings.maxRadiusTexels), 0.0);
  std::vector<ReferenceBlurTexel> out(size_t(dilated.width) * dilated.height);
  for (int y = 0; y < int(dilated.height); ++y) {
    for (int x = 0; x < int(dilated.width); ++x) {
      ReferenceBlurTexel& result = out[size_t(y) * dilated.width + size_t(x)];
      const glm::dvec4 centre = texels.at(x, y);
      result.value = centre;
      if (!(centre.w * maxRadius *
                std::max({settings.channelScale.x, settings.channelScale.y, settings.channelScale.z}) >=
            1e-6))
        continue;
      glm::dvec2 texelsPerMm(1.0);
      if (settings.stretch) {
        const float* s = &settings.stretch->values[(size_t(y) * dilated.width + size_t(x)) * 4];
        if (!(s[3] > 0.0f)) continue;
        texelsPerMm = 1.0 / glm::max(glm::dvec2(s[0], s[1]), glm::dvec2(1e-3));
      }
      const glm::dvec2 rotate = settings.rotate ? rotation(x, y) : glm::dvec2(1.0, 0.0);
      const glm::dvec2 centrePosition(x + 0.5, y + 0.5);
      const glm::dvec3 radius = centre.w * maxRadius * glm::dvec3(settings.channelScale);
      glm::dvec3 sum(0.0), weightSum(0.0);
      for (const PoissonTap& tap : taps) {
        const glm::dvec2 d(tap.offset);
        const glm::dvec2 offset =
            glm::dvec2(rotate.x * d.x - rotate.y * d.y, rotate.y * d.x + rotate.x * d.y) * texelsPerMm;
        for (int c = 0; c < 3; ++c) {
          const glm::dvec2 position = centrePosition + radius[c] * offset;
          double value;
          const bool covered = coveredBilinear(texels, position, c, value);
          // A tap with no offset (the centre tap) lands exactly on the texel centre on the GPU too.
          if (offset != glm::dvec2(0.0) && nearDecisionBoundary(texels, position, c, covered))
            result.ambiguous = true;
          if (!covered) continue;
          sum[c] += double(tap.weight) * value;
          weightSum[c] += double(tap.weight);
        }
      }
      result.value = glm::dvec4(sum / weightSum, centre.w);
    }
  }
  return out;
}

}  // namespace dermis::test
