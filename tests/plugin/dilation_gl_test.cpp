// DilationPass on OpenGL (llvmpipe): jump flooding against exact nearest-chart distances, texel by texel.
#include <bit>
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "blur_reference.h"
#include "light_texture_support.h"
#include "passes/dilation_pass.h"

namespace dermis::test {
namespace {

using DilationPassGl = LightTextureGl;

bool sameBits(const float* a, const float* b) {
  return std::memcmp(a, b, 4 * sizeof(float)) == 0;
}

// Charts of every shape the rounds must handle: discs of many sizes, one-texel lines, lone texels and a chart
// on the texture's edge, with random rgba (alpha in (0, 1]) so that a copied value names the texel it came
// from.
std::vector<float> syntheticCharts(uint32_t width, uint32_t height) {
  std::mt19937 random(1234);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<uint8_t> covered(size_t(width) * height, 0);
  auto mark = [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < int(width) && y < int(height)) covered[size_t(y) * width + size_t(x)] = 1;
  };
  for (int disc = 0; disc < 10; ++disc) {
    const float cx = unit(random) * float(width), cy = unit(random) * float(height);
    const float r = 2.0f + 20.0f * unit(random);
    for (int y = int(cy - r); y <= int(cy + r); ++y)
      for (int x = int(cx - r); x <= int(cx + r); ++x)
        if (std::hypot(float(x) + 0.5f - cx, float(y) + 0.5f - cy) <= r) mark(x, y);
  }
  for (int line = 0; line < 4; ++line) {
    const float x0 = unit(random) * float(width), y0 = unit(random) * float(height);
    const float angle = unit(random) * 6.2831853f;
    for (int s = 0; s < 60; ++s)
      mark(int(x0 + float(s) * std::cos(angle)), int(y0 + float(s) * std::sin(angle)));
  }
  for (int lone = 0; lone < 6; ++lone)
    mark(int(unit(random) * float(width)), int(unit(random) * float(height)));
  for (uint32_t y = 0; y < 12; ++y) mark(int(width) - 1, int(y) + 40);  // on the right edge
  std::vector<float> rgba(covered.size() * 4, 0.0f);
  for (size_t i = 0; i < covered.size(); ++i) {
    if (!covered[i]) continue;
    for (int c = 0; c < 3; ++c) rgba[i * 4 + c] = 4.0f * unit(random);
    rgba[i * 4 + 3] = std::max(unit(random), 1e-3f);
  }
  return rgba;
}

struct DilationStats {
  size_t filled = 0, filledBeyondBand = 0, fartherSeed = 0;
  double maxExcess = 0.0;  // copied texel's distance minus the exact nearest distance
};

// Checks one dilation result texel by texel against its input; failures are reported per texel (a few at
// most).
DilationStats checkDilation(const TexturePixels& input, const TexturePixels& output, uint32_t band) {
  const int width = int(input.width), height = int(input.height);
  const double fillRadius = DilationPass::fillRadius(band, input.width, input.height);
  const std::vector<double> distance = referenceChartDistance(input, fillRadius + 1.0);
  DilationStats stats;
  int failures = 0;
  auto fail = [&](int x, int y, const char* what) {
    if (++failures <= 8) ADD_FAILURE() << "texel (" << x << ", " << y << "): " << what;
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t index = size_t(y) * width + x;
      const float* in = &input.values[index * 4];
      const float* out = &output.values[index * 4];
      const double d = distance[index];
      if (in[3] > 0.0f) {
        if (!sameBits(in, out)) fail(x, y, "chart texel changed");
        continue;
      }
      if (!(out[3] > 0.0f)) {
        const float zero[4] = {0, 0, 0, 0};
        if (!sameBits(out, zero)) fail(x, y, "unfilled texel is not (0, 0, 0, 0)");
        if (d <= band) fail(x, y, "texel within the band left unfilled");
        continue;
      }
      ++stats.filled;
      if (d > fillRadius) {
        fail(x, y, "texel filled beyond the fill radius");
        continue;
      }
      if (d > band) ++stats.filledBeyondBand;
      // The chart texel it copies: the nearest one with these exact bits, at most d + 1 away. No chart texel
      // is nearer than d, so only the ring between d and d + 1 is searched, row by row.
      const int window = int(std::ceil(d + 1.0));
      double copied = std::numeric_limits<double>::infinity();
      for (int dy = -window; dy <= window; ++dy) {
        if (y + dy < 0 || y + dy >= height) continue;
        const double inner = std::sqrt(std::max(0.0, d * d - double(dy * dy)));
        const double outer = std::sqrt(std::max(0.0, (d + 1.0) * (d + 1.0) - double(dy * dy)));
        for (int dx = std::max(0, int(inner) - 1); dx <= int(outer) + 1; ++dx) {
          for (const int sign : {1, -1}) {
            const int qx = x + sign * dx;
            if ((dx == 0 && sign < 0) || qx < 0 || qx >= width) continue;
            const float* q = &input.values[(size_t(y + dy) * width + size_t(qx)) * 4];
            if (q[3] > 0.0f && sameBits(q, out))
              copied = std::min(copied, std::hypot(double(dx), double(dy)));
          }
        }
      }
      if (!(copied <= d + 1.0)) {
        fail(x, y, "filled texel copies no chart texel within its nearest distance + 1");
        continue;
      }
      if (copied > d + 1e-9) ++stats.fartherSeed;
      stats.maxExcess = std::max(stats.maxExcess, copied - d);
    }
  }
  return stats;
}

