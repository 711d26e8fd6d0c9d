// The CPU reference's quadrature: a plane under constant irradiance returns irradiance x the profile's
// energy within the cut-off, a point-like spot gives the profile back, and the samples partition the area.
#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

#include "dermis/reference/surface_convolution.h"
#include "dermis/reference/surface_samples.h"
#include "plane_mesh.h"

namespace dermis::reference {
namespace {

SurfaceSamples planeSamples(double sizeMm, uint32_t cells, double spacingMm) {
  auto samples = sampleSurface(test::makePlane(float(sizeMm), cells), glm::dmat4(1.0), 1.0, spacingMm);
  EXPECT_TRUE(samples.ok()) << samples.error().describe();
  return samples.ok() ? std::move(samples.value()) : SurfaceSamples{};
}

TEST(SurfaceSamples, PartitionTheAreaExactly) {
  const SurfaceSamples samples = planeSamples(10.0, 7, 0.3);
  const double area = std::accumulate(samples.areasMm2.begin(), samples.areasMm2.end(), 0.0);
  EXPECT_NEAR(area, 100.0, 1e-9);
  for (const glm::dvec3& p : samples.positionsMm) {
    ASSERT_LT(std::abs(p.x), 5.0);
    ASSERT_LT(std::abs(p.y), 5.0);
    ASSERT_EQ(p.z, 0.0);
  }
}

TEST(SurfaceSamples, RejectsBadScaleAndSpacing) {
  const RenderMesh plane = test::makePlane(1.0f, 2);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    auto a = sampleSurface(plane, glm::dmat4(1.0), bad, 0.1);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().id, uint32_t(reference::MessageId::ReferenceSettings));
    auto b = sampleSurface(plane, glm::dmat4(1.0), 1.0, bad);
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error().id, uint32_t(reference::MessageId::ReferenceSettings));
  }
  auto tooDense = sampleSurface(plane, glm::dmat4(1.0), 1000.0, 1e-3);
  ASSERT_FALSE(tooDense.ok());
  EXPECT_EQ(tooDense.error().id, uint32_t(reference::MessageId::ReferenceSettings));
}

// Constant irradiance E on a plane far larger than the cut-off: M = E x the energy within the cut-off, at
// points anywhere inside a lattice cell (not just on samples).
void expectPlaneResponse(const DiffusionProfile& profile, double spacingMm, double tolerance) {
  const double cutoffFraction = 0.9999;
  const glm::dvec3 radius = profile.radiusHolding(cutoffFraction);
  const double cutoff = std::max({radius.x, radius.y, radius.z});
  const double size = 2.0 * cutoff + 2.0;
  const uint32_t cells = uint32_t(std::ceil(size / 0.5));
  const SurfaceSamples samples = planeSamples(size, cells, spacingMm);
  const glm::dvec3 irradiance(2.0, 1.5, 0.5);
  const std::vector<glm::dvec3> e(samples.size(), irradiance);
  auto convolution = SurfaceConvolution::create(profile, samples, e, spacingMm, cutoffFraction);
  ASSERT_TRUE(convolution.ok()) << convolution.error().describe();
  const glm::dvec3 expected = irradiance * profile.energyWithin(cutoff);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(convolution->planeResponse()[c], profile.energyWithin(cutoff)[c], 1e-12);
  for (const glm::dvec3 x : {glm::dvec3(0.0), glm::dvec3(0.0123, -0.031, 0.0), glm::dvec3(-0.5, 0.77, 0.0),
                             glm::dvec3(0.9, 0.2, 0.0)}) {
    const glm::dvec3 m = convolution->exitance(x, irradiance);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(m[c], expected[c], tolerance * irradiance[c])
          << profile.name() << " channel " << c << " at (" << x.x << ", " << x.y << ")";
  }
}

TEST(SurfaceConvolution, ConstantIrradianceOnAPlaneSixGaussian) {
  // 0.08 mm spacing: the narrowest Gaussian (sigma 0.08 mm) goes through the local rule, the others summed
  // over a lattice of 0.057 mm legs.
  expectPlaneResponse(DiffusionProfile::sixGaussianSkin(), 0.08, 1e-6);
}

