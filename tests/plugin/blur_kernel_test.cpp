// The blur kernels' sizes derived from diffusion profiles (model/blur_kernel.h) and the CPU side of the
// stretch map (StretchPass::triangleStretch, finestMmPerTexel): no GPU.
#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "model/blur_kernel.h"
#include "model/poisson_disc.h"
#include "passes/stretch_pass.h"

namespace dermis {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BlurKernel, EveryKernelHasItsOwnName) {
  std::set<std::string> names;
  for (uint32_t k = 0; k < kBlurKernelCount; ++k) names.insert(blurKernelName(BlurKernel(k)));
  EXPECT_EQ(names.size(), size_t(kBlurKernelCount));
  EXPECT_EQ(names.count("unknown"), 0u);
  EXPECT_STREQ(blurKernelName(BlurKernel::PoissonDisc), "poisson-disc");
  EXPECT_STREQ(blurKernelName(BlurKernel(kBlurKernelCount)), "unknown");
}

TEST(BlurKernel, SettingsAreChecked) {
  RenderSettings s;
  EXPECT_TRUE(checkBlurSettings(s).ok());
  auto expectError = [](const RenderSettings& bad, MessageId id, const char* what) {
    const Status status = checkBlurSettings(bad);
    ASSERT_FALSE(status.ok()) << what;
    EXPECT_EQ(status.error().id, uint32_t(id)) << what;
  };
  RenderSettings bad = s;
  bad.blurTaps = 12;
  expectError(bad, MessageId::KernelSettings, "12 Poisson taps");
  bad = s;
  bad.blurKernel = BlurKernel(7);
  expectError(bad, MessageId::KernelSettings, "kernel out of range");
  bad = s;
  bad.blurKernel = BlurKernel::SeparableSumOfGaussians;
  for (uint32_t taps : {0u, 1u, 2u, 8u, 33u}) {
    bad.gaussianTaps = taps;
    expectError(bad, MessageId::KernelSettings, "even or out-of-range gaussianTaps");
  }
  bad.gaussianTaps = 7;
  EXPECT_TRUE(checkBlurSettings(bad).ok());
  bad.blurImplementation = RenderSettings::BlurImplementation::Fragment;
  expectError(bad, MessageId::KernelSettings, "fragment separable kernel");
  bad = s;
  bad.profile.gaussians[2].weight.x += 0.1;  // red no longer sums to 1
  expectError(bad, MessageId::ProfileInvalid, "unnormalised profile");
  bad = s;
  bad.profile = DiffusionProfile::burley({1.0, -1.0, 1.0});
  expectError(bad, MessageId::ProfileInvalid, "negative Burley distance");
}

// The disc radius makes the tap table's weighted mean distance the profile's mean scattering radius.
TEST(BlurKernel, PoissonRadiiMatchTheProfilesMeanRadius) {
  for (const DiffusionProfile& profile :
       {DiffusionProfile::sixGaussianSkin(), DiffusionProfile::burleySkin()}) {
    for (uint32_t taps : kPoissonTapCounts) {
      const glm::vec3 radius = poissonDiscRadiiMm(profile, taps);
      double weighted = 0.0, total = 0.0;
      for (const PoissonTap& tap : poissonDisc(taps)) {
        weighted += tap.weight * glm::length(glm::dvec2(tap.offset));
        total += tap.weight;
      }
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(radius[c] * weighted / total, profile.meanRadiusMm()[c], 1e-6 * profile.meanRadiusMm()[c])
            << profile.name() << " " << taps << " taps, channel " << c;
      EXPECT_GT(radius.x, radius.y);
      EXPECT_GT(radius.y, radius.z);
    }
  }
}

double sumOfWeights(const SeparableKernel& k, int c) {
  double sum = k.identityWeight[c];
  for (const GaussianStep& step : k.steps) sum += step.weight[c];
  return sum;
}