class DilationBands : public DilationPassGl, public ::testing::WithParamInterface<uint32_t> {};

TEST_P(DilationBands, SyntheticChartsFillTheBandAndKeepChartsBitForBit) {
  constexpr uint32_t kWidth = 256, kHeight = 192;  // non-square, and 192 is no power of two
  const uint32_t band = GetParam();
  const std::vector<float> charts = syntheticCharts(kWidth, kHeight);
  rhi::OwnedTexture source = createTexture(kWidth, kHeight, charts, "charts");
  rhi::OwnedTexture dilated = dilate(source.get(), kWidth, kHeight, band);
  const TexturePixels input = read(source.get(), kWidth, kHeight);
  const TexturePixels output = read(dilated.get(), kWidth, kHeight);
  const DilationStats stats = checkDilation(input, output, band);
  EXPECT_GT(stats.filled, 0u);
  RecordProperty("filled", int(stats.filled));
  RecordProperty("filled_beyond_band", int(stats.filledBeyondBand));
  RecordProperty("farther_seed_texels", int(stats.fartherSeed));
  RecordProperty("max_seed_excess_milli_texels", int(std::lround(stats.maxExcess * 1000.0)));
}

INSTANTIATE_TEST_SUITE_P(Bands, DilationBands, ::testing::Values(1u, 4u, 8u, 13u, 24u));

TEST_F(DilationPassGl, DefaultHeadLightFillsTheBand) {
  constexpr uint32_t kWidth = 256, kHeight = 192, kBand = 8;  // ceil(6-texel blur radius) + 2
  const TexturePixels light = headLightWithBlurSizes(kWidth, kHeight);
  rhi::OwnedTexture source = createTexture(kWidth, kHeight, light.values, "head");
  rhi::OwnedTexture dilated = dilate(source.get(), kWidth, kHeight, kBand);
  const TexturePixels input = read(source.get(), kWidth, kHeight);
  const DilationStats stats = checkDilation(input, read(dilated.get(), kWidth, kHeight), kBand);
  EXPECT_GT(stats.filled, 0u);
}

TEST_F(DilationPassGl, NoChartsAndAllChartAreLeftAsTheyAre) {
  constexpr uint32_t kWidth = 40, kHeight = 24;
  std::vector<float> empty(size_t(kWidth) * kHeight * 4, 0.0f), full(empty.size());
  for (size_t i = 0; i < full.size(); ++i) full[i] = float(i % 97) / 97.0f + (i % 4 == 3 ? 0.5f : 0.0f);
  for (const std::vector<float>& values : {empty, full}) {
    rhi::OwnedTexture source = createTexture(kWidth, kHeight, values, "source");
    rhi::OwnedTexture dilated = dilate(source.get(), kWidth, kHeight, 8);
    const TexturePixels input = read(source.get(), kWidth, kHeight);
    const TexturePixels output = read(dilated.get(), kWidth, kHeight);
    EXPECT_EQ(std::memcmp(input.values.data(), output.values.data(), input.values.size() * sizeof(float)), 0);
  }
}

TEST(DilationSteps, StartAtThePowerOfTwoCoveringTheBand) {
  EXPECT_EQ(DilationPass::firstStep(0, 256, 256), 0u);
  EXPECT_EQ(DilationPass::firstStep(1, 256, 256), 1u);
  EXPECT_EQ(DilationPass::firstStep(8, 256, 256), 8u);
  EXPECT_EQ(DilationPass::firstStep(9, 256, 256), 16u);
  EXPECT_EQ(DilationPass::firstStep(5000, 300, 200), 512u);  // no farther than the texture needs
}

}  // namespace
}  // namespace dermis::test
