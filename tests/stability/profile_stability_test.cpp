// Diffusion-profile math at the extremes (CPU): finite and non-negative everywhere including r = 0, 1e-12 and
// 1e6 mm, energy in [0, 1] and monotonic in the radius, 1 at infinity, and texel-integrated kernels that keep
// energy 1 at every texel size from 1e-3 to 10 mm. The stiff case is the six-Gaussian fit, whose variances
// span 1158x: point-sampling it on a texel grid coarser than its narrowest sigma overshoots by orders of
// magnitude, so a kernel must integrate each texel's ring (energyWithin differences), which is what is held
// to kKernelEnergyTolerance here.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "profile_cases.h"

namespace dermis::stability {
namespace {

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(ProfileStability, EveryProfileIsValid) {
  for (const ProfileCase& c : stabilityProfiles()) EXPECT_TRUE(validateProfile(c.profile).ok()) << c.name;
}

TEST(ProfileStability, FiniteAndNonNegativeAtEveryRadiusButBurleysCentre) {
  for (const ProfileCase& c : stabilityProfiles()) {
    SCOPED_TRACE(c.name);
    for (double r : kStabilityRadiiMm) {
      SCOPED_TRACE(r);
      const glm::dvec3 value = c.profile.evaluate(r);
      if (r == 0.0 && c.profile.kind == ProfileKind::BurleyNormalized) {
        // Documented: Burley's R(r) ~ 1 / r is infinite at the centre (integrable; use energyWithin there).
        EXPECT_TRUE(std::isinf(value.x) && value.x > 0.0);
        continue;
      }
      EXPECT_TRUE(finite(value)) << value.x << " " << value.y << " " << value.z;
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(value, glm::dvec3(0.0))));
      const glm::dvec3 energy = c.profile.energyWithin(r);
      EXPECT_TRUE(finite(energy));
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(energy, glm::dvec3(0.0))));
      EXPECT_TRUE(glm::all(glm::lessThanEqual(energy, glm::dvec3(1.0))));
    }
  }
}

TEST(ProfileStability, EnergyIsMonotonicAndReachesOne) {
  for (const ProfileCase& c : stabilityProfiles()) {
    SCOPED_TRACE(c.name);
    glm::dvec3 previous(0.0);
    // 1e-12 .. 1e7 mm in steps of 10^(1/8).
    for (int i = -96; i <= 56; ++i) {
      const glm::dvec3 energy = c.profile.energyWithin(std::pow(10.0, i / 8.0));
      ASSERT_TRUE(glm::all(glm::greaterThanEqual(energy, previous))) << "radius 1e" << i / 8.0;
      previous = energy;
    }
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(previous[ch], 1.0, 1e-12) << "channel " << ch;
    EXPECT_TRUE(glm::all(glm::equal(c.profile.energyWithin(0.0), glm::dvec3(0.0))));
  }
}

TEST(ProfileStability, RadiusHoldingIsFiniteAtExtremeFractions) {
  for (const ProfileCase& c : stabilityProfiles()) {
    SCOPED_TRACE(c.name);
    glm::dvec3 previous(0.0);
    for (double fraction : {1e-12, 1e-6, 0.5, 0.999, 1.0 - 1e-9}) {
      const glm::dvec3 r = c.profile.radiusHolding(fraction);
      ASSERT_TRUE(finite(r)) << fraction;
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(r, previous))) << fraction;
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(c.profile.energyWithin(r[ch])[ch], fraction, 1e-9 + 1e-9 * fraction) << "channel " << ch;
      previous = r;
    }
  }
}

// The energy of a ring-integrated radial kernel: ring k of texels takes energyWithin((k + 0.5) texel) -
// energyWithin((k - 0.5) texel). The sum telescopes to energyWithin of the support in exact arithmetic; what
// is checked is that it survives floating point when the rings are 1e-3 mm wide (some 10^4 differences of
// nearly equal numbers near 1) and when the whole support is a single coarse texel.
glm::dvec3 ringIntegratedKernelEnergy(const DiffusionProfile& profile, double texelMm, int radiusTexels) {
  glm::dvec3 total = profile.energyWithin(0.5 * texelMm);  // the centre texel's inscribed disc
  double inner = 0.5 * texelMm;
  for (int ring = 1; ring <= radiusTexels; ++ring) {
    const double outer = (ring + 0.5) * texelMm;
    total += profile.energyWithin(outer) - profile.energyWithin(inner);
    inner = outer;
  }
  return total;
}

// Point-sampled: R(r) at texel centres times the texel area, what a naive kernel does.
glm::dvec3 pointSampledKernelEnergy(const DiffusionProfile& profile, double texelMm, int radiusTexels) {
  glm::dvec3 total(0.0);
  for (int y = -radiusTexels; y <= radiusTexels; ++y)
    for (int x = -radiusTexels; x <= radiusTexels; ++x)
      total += profile.evaluate(texelMm * std::sqrt(double(x * x + y * y))) * (texelMm * texelMm);
  return total;
}

TEST(ProfileStability, SixGaussianKernelKeepsEnergyOneAtEveryTexelSize) {
  const DiffusionProfile profile = DiffusionProfile::sixGaussianSkin();
  const glm::dvec3 support = profile.radiusHolding(1.0 - 1e-6);
  for (double texel : kStabilityTexelSizesMm) {
    SCOPED_TRACE(texel);
    const int radius = int(std::ceil(std::max({support.x, support.y, support.z}) / texel));
    const glm::dvec3 ring = ringIntegratedKernelEnergy(profile, texel, radius);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ring[c], 1.0, kKernelEnergyTolerance) << "channel " << c;
  }
  // The stiffness, shown: at 1 mm texels (coarser than the narrowest sigma, 0.08 mm) point sampling puts the
  // narrow Gaussians' peak on a whole texel and more than doubles the blue channel's energy; at 0.01 mm it is
  // within the tolerance.
  const glm::dvec3 coarse = pointSampledKernelEnergy(profile, 1.0, 10);
  EXPECT_GT(coarse.z, 2.0);
  const glm::dvec3 fine = pointSampledKernelEnergy(profile, 0.01, 1000);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(fine[c], 1.0, kKernelEnergyTolerance) << "channel " << c;
}

}  // namespace
}  // namespace dermis::stability
