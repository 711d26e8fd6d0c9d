// How each blur kernel (dermis::BlurKernel) gets its size from a diffusion profile: the per-channel radii in
// millimetres on the skin, which the passes turn into texels per texel through the stretch map (StretchPass).
//
//   PoissonDisc: a disc radius per channel whose tap table has the profile's mean scattering radius. The
//     table's weighted mean tap distance m (in the unit disc) is exact, so radius = meanRadius / m.
//   SeparableSumOfGaussians: the profile as Gaussians sorted by variance, each reached from the previous one
//     by a separable blur of the variance difference (Gaussians compose by adding variances). Burley's
//     profile has no Gaussians of its own: it is fitted by eight Gaussians (fitGaussians).
//   SeparableGaussian: one Gaussian per channel with the profile's mean radius (a 2D Gaussian of per-axis
//     variance v has mean radius sqrt(pi v / 2)).
//
// Sub-texel Gaussians: d'Eon's fit spans 1158x in variance, and its narrowest (sigma 0.08 mm) is a fraction
// of a texel at any usual light-texture resolution. A Gaussian whose sigma is below kSubTexelSigma texels at
// the character's finest texel is the identity and costs no pass: its weight goes to the unblurred light.
// The passes apply the same rule per texel (an increment below kSubTexelSigma texels copies the texel), so
// no tap pattern degenerates and the kernel's weights still sum to 1 per channel.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/diffusion_profile.h"
#include "dermis/frame.h"
#include "dermis/result.h"

namespace dermis {

inline constexpr float kSubTexelSigma = 0.25f;  // texels
// Separable kernels place their 1D taps evenly over +-kSeparableExtentSigmas sigma with weights
// exp(-x^2 / 2), except at 3 taps: there the 3-point Gauss-Hermite rule (nodes 0, +-sqrt(3) sigma, weights
// 4 : 1, i.e. 2/3 and 1/6) keeps the Gaussian's variance, which taps at 0 and +-3 sigma (weights 1, 0.011)
// cut to 0.19 sigma^2. gaussian_blur.glsl's DERMIS_GAUSS_HERMITE_3_* are these.
inline constexpr float kSeparableExtentSigmas = 3.0f;
inline constexpr float kGaussHermite3Node = 1.7320508f;  // sqrt(3), sigmas
inline constexpr float kGaussHermite3CentreWeight = 4.0f;
inline constexpr uint32_t kMinGaussianTaps = 3, kMaxGaussianTaps = 31;
// The dilation band (texels past the charts) follows the kernel's reach at the finest texel, capped here:
// taps past the band land on uncovered texels, which every kernel drops.
inline constexpr uint32_t kMaxBlurBandTexels = 128;

// RenderSettings' blur fields: kernel in range, tap counts, a valid profile. KernelSettings or
// ProfileInvalid.
Status checkBlurSettings(const RenderSettings& settings);
// The same without the profile, for callers that validate each distinct profile once (model/profile_cache.h).
Status checkBlurKernelSettings(const RenderSettings& settings);

// The profile as a sum of Gaussians: its own terms for SixGaussianSkin (any count), an eight-Gaussian
// non-negative least-squares fit of the radial energy for Burley (within 0.015 of energyWithin at every
// radius; the weights sum to 1 per channel). Sorted by variance.
Result<std::vector<GaussianTerm>> fitGaussians(const DiffusionProfile& profile);

// PoissonDisc: the disc radius per channel in mm at blur size 1, for the `taps` table.
glm::vec3 poissonDiscRadiiMm(const DiffusionProfile& profile, uint32_t taps);

// One step of a separable kernel: blur the previous step's result by sigmaMm (per channel; equal channels
// for the sum of Gaussians) along u, then v, and add weight x the result to the output.
struct GaussianStep {
  glm::vec3 sigmaMm{0.0f};
  glm::vec3 weight{0.0f};
};
struct SeparableKernel {
  glm::vec3 identityWeight{0.0f};   // weight of the unblurred light (sub-texel Gaussians)
  std::vector<GaussianStep> steps;  // at least one (a zero-sigma, zero-weight step when all are sub-texel)
  glm::vec3 supportMm{0.0f};        // per channel: kSeparableExtentSigmas x the widest cumulative sigma
                                    // (an upper bound at 3 taps, whose outer nodes sit at sqrt(3) sigma)
};
// `finestMmPerTexel`: the smallest millimetres per texel of the character (> 0), which decides which
// Gaussians are sub-texel. `kernel` is one of the separable ones.
Result<SeparableKernel> separableKernel(const DiffusionProfile& profile, BlurKernel kernel,
                                        double finestMmPerTexel);
// The same from a profile already validated and its fitGaussians result (used by SeparableSumOfGaussians
// only), for callers that cache the fit.
Result<SeparableKernel> separableKernel(const DiffusionProfile& profile, std::span<const GaussianTerm> fitted,
                                        BlurKernel kernel, double finestMmPerTexel);

// The reach of `settings`' kernel in mm from a texel (per channel, the maximum), at blur size 1.
Result<double> kernelReachMm(const RenderSettings& settings, double finestMmPerTexel);

// Dilation band for a reach: ceil(reach / finest) + 2 texels, at most kMaxBlurBandTexels.
uint32_t blurBandTexels(double reachMm, double finestMmPerTexel);

}  // namespace dermis
