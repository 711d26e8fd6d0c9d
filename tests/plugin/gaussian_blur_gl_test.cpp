// GaussianBlurPass (the separable kernels) on OpenGL (llvmpipe) against its double-precision CPU reference
// texel by texel, and the kernels' defining properties: energy conservation, a point spot giving the kernel's
// variance back, and d'Eon's six-Gaussian fit (variances spanning 1158x) staying finite with a sub-texel
// Gaussian.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "gaussian_blur_reference.h"
#include "light_texture_support.h"
#include "passes/gaussian_blur_pass.h"

namespace dermis::test {
namespace {

// The intermediates are RGBA32F, so GPU against reference is the final half-float store (2^-10 relative;
// llvmpipe rounds towards zero) over float arithmetic through up to a dozen passes (below 1e-4 relative),
// with a floor for values near zero.
constexpr double kRelativeTolerance = 1.0 / 1024.0 + 1e-4;
constexpr double kAbsoluteTolerance = 1e-5;

struct GaussianBlurGl : LightTextureGl {
  // The pass from `source` with `stretch` into a new poisoned texture.
  TexturePixels run(rhi::TextureHandle source, rhi::TextureHandle stretch, uint32_t width, uint32_t height,
                    const SeparableKernel& kernel, uint32_t taps) {
    rhi::OwnedTexture target = createTexture(width, height, {}, "blurred");
    auto pass = GaussianBlurPass::create(device(), *shaders);
    EXPECT_TRUE(pass.ok()) << pass.error().describe();
    auto scratch = GaussianBlurPass::createScratch(device(), width, height, "test");
    EXPECT_TRUE(scratch.ok()) << scratch.error().describe();
    if (!pass.ok() || !scratch.ok()) return {};
    auto list = device().createCommandList();
    EXPECT_TRUE(list.ok());
    GaussianBlurPass::Inputs inputs;
    inputs.source = source;
    inputs.stretch = stretch;
    inputs.target = target.get();
    inputs.scratch = scratch.value().textures();
    inputs.width = width;
    inputs.height = height;
    inputs.taps = taps;
    inputs.kernel = &kernel;
    pass->record(*list.value(), inputs);
    auto submitted = device().submit(*list.value());
    EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
    return read(target.get(), width, height);
  }
};

struct Comparison {
  size_t compared = 0, ambiguous = 0, mismatches = 0, poisoned = 0, alphaChanged = 0, nonFinite = 0;
  double maxRelativeError = 0.0;
};

Comparison compare(const TexturePixels& input, const TexturePixels& gpu,
                   const std::vector<ReferenceSeparableTexel>& reference) {
  Comparison result;
  for (size_t i = 0; i < reference.size(); ++i) {
    const float* texel = &gpu.values[i * 4];
    if (texel[3] != input.values[i * 4 + 3]) ++result.alphaChanged;
    for (int c = 0; c < 4; ++c) {
      if (texel[c] == kPoison) ++result.poisoned;
      if (!std::isfinite(texel[c])) ++result.nonFinite;
    }
    if (reference[i].ambiguous) {
      ++result.ambiguous;
      continue;
    }
    ++result.compared;
    for (int c = 0; c < 3; ++c) {
      const double expected = reference[i].value[c];
      const double error = std::abs(double(texel[c]) - expected);
      if (!(error <= kRelativeTolerance * std::abs(expected) + kAbsoluteTolerance)) ++result.mismatches;
      if (std::abs(expected) > 1e-3)
        result.maxRelativeError =
            std::max(result.maxRelativeError, std::isfinite(error) ? error / std::abs(expected) : 1e30);
    }
  }
  return result;
}

std::vector<float> randomLight(uint32_t width, uint32_t height, uint32_t seed, bool blurSizes) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> rgba(size_t(width) * height * 4);
  for (size_t i = 0; i < rgba.size(); ++i)
    rgba[i] = (i % 4 == 3) ? (blurSizes ? 0.5f + unit(random) : 1.0f) : unit(random);
  return rgba;
}

SeparableKernel kernelFor(const DiffusionProfile& profile, BlurKernel kind, double finest) {
  auto kernel = separableKernel(profile, kind, finest);
  EXPECT_TRUE(kernel.ok()) << kernel.error().describe();
  return kernel.ok() ? *kernel : SeparableKernel{};
}

class SeparableKernels : public GaussianBlurGl,
                         public ::testing::WithParamInterface<std::tuple<BlurKernel, uint32_t>> {};

TEST_P(SeparableKernels, MatchesTheCpuReferenceOnAVaryingStretch) {
  const auto [kind, taps] = GetParam();
  constexpr uint32_t kWidth = 96, kHeight = 80;
  rhi::OwnedTexture source = createTexture(kWidth, kHeight, randomLight(kWidth, kHeight, 3, true), "random");
  rhi::OwnedTexture stretch = createTexture(kWidth, kHeight, varyingStretch(kWidth, kHeight), "stretch");
  const TexturePixels input = read(source.get(), kWidth, kHeight);
  const TexturePixels stretchPixels = read(stretch.get(), kWidth, kHeight);
  const SeparableKernel kernel = kernelFor(DiffusionProfile::sixGaussianSkin(), kind, 0.15);
  const TexturePixels out = run(source.get(), stretch.get(), kWidth, kHeight, kernel, taps);
  const Comparison result = compare(input, out, referenceSeparableBlur(input, stretchPixels, kernel, taps));
  EXPECT_EQ(result.mismatches, 0u) << "max relative error " << result.maxRelativeError;
  EXPECT_EQ(result.poisoned, 0u);
  EXPECT_EQ(result.nonFinite, 0u);
  EXPECT_EQ(result.alphaChanged, 0u);
  // Blur sizes and stretch vary smoothly, so some texels' sigma sits at the sub-texel threshold, and the
  // later steps spread that doubt over their footprint.
  EXPECT_LT(result.ambiguous, result.compared / 50);
  RecordProperty("max_relative_error_ppm", int(std::lround(result.maxRelativeError * 1e6)));
  RecordProperty("ambiguous_texels", int(result.ambiguous));
}

// The default head's light (charts, uncovered texels, blur sizes), dilated, on a constant stretch.
TEST_P(SeparableKernels, MatchesTheCpuReferenceOnTheHead) {
  const auto [kind, taps] = GetParam();
  constexpr uint32_t kWidth = 256, kHeight = 192, kBand = 10;
  const TexturePixels light = headLightWithBlurSizes(kWidth, kHeight);
  rhi::OwnedTexture raw = createTexture(kWidth, kHeight, light.values, "head");
  rhi::OwnedTexture dilated = dilate(raw.get(), kWidth, kHeight, kBand);
  rhi::OwnedTexture stretch = constantStretch(kWidth, kHeight, 0.4f);
  const TexturePixels input = read(dilated.get(), kWidth, kHeight);
  const TexturePixels stretchPixels = read(stretch.get(), kWidth, kHeight);
  const SeparableKernel kernel = kernelFor(DiffusionProfile::sixGaussianSkin(), kind, 0.4);
  const TexturePixels out = run(dilated.get(), stretch.get(), kWidth, kHeight, kernel, taps);
  const Comparison result = compare(input, out, referenceSeparableBlur(input, stretchPixels, kernel, taps));
  EXPECT_EQ(result.mismatches, 0u) << "max relative error " << result.maxRelativeError;
  EXPECT_EQ(result.poisoned, 0u);
  EXPECT_EQ(result.nonFinite, 0u);
  EXPECT_EQ(result.alphaChanged, 0u);
  EXPECT_LT(result.ambiguous, result.compared / 1000 + 1);
  RecordProperty("ambiguous_texels", int(result.ambiguous));
}

INSTANTIATE_TEST_SUITE_P(Kernels, SeparableKernels,
                         ::testing::Values(std::tuple(BlurKernel::SeparableSumOfGaussians, 7u),
                                           std::tuple(BlurKernel::SeparableSumOfGaussians, 3u),
                                           std::tuple(BlurKernel::SeparableGaussian, 7u),
                                           std::tuple(BlurKernel::SeparableGaussian, 15u)),
                         [](const auto& param) {
                           std::string name = blurKernelName(std::get<0>(param.param));
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name + "_" + std::to_string(std::get<1>(param.param)) + "taps";
                         });

// The shared-memory tile (gaussian_blur.glsl: rows of 64 texels plus a 64-texel margin either side, 2 rows a
// work group) at texture and tile borders: the head's dilated light (chart borders and uncovered texels cut
// by tile borders) at a size that is no multiple of the tile in either direction, on constant stretches at
// which the sum of Gaussians' widest step (3 x 2.33 mm at blur size 1; the head's blur sizes are 0.3-1)
// reaches inside the margin (0.4 mm: up to 17 texels), across it (0.08 mm: 26-87 texels) and far past it
// (0.02 mm: 105-350 texels). Every texel against the CPU reference.
class GaussianTileBorders : public GaussianBlurGl, public ::testing::WithParamInterface<float> {};

TEST_P(GaussianTileBorders, MatchesTheCpuReferenceEverywhere) {
  const float mmPerTexel = GetParam();
  constexpr uint32_t kWidth = 203, kHeight = 135, kBand = 10;
  rhi::OwnedTexture raw =
      createTexture(kWidth, kHeight, headLightWithBlurSizes(kWidth, kHeight).values, "head");
  rhi::OwnedTexture source = dilate(raw.get(), kWidth, kHeight, kBand);
  rhi::OwnedTexture stretch = constantStretch(kWidth, kHeight, mmPerTexel);
  const TexturePixels input = read(source.get(), kWidth, kHeight);
  const TexturePixels stretchPixels = read(stretch.get(), kWidth, kHeight);
  for (BlurKernel kind : {BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian}) {
    SCOPED_TRACE(blurKernelName(kind));
    const SeparableKernel kernel = kernelFor(DiffusionProfile::sixGaussianSkin(), kind, mmPerTexel);
    const TexturePixels out = run(source.get(), stretch.get(), kWidth, kHeight, kernel, 7);
    const Comparison result = compare(input, out, referenceSeparableBlur(input, stretchPixels, kernel, 7));
    EXPECT_EQ(result.mismatches, 0u) << "max relative error " << result.maxRelativeError;
    EXPECT_EQ(result.poisoned, 0u);
    EXPECT_EQ(result.nonFinite, 0u);
    EXPECT_EQ(result.alphaChanged, 0u);
    EXPECT_LT(result.ambiguous, result.compared / 1000 + 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Reaches, GaussianTileBorders, ::testing::Values(0.4f, 0.08f, 0.02f),
                         [](const auto& param) {
                           return "mm_per_texel_" + std::to_string(int(std::lround(param.param * 100)));
                         });

// Sum out over sum in on the interior (farther than the kernel's reach from the edges), constant stretch at
// which d'Eon's narrowest Gaussian (sigma 0.08 mm) is sub-texel and becomes the identity: energy is kept.
TEST_F(GaussianBlurGl, SixGaussianFitConservesEnergyWithASubTexelGaussian) {
  constexpr uint32_t kSize = 256;
  constexpr float kMmPerTexel = 0.4f;
  rhi::OwnedTexture source = createTexture(kSize, kSize, randomLight(kSize, kSize, 5, false), "random");
  rhi::OwnedTexture stretch = constantStretch(kSize, kSize, kMmPerTexel);
  const TexturePixels input = read(source.get(), kSize, kSize);
  for (BlurKernel kind : {BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian}) {
    const SeparableKernel kernel = kernelFor(DiffusionProfile::sixGaussianSkin(), kind, kMmPerTexel);
    if (kind == BlurKernel::SeparableSumOfGaussians) {
      EXPECT_EQ(kernel.steps.size(), 5u);  // sigma 0.08 mm < 0.25 x 0.4 mm
      EXPECT_FLOAT_EQ(kernel.identityWeight.x, 0.233f);
    }
    const TexturePixels out = run(source.get(), stretch.get(), kSize, kSize, kernel, 7);
    const uint32_t margin =
        uint32_t(
            std::ceil(std::max({kernel.supportMm.x, kernel.supportMm.y, kernel.supportMm.z}) / kMmPerTexel)) +
        1;
    ASSERT_LT(2 * margin, kSize);
    double in[3] = {}, blurred[3] = {};
    size_t nonFinite = 0;
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        for (int c = 0; c < 4; ++c)
          if (!std::isfinite(out.values[(size_t(y) * kSize + x) * 4 + size_t(c)])) ++nonFinite;
        if (x < margin || y < margin || x >= kSize - margin || y >= kSize - margin) continue;
        for (int c = 0; c < 3; ++c) {
          in[c] += input.values[(size_t(y) * kSize + x) * 4 + size_t(c)];
          blurred[c] += out.values[(size_t(y) * kSize + x) * 4 + size_t(c)];
        }
      }
    }
    EXPECT_EQ(nonFinite, 0u);
    // The interior loses what its rim spreads out and gains what the margin spreads in: equal in
    // expectation for random input, within 0.5 % for this one.
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(blurred[c] / in[c], 1.0, 0.005) << blurKernelName(kind) << " channel " << c;
      RecordProperty(std::string(blurKernelName(kind)) + "_sum_ratio_ppm_" + std::to_string(c),
                     int(std::lround((blurred[c] / in[c] - 1.0) * 1e6)));
    }
  }
}

