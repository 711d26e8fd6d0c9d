// The diffusion-profile cases of the stability suite, shared with the GPU kernel cases to come.
//
// Hook for the GPU blur kernels driven by a profile (issue 6, "kernels"): a kernel test iterates
// stabilityProfiles() x kStabilityTexelSizesMm, builds its kernel for each, and holds it to the same bounds
// the profile math is held to here (finite taps everywhere, kernel energy within kKernelEnergyTolerance of
// the profile's energyWithin over the kernel's support). Nothing here runs a GPU kernel yet.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dermis/diffusion_profile.h"

namespace dermis::stability {

struct ProfileCase {
  std::string name;
  DiffusionProfile profile;
};

// The six-Gaussian skin fit (variances 0.0064 .. 7.41 mm², the 1158x stiff case), Burley's profile with the
// same mean radius, and Burley's profile at the extremes of its shape distance (1e-3 mm and 1e3 mm, a
// millionfold apart across channels).
inline std::vector<ProfileCase> stabilityProfiles() {
  return {{"six_gaussian_skin", DiffusionProfile::sixGaussianSkin()},
          {"burley_skin", DiffusionProfile::burleySkin()},
          {"burley_extreme", DiffusionProfile::burley({1e-3, 1.0, 1e3})}};
}

// Radii the profiles are evaluated at, mm: the centre, sub-nanometre, across the stiff range, and far out.
inline constexpr std::array<double, 9> kStabilityRadiiMm = {0.0, 1e-12, 1e-6, 1e-3, 0.08,
                                                            1.0, 10.0,  1e3,  1e6};

// Light-texture texel sizes a kernel must handle, mm: far below the narrowest Gaussian's sigma (0.08 mm) to
// wider than the widest (2.7 mm), i.e. a kernel of hundreds of texels down to one narrower than a texel.
inline constexpr std::array<double, 5> kStabilityTexelSizesMm = {1e-3, 0.01, 0.1, 1.0, 10.0};

// Relative energy error a discretised kernel may have against energyWithin over its support.
inline constexpr double kKernelEnergyTolerance = 1e-3;

}  // namespace dermis::stability
