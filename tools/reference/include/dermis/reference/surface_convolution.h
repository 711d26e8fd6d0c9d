// The exact surface convolution of irradiance with a diffusion profile,
//   M(x) = sum_i R(|x - x_i|) E(x_i) dA_i,
// over SurfaceSamples with 3D (not geodesic) distances, a uniform grid as spatial index and a cut-off radius
// radiusHolding(cutoffFraction) of the widest channel (0.999 by default: the dropped tail is below 0.1 % of
// each channel's energy).
//
// Two refinements keep the quadrature honest where the profile is narrower than the sample spacing h:
//   - Gaussian terms with standard deviation below kResolvedSigmaOverSpacing * h are not summed over samples
//     (a lattice sum of a kernel narrower than the lattice is wrong by O(1)). With h <= sigma_min / 2 every
//     term is summed and nothing is approximated.
//   - Burley's profile is singular at 0 (1 / r). It is split with a Gaussian window w = exp(-r^2 / 2 tau^2),
//     tau = kResolvedSigmaOverSpacing * h: the near part R w is integrated in closed form (erfc); the far
//     part R (1 - w), which vanishes at 0 and is smooth at the lattice's scale, is summed over samples.
// The unresolved part (those Gaussians, Burley's near part), of weight W and per-axis second moment m, is
// applied as (W - b) E(x) + b (G_s * E)(x), with G_s the Gaussian of sigma tau = kResolvedSigmaOverSpacing *
// h summed over samples and b = m / s: the same energy and second moment, so exact for constant and linear
// irradiance and off by O(s^2 * bilaplacian(E)). Applying W E(x) alone would drop m / 2 laplacian(E): at 1 mm
// spacing that is 58 % of the six-Gaussian fit's red second moment, and a cosine of 10 mm wavelength comes
// out 13 % of its amplitude too strong in red (2.4 % with the moment term).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/diffusion_profile.h"
#include "dermis/reference/message_id.h"
#include "dermis/reference/surface_samples.h"
#include "dermis/result.h"

namespace dermis::reference {

inline constexpr double kResolvedSigmaOverSpacing = 2.0;

// Bumped whenever the convolution's result changes for the same inputs (2: the unresolved part of the profile
// is moment-matched instead of applied as W E(x)). Reference caches put it in their keys, so a cache written
// by an older rule is recomputed rather than read.
inline constexpr int kSurfaceConvolutionRevision = 2;

class SurfaceConvolution {
 public:
  // `irradiance` has one value per sample. Fails with ProfileInvalid for a bad profile, ReferenceSettings for
  // a cut-off fraction outside (0, 1), a non-positive spacing or mismatched sizes.
  static Result<SurfaceConvolution> create(const DiffusionProfile& profile, const SurfaceSamples& samples,
                                           std::span<const glm::dvec3> irradiance, double spacingMm,
                                           double cutoffFraction = 0.999);

  // Exitance (per unit area, before albedo) at the surface point x (millimetres), whose own irradiance is
  // `irradianceAtX` (used by the unresolved Gaussian terms).
  glm::dvec3 exitance(const glm::dvec3& xMm, const glm::dvec3& irradianceAtX) const;

  // What exitance() returns at a point of an infinite plane lit by a constant irradiance of 1: the summed
  // terms' energy within the cut-off plus the local weight. A normalised profile gives energyWithin(cutoff)
  // less the moment term's tail past the cut-off, b exp(-cutoff^2 / 8 h^2): 7e-5 in red at 1 mm spacing and
  // the six-Gaussian fit's 8 mm cut-off, below 1e-12 once h < cut-off / 15.
  glm::dvec3 planeResponse() const;
  double cutoffMm() const { return cutoff_; }

 private:
  struct Point {
    glm::dvec3 position;
    glm::dvec3 power;  // E_i dA_i
  };
  // The summed part of the profile at squared distance d2.
  glm::dvec3 kernel(double d2) const;

  DiffusionProfile profile_;
  std::vector<GaussianTerm> resolved_;  // summed over samples
  glm::dvec3 localWeight_{0.0};         // times E(x): the unresolved part's weight less moment_'s
  GaussianTerm moment_;                 // G_s carrying the unresolved part's second moment, summed
  glm::dvec3 nearWidth_{0.0};           // Burley: tau per channel
  double cutoff_ = 0.0;
  // Uniform grid of cell size cutoff_: points sorted by cell, cellStart_ has cells + 1 entries.
  std::vector<Point> points_;
  std::vector<uint32_t> cellStart_;
  glm::dvec3 origin_{0.0};
  glm::ivec3 cells_{0};
};

}  // namespace dermis::reference
