// Radial diffusion profiles R(r) of skin: the exitance at distance r (millimetres) from a unit point of
// irradiance, per colour channel, in 1/mm². Both profiles are normalised: the integral of R over the plane is
// 1 per channel, so a blur that follows them moves light but neither creates nor absorbs it (albedo is
// applied separately, by the final pass's base colour).
//
// The CPU reference of light transport (issue 6) convolves with these profiles exactly; the GPU blur kernels
// derive their per-channel radii from them.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/result.h"

namespace dermis {

enum class ProfileKind : uint8_t {
  // d'Eon & Luebke, GPU Gems 3 ch. 14: a sum of six 2D Gaussians fitted to a three-layer skin model.
  SixGaussianSkin,
  // Christensen & Burley 2015, "Approximate reflectance profiles": R(r) = (e^{-r/d} + e^{-r/3d}) / (8 pi d r)
  // per channel, with a shape (scattering) distance d per channel.
  BurleyNormalized,
};

// One Gaussian of a sum-of-Gaussians profile: G(v, r) = exp(-r² / 2v) / (2 pi v), weighted per channel.
struct GaussianTerm {
  double varianceMm2 = 0.0;
  glm::dvec3 weight{0.0};
};

struct DiffusionProfile {
  ProfileKind kind = ProfileKind::SixGaussianSkin;
  std::vector<GaussianTerm> gaussians;  // SixGaussianSkin
  glm::dvec3 shapeDistanceMm{0.0};      // BurleyNormalized: d per channel

  // The GPU Gems 3 fit: variances 0.0064, 0.0484, 0.187, 0.567, 1.99, 7.41 mm² with its per-channel weights
  // (each channel's weights sum to 1). The variances span 1158x: the stiff case of the stability suite.
  static DiffusionProfile sixGaussianSkin();
  // Burley's profile with per-channel shape distances d.
  static DiffusionProfile burley(const glm::dvec3& shapeDistanceMm);
  // Burley's profile with the same mean scattering radius per channel as sixGaussianSkin() (mean radius of
  // Burley's radial distribution is 2.5 d), so the two are comparable on the same asset.
  static DiffusionProfile burleySkin();

  // R(r) per channel, 1/mm². r must be >= 0; Burley's profile is infinite at r = 0 (integrable: integrate the
  // neighbourhood of a sample with energyWithin instead of evaluating at 0).
  glm::dvec3 evaluate(double radiusMm) const;
  // The closed-form integral of R over the disc of radius r: 2 pi ∫0^r R(s) s ds, per channel; 1 as r → ∞.
  glm::dvec3 energyWithin(double radiusMm) const;
  // The mean distance light travels: ∫ r R(r) dA, per channel.
  glm::dvec3 meanRadiusMm() const;
  // The radius holding `fraction` (in (0, 1)) of the energy, per channel: the cut-off radius of a reference
  // convolution and the support of a GPU kernel.
  glm::dvec3 radiusHolding(double fraction) const;

  const char* name() const;
};

// Checks a profile a host built by hand: finite, positive variances or distances, non-negative weights that
// sum to 1 per channel (within 1e-6).
Status validateProfile(const DiffusionProfile& profile);

}  // namespace dermis