// d'Eon's fit as a chain: step k's sigma is the root of the variance difference, so the cumulative variance
// after step k is Gaussian k's; sub-texel Gaussians go to the identity weight; weights sum to 1.
TEST(BlurKernel, SumOfGaussiansChainsTheVariancesAndConservesEnergy) {
  const DiffusionProfile skin = DiffusionProfile::sixGaussianSkin();
  struct Case {
    double finest;
    size_t identityTerms;
  } cases[] = {{1e-3, 0}, {0.5, 1}, {1.0, 2}, {1000.0, 6}};
  for (const Case& test : cases) {
    auto kernel = separableKernel(skin, BlurKernel::SeparableSumOfGaussians, test.finest);
    ASSERT_TRUE(kernel.ok()) << kernel.error().describe();
    const size_t steps = 6 - test.identityTerms;
    ASSERT_EQ(kernel->steps.size(), std::max<size_t>(steps, 1)) << "finest " << test.finest;
    double cumulative = 0.0;
    for (size_t k = 0; k < steps; ++k) {
      const GaussianStep& step = kernel->steps[k];
      EXPECT_EQ(step.sigmaMm.x, step.sigmaMm.y);
      EXPECT_EQ(step.sigmaMm.x, step.sigmaMm.z);
      cumulative += double(step.sigmaMm.x) * step.sigmaMm.x;
      const GaussianTerm& term = skin.gaussians[test.identityTerms + k];
      EXPECT_NEAR(cumulative, term.varianceMm2, 1e-6 * term.varianceMm2);
      EXPECT_GE(std::sqrt(term.varianceMm2), kSubTexelSigma * test.finest);
      for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(step.weight[c], float(term.weight[c]));
    }
    for (size_t k = 0; k < test.identityTerms; ++k)
      EXPECT_LT(std::sqrt(skin.gaussians[k].varianceMm2), kSubTexelSigma * test.finest);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sumOfWeights(*kernel, c), 1.0, 1e-6) << "channel " << c;
    for (const GaussianStep& step : kernel->steps)
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(step.sigmaMm[c]) && step.sigmaMm[c] >= 0.0f);
  }
}

// One Gaussian per channel whose 2D mean radius sqrt(pi v / 2) is the profile's.
TEST(BlurKernel, SingleGaussianHasTheProfilesMeanRadius) {
  for (const DiffusionProfile& profile :
       {DiffusionProfile::sixGaussianSkin(), DiffusionProfile::burleySkin()}) {
    auto kernel = separableKernel(profile, BlurKernel::SeparableGaussian, 0.2);
    ASSERT_TRUE(kernel.ok());
    ASSERT_EQ(kernel->steps.size(), 1u);
    for (int c = 0; c < 3; ++c) {
      const double sigma = kernel->steps[0].sigmaMm[c];
      EXPECT_NEAR(std::sqrt(kPi * sigma * sigma / 2.0), profile.meanRadiusMm()[c], 1e-6);
      EXPECT_EQ(kernel->steps[0].weight[c], 1.0f);
      EXPECT_EQ(kernel->identityWeight[c], 0.0f);
    }
  }
}

TEST(BlurKernel, SeparableKernelRejectsBadInputs) {
  const DiffusionProfile skin = DiffusionProfile::sixGaussianSkin();
  for (double finest : {0.0, -1.0, std::nan(""), double(INFINITY)}) {
    auto kernel = separableKernel(skin, BlurKernel::SeparableSumOfGaussians, finest);
    ASSERT_FALSE(kernel.ok());
    EXPECT_EQ(kernel.error().id, uint32_t(MessageId::KernelSettings));
  }
  EXPECT_FALSE(separableKernel(skin, BlurKernel::PoissonDisc, 0.5).ok());
}