// A one-texel spot gives the profile back: the response's second moment (mm²) is 2 x the kernel's variance
// per axis, summed over the steps' cumulative variances with their weights, within the quadrature and
// bilinear error, and its sum is the spot's. At 3 taps too (Gauss-Hermite): taps at 0 and +-3 sigma would
// give 0.19 x the variance.
TEST_F(GaussianBlurGl, PointSpotGivesTheKernelsVarianceBack) {
  constexpr uint32_t kSize = 257, kCentre = 128;  // red's widest reach, 3 x 2.72 mm, is 82 texels
  constexpr float kMmPerTexel = 0.1f;
  std::vector<float> rgba(size_t(kSize) * kSize * 4, 0.0f);
  for (size_t i = 0; i < rgba.size() / 4; ++i) rgba[i * 4 + 3] = 1.0f;
  for (int c = 0; c < 3; ++c) rgba[(size_t(kCentre) * kSize + kCentre) * 4 + size_t(c)] = 1.0f;
  rhi::OwnedTexture source = createTexture(kSize, kSize, rgba, "spot");
  rhi::OwnedTexture stretch = constantStretch(kSize, kSize, kMmPerTexel);
  for (uint32_t taps : {3u, 9u})
    for (BlurKernel kind : {BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian}) {
      const DiffusionProfile profile = DiffusionProfile::sixGaussianSkin();
      const SeparableKernel kernel = kernelFor(profile, kind, kMmPerTexel);
      const TexturePixels out = run(source.get(), stretch.get(), kSize, kSize, kernel, taps);
      for (int c = 0; c < 3; ++c) {
        SCOPED_TRACE(std::to_string(taps) + " taps");
        double expected = 0.0, cumulative = 0.0;
        for (const GaussianStep& step : kernel.steps) {
          cumulative += double(step.sigmaMm[c]) * step.sigmaMm[c];
          expected += step.weight[c] * 2.0 * cumulative;
        }
        double total = 0.0, moment = 0.0;
        for (uint32_t y = 0; y < kSize; ++y) {
          for (uint32_t x = 0; x < kSize; ++x) {
            const double value = out.values[(size_t(y) * kSize + x) * 4 + size_t(c)];
            const double dx = (double(x) - kCentre) * kMmPerTexel, dy = (double(y) - kCentre) * kMmPerTexel;
            total += value;
            moment += value * (dx * dx + dy * dy);
          }
        }
        EXPECT_NEAR(total, 1.0, 0.01) << blurKernelName(kind) << " channel " << c;
        // 3 % for the quadrature (9 taps over +-3 sigma; 3 Gauss-Hermite nodes are exact in variance), plus
        // half a texel² for the bilinear taps' own spread
        // (t (1 - t) texel² per tap, which matters for blue, whose narrow Gaussians are a texel or two wide).
        EXPECT_NEAR(moment / total, expected, 0.03 * expected + 0.5 * kMmPerTexel * kMmPerTexel)
            << blurKernelName(kind) << " channel " << c;
        RecordProperty(std::string(blurKernelName(kind)) + "_" + std::to_string(taps) +
                           "taps_moment_ratio_ppm_" + std::to_string(c),
                       int(std::lround((moment / total / expected - 1.0) * 1e6)));
      }
    }
}

}  // namespace
}  // namespace dermis::test