TEST(SurfaceConvolution, ConstantIrradianceOnAPlaneBurley) {
  // Burley's 1/r singularity is integrated in closed form around x; the summed far part R (1 - w) still has
  // a cone at x and, for blue (d = 0.067 mm), an exponential barely resolved by 0.057 mm legs: 1e-4 measured,
  // 3e-4 allowed. The six-Gaussian profile meets 1e-6.
  expectPlaneResponse(DiffusionProfile::burleySkin(), 0.08, 3e-4);
}

// Irradiance 1 + A cos(k x) on a plane: each Gaussian term of variance v passes the cosine scaled by
// exp(-k^2 v / 2), Burley's profile by its Hankel transform (1/4) (1 / sqrt(1 + k^2 d^2) + 3 / sqrt(1 +
// 9 k^2 d^2)). Catches an unresolved part applied as its weight times E(x) alone, which passes the cosine
// unattenuated (the reference under-blurred so before; measured differences in each test's comment).
glm::dvec3 cosineGain(const DiffusionProfile& profile, double k) {
  glm::dvec3 gain(0.0);
  if (profile.kind == ProfileKind::BurleyNormalized) {
    for (int c = 0; c < 3; ++c) {
      const double kd = k * profile.shapeDistanceMm[c];
      gain[c] = 0.25 * (1.0 / std::sqrt(1.0 + kd * kd) + 3.0 / std::sqrt(1.0 + 9.0 * kd * kd));
    }
    return gain;
  }
  for (const GaussianTerm& g : profile.gaussians) gain += g.weight * std::exp(-k * k * g.varianceMm2 / 2.0);
  return gain;
}

void expectCosineResponse(const DiffusionProfile& profile, double spacingMm, double wavelengthMm,
                          double tolerance) {
  const double cutoffFraction = 0.9999, amplitude = 0.5, k = 2.0 * std::numbers::pi / wavelengthMm;
  const glm::dvec3 radius = profile.radiusHolding(cutoffFraction);
  const double cutoff = std::max({radius.x, radius.y, radius.z});
  const double size = 2.0 * (cutoff + wavelengthMm) + 1.0;  // every test point's cut-off disc on the plane
  const SurfaceSamples samples = planeSamples(size, uint32_t(std::ceil(size / 0.5)), spacingMm);
  std::vector<glm::dvec3> e(samples.size());
  for (size_t i = 0; i < samples.size(); ++i)
    e[i] = glm::dvec3(1.0 + amplitude * std::cos(k * samples.positionsMm[i].x));
  auto convolution = SurfaceConvolution::create(profile, samples, e, spacingMm, cutoffFraction);
  ASSERT_TRUE(convolution.ok()) << convolution.error().describe();
  const glm::dvec3 gain = cosineGain(profile, k);
  for (const double x : {0.0, 0.37, 0.25 * wavelengthMm, 0.5 * wavelengthMm + 0.11}) {
    const glm::dvec3 m =
        convolution->exitance(glm::dvec3(x, 0.0, 0.0), glm::dvec3(1.0 + amplitude * std::cos(k * x)));
    const glm::dvec3 expected = convolution->planeResponse() + amplitude * std::cos(k * x) * gain;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(m[c], expected[c], tolerance)
          << profile.name() << " channel " << c << " at x " << x << " spacing " << spacingMm;
  }
}

TEST(SurfaceConvolution, CosineIrradianceOnAPlaneSixGaussian) {
  // 0.5 mm spacing sums only the two widest terms (sigma 1.41, 2.72 mm), 1 mm (the sweep's) only the widest:
  // the rest goes through the local rule. Its fourth-order error, (1 / 2) sum w (k^2 v / 2)^2 less the
  // moment term's, is 5e-4 at 0.5 mm and a 10 mm wavelength, 1e-3 at 1 mm and 20 mm (red); W E(x) alone
  // would be off by 0.0087 and 0.019.
  expectCosineResponse(DiffusionProfile::sixGaussianSkin(), 0.5, 10.0, 1.5e-3);
  expectCosineResponse(DiffusionProfile::sixGaussianSkin(), 1.0, 20.0, 1.5e-3);
}