// Burley's profile has no Gaussians: the fit's radial energy follows the closed form within 0.015.
TEST(BlurKernel, BurleyFitFollowsTheRadialEnergy) {
  for (const DiffusionProfile& profile :
       {DiffusionProfile::burleySkin(), DiffusionProfile::burley({0.5, 0.5, 0.5}),
        DiffusionProfile::burley({4.0, 1.0, 0.25})}) {
    auto terms = fitGaussians(profile);
    ASSERT_TRUE(terms.ok()) << terms.error().describe();
    DiffusionProfile fitted;
    fitted.gaussians = *terms;
    ASSERT_TRUE(validateProfile(fitted).ok()) << validateProfile(fitted).error().describe();
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double d = profile.shapeDistanceMm[c];
      for (double r = 0.01 * d; r < 40.0 * d; r *= 1.05)
        worst = std::max(worst, std::abs(fitted.energyWithin(r)[c] - profile.energyWithin(r)[c]));
    }
    EXPECT_LT(worst, 0.015);  // measured 0.013: eight Gaussians cannot follow Burley's linear rise at r = 0
    RecordProperty("worst_energy_error_ppm", int(std::lround(worst * 1e6)));
    for (size_t k = 1; k < terms->size(); ++k)
      EXPECT_LT((*terms)[k - 1].varianceMm2, (*terms)[k].varianceMm2);
  }
}

TEST(BlurKernel, BandFollowsTheReachAndIsCapped) {
  EXPECT_EQ(blurBandTexels(5.0, 0.5), 12u);  // 10 texels + 2
  EXPECT_EQ(blurBandTexels(0.0, 0.5), 2u);
  EXPECT_EQ(blurBandTexels(1e9, 0.5), kMaxBlurBandTexels);
  EXPECT_EQ(blurBandTexels(std::nan(""), 0.5), kMaxBlurBandTexels);
  RenderSettings s;
  auto reach = kernelReachMm(s, 0.5);
  ASSERT_TRUE(reach.ok());
  EXPECT_FLOAT_EQ(float(*reach), poissonDiscRadiiMm(s.profile, s.blurTaps).x);  // red is widest
}

// A right triangle whose uv edges are axis-aligned: mm per texel is its world edge over its texel extent.
TEST(StretchCpu, TriangleStretchIsWorldLengthPerTexel) {
  const glm::dvec3 p[3] = {{0, 0, 0}, {0.2, 0, 0}, {0, 0, 0.05}};  // metres
  const glm::dvec2 uv[3] = {{0.1, 0.1}, {0.5, 0.1}, {0.1, 0.2}};
  const glm::dvec2 s = StretchPass::triangleStretch(p, uv, 1000.0, 256, 512);
  EXPECT_NEAR(s.x, 200.0 / (0.4 * 256), 1e-9);  // 200 mm over 0.4 u = 102.4 texels
  EXPECT_NEAR(s.y, 50.0 / (0.1 * 512), 1e-9);   // 50 mm over 0.1 v = 51.2 texels
  const glm::dvec2 degenerate[3] = {{0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}};
  EXPECT_EQ(StretchPass::triangleStretch(p, degenerate, 1000.0, 256, 256), glm::dvec2(0.0));
}

TEST(StretchCpu, FinestTexelIgnoresSlivers) {
  RenderMesh mesh;
  // A unit square in uv over a 0.1 m square, and one sliver (1e-6 of the uv area) much denser.
  mesh.positions = {{0, 0, 0}, {0.1f, 0, 0},  {0.1f, 0.1f, 0}, {0, 0.1f, 0},
                    {0, 0, 0}, {1e-6f, 0, 0}, {0, 1e-6f, 0}};
  mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1e-3f, 0}, {0, 1e-3f}};
  mesh.indices = {0, 1, 2, 0, 2, 3, 4, 5, 6};
  EXPECT_NEAR(StretchPass::finestMmPerTexel(mesh, 1000.0, 100, 100), 1.0, 1e-5);  // 100 mm / 100 texels
  RenderMesh empty;
  EXPECT_EQ(StretchPass::finestMmPerTexel(empty, 1000.0, 100, 100), 0.0);
}

}  // namespace
}  // namespace dermis
