// The diffusion-profile cases of the stability suite, shared with the GPU kernel cases.
//
// The profile math (profile_stability_test.cpp) iterates stabilityProfiles() x kStabilityTexelSizesMm and
// holds each kernel to finite taps everywhere and energy within kKernelEnergyTolerance of the profile's
// energyWithin over its support. The GPU kernels (blur_stability_test.cpp) run the stiff case, the
// six-Gaussian skin fit, through every kStabilityKernels entry in a whole frame, from sub-texel to wider than
// the character: every stage finite, and energy on the charts within the bounds the kernels measured there.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dermis/diffusion_profile.h"
#include "dermis/frame.h"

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

// Every GPU blur kernel, with the implementation it runs as (the Poisson disc also as a fragment pass).
struct KernelCase {
  BlurKernel kernel;
  RenderSettings::BlurImplementation implementation;
};
inline constexpr std::array<KernelCase, kBlurKernelCount + 1> kStabilityKernels = {
    KernelCase{BlurKernel::PoissonDisc, RenderSettings::BlurImplementation::Compute},
    KernelCase{BlurKernel::PoissonDisc, RenderSettings::BlurImplementation::Fragment},
    KernelCase{BlurKernel::SeparableSumOfGaussians, RenderSettings::BlurImplementation::Compute},
    KernelCase{BlurKernel::SeparableGaussian, RenderSettings::BlurImplementation::Compute}};

// Relative energy error a discretised kernel may have against energyWithin over its support.
inline constexpr double kKernelEnergyTolerance = 1e-3;

}  // namespace dermis::stability
