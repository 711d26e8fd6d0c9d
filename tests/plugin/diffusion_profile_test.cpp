// Diffusion profiles against numerical integration of their own definitions: the closed forms the reference
// and the GPU kernels rely on.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "dermis/diffusion_profile.h"

namespace dermis {
namespace {

constexpr double kPi = std::numbers::pi;

// 2 pi ∫0^r R(s) s ds (times s^power extra) by composite Simpson on the radial density, which is smooth for
// both profiles (Burley's 1/r cancels against the area element).
glm::dvec3 integrateRadially(const DiffusionProfile& p, double r, int power = 0) {
  const int n = 200000;
  const double h = r / n;
  glm::dvec3 sum(0.0);
  for (int i = 0; i <= n; ++i) {
    const double s = i * h;
    glm::dvec3 density;
    if (p.kind == ProfileKind::BurleyNormalized) {
      for (int c = 0; c < 3; ++c) {
        const double d = p.shapeDistanceMm[c];
        density[c] = (std::exp(-s / d) + std::exp(-s / (3 * d))) / (4 * d);
      }
    } else {
      density = 2 * kPi * s * p.evaluate(s);
    }
    density *= std::pow(s, power);
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * density;
  }
  return sum * (h / 3);
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tolerance) << "channel " << c;
}

TEST(DiffusionProfile, SixGaussianWeightsSumToOnePerChannel) {
  EXPECT_TRUE(validateProfile(DiffusionProfile::sixGaussianSkin()).ok());
  expectNear(DiffusionProfile::sixGaussianSkin().energyWithin(1e6), glm::dvec3(1.0), 1e-12);
}

TEST(DiffusionProfile, ClosedFormEnergyMatchesNumericalIntegral) {
  for (const DiffusionProfile& p : {DiffusionProfile::sixGaussianSkin(), DiffusionProfile::burleySkin()}) {
    SCOPED_TRACE(p.name());
    for (double r : {0.01, 0.1, 0.5, 2.0, 10.0, 40.0}) {
      SCOPED_TRACE(r);
      expectNear(p.energyWithin(r), integrateRadially(p, r), 1e-9);
    }
  }
}

TEST(DiffusionProfile, NormalisedOverThePlane) {
  // 60 mm holds all but e^{-60 / (3 * 0.45)} ≈ 5e-20 of Burley's red; the widest Gaussian (7.41 mm²) is gone
  // by 30 mm.
  for (const DiffusionProfile& p : {DiffusionProfile::sixGaussianSkin(), DiffusionProfile::burleySkin()})
    expectNear(integrateRadially(p, 60.0), glm::dvec3(1.0), 1e-9);
}

TEST(DiffusionProfile, MeanRadiusMatchesNumericalMoment) {
  for (const DiffusionProfile& p : {DiffusionProfile::sixGaussianSkin(), DiffusionProfile::burleySkin()})
    expectNear(p.meanRadiusMm(), integrateRadially(p, 80.0, 1), 1e-8);
}

TEST(DiffusionProfile, BurleySkinSharesTheGaussianFitsMeanRadius) {
  expectNear(DiffusionProfile::burleySkin().meanRadiusMm(),
             DiffusionProfile::sixGaussianSkin().meanRadiusMm(), 1e-12);
  // Red travels furthest, blue least: the ordering every blur kernel keeps.
  const glm::dvec3 mean = DiffusionProfile::sixGaussianSkin().meanRadiusMm();
  EXPECT_GT(mean.x, mean.y);
  EXPECT_GT(mean.y, mean.z);
}

TEST(DiffusionProfile, RadiusHoldingInvertsEnergyWithin) {
  for (const DiffusionProfile& p : {DiffusionProfile::sixGaussianSkin(), DiffusionProfile::burleySkin()})
    for (double fraction : {0.5, 0.9, 0.999}) {
      const glm::dvec3 r = p.radiusHolding(fraction);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.energyWithin(r[c])[c], fraction, 1e-12);
    }
}

TEST(DiffusionProfile, SmallRadiiStayAccurate) {
  // expm1 keeps the smallest Gaussian's energy exact where 1 - exp would cancel: at r = 1e-6 mm the red
  // energy is sum w_i r² / 2v_i.
  const DiffusionProfile p = DiffusionProfile::sixGaussianSkin();
  const double r = 1e-6;
  double expected = 0;
  for (const GaussianTerm& g : p.gaussians) expected += g.weight.x * r * r / (2 * g.varianceMm2);
  EXPECT_NEAR(p.energyWithin(r).x / expected, 1.0, 1e-9);
}

TEST(DiffusionProfile, ValidationNamesTheProblem) {
  DiffusionProfile p = DiffusionProfile::sixGaussianSkin();
  p.gaussians[2].weight.x += 0.1;
  Status s = validateProfile(p);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().id, static_cast<uint32_t>(MessageId::ProfileInvalid));
  EXPECT_NE(s.error().message.find("channel 0"), std::string::npos) << s.error().message;

  p = DiffusionProfile::sixGaussianSkin();
  p.gaussians[0].varianceMm2 = std::nan("");
  EXPECT_FALSE(validateProfile(p).ok());
  EXPECT_FALSE(validateProfile(DiffusionProfile::burley({1.0, 0.0, 1.0})).ok());
  EXPECT_FALSE(validateProfile(DiffusionProfile::burley({1.0, 1.0, -1.0})).ok());
  EXPECT_TRUE(validateProfile(DiffusionProfile::burleySkin()).ok());
}

}  // namespace
}  // namespace dermis