TEST(SurfaceConvolution, CosineIrradianceOnAPlaneBurley) {
  // The near part (tau = 2 x spacing) applied as its energy times E(x) alone: off by up to 0.009 at 0.08 mm
  // spacing and a 2 mm wavelength.
  expectCosineResponse(DiffusionProfile::burleySkin(), 0.08, 2.0, 1.5e-3);
  expectCosineResponse(DiffusionProfile::burleySkin(), 0.25, 10.0, 1.5e-3);
}

// A spot of irradiance 1 over a disc of radius s = 0.02 mm: at distance r >> s, M(r) = P R(r) with P the
// spot's power (the sum of its samples' areas), to the spot's finite size: about s^2 / 8 * laplacian(R) / R,
// under 0.5 % for r >= 0.5 mm here (the tolerance is 1 %).
void expectSpotGivesTheProfile(const DiffusionProfile& profile) {
  const double spacing = 0.005;  // every Gaussian term resolved (sigma >= 2 x spacing)
  const SurfaceSamples samples = planeSamples(0.08, 8, spacing);
  std::vector<glm::dvec3> e(samples.size(), glm::dvec3(0.0));
  double power = 0.0;
  for (size_t i = 0; i < samples.size(); ++i)
    if (glm::length(samples.positionsMm[i]) < 0.02) {
      e[i] = glm::dvec3(1.0);
      power += samples.areasMm2[i];
    }
  ASSERT_NEAR(power, 1.2566e-3, 1e-4);  // pi s^2
  auto convolution = SurfaceConvolution::create(profile, samples, e, spacing, 0.9999);
  ASSERT_TRUE(convolution.ok()) << convolution.error().describe();
  for (double r : {0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0}) {
    const glm::dvec3 x(r * 0.6, r * 0.8, 0.0);
    const glm::dvec3 m = convolution->exitance(x, glm::dvec3(0.0));
    const glm::dvec3 expected = power * profile.evaluate(r);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(m[c], expected[c], 0.01 * expected[c] + 1e-12)
          << profile.name() << " r " << r << " channel " << c;
  }
}

TEST(SurfaceConvolution, PointLikeSpotGivesTheProfileSixGaussian) {
  expectSpotGivesTheProfile(DiffusionProfile::sixGaussianSkin());
}

TEST(SurfaceConvolution, PointLikeSpotGivesTheProfileBurley) {
  expectSpotGivesTheProfile(DiffusionProfile::burleySkin());
}

TEST(SurfaceConvolution, RejectsBadInputs) {
  const SurfaceSamples samples = planeSamples(1.0, 2, 0.2);
  const std::vector<glm::dvec3> e(samples.size(), glm::dvec3(1.0));
  auto badFraction = SurfaceConvolution::create(DiffusionProfile::sixGaussianSkin(), samples, e, 0.2, 1.0);
  ASSERT_FALSE(badFraction.ok());
  EXPECT_EQ(badFraction.error().id, uint32_t(reference::MessageId::ReferenceSettings));
  auto badCount = SurfaceConvolution::create(DiffusionProfile::sixGaussianSkin(), samples,
                                             std::span(e).first(e.size() - 1), 0.2);
  ASSERT_FALSE(badCount.ok());
  EXPECT_EQ(badCount.error().id, uint32_t(reference::MessageId::ReferenceSettings));
  DiffusionProfile broken = DiffusionProfile::sixGaussianSkin();
  broken.gaussians[0].weight.x += 0.1;
  auto badProfile = SurfaceConvolution::create(broken, samples, e, 0.2);
  ASSERT_FALSE(badProfile.ok());
  EXPECT_EQ(badProfile.error().id, uint32_t(dermis::MessageId::ProfileInvalid));
}

}  // namespace
}  // namespace dermis::reference
