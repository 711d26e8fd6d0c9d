#include "model/blur_kernel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "model/poisson_disc.h"

namespace dermis {
namespace {

constexpr double kPi = std::numbers::pi;

Error kernelError(std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::KernelSettings, std::move(message));
}

// Solves the n x n system a x = b in place (Gaussian elimination with partial pivoting). False if singular.
template <size_t N>
bool solve(std::array<std::array<double, N>, N>& a, std::array<double, N>& b, size_t n) {
  for (size_t col = 0; col < n; ++col) {
    size_t pivot = col;
    for (size_t r = col + 1; r < n; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    if (!(std::abs(a[pivot][col]) > 1e-300)) return false;
    std::swap(a[pivot], a[col]);
    std::swap(b[pivot], b[col]);
    for (size_t r = col + 1; r < n; ++r) {
      const double f = a[r][col] / a[col][col];
      for (size_t k = col; k < n; ++k) a[r][k] -= f * a[col][k];
      b[r] -= f * b[col];
    }
  }
  for (size_t col = n; col-- > 0;) {
    for (size_t k = col + 1; k < n; ++k) b[col] -= a[col][k] * b[k];
    b[col] /= a[col][col];
  }
  return true;
}

// Burley fit: eight Gaussians with sigmas spaced geometrically over [0.1 d_min, 6 d_max], so every channel's
// near-centre spike and its tail (99 % of Burley's energy lies within 13.3 d) are covered.
constexpr size_t kFitTerms = 8;
constexpr int kFitSamples = 96;

// Non-negative least squares of the radial energy E(r_j) per channel on the shared variances, with sum(w) = 1
// as a heavily weighted extra row. Active set: solve on the free terms, drop the most negative, repeat.
Result<std::array<double, kFitTerms>> fitChannel(const DiffusionProfile& p, int c,
                                                 const std::array<double, kFitTerms>& variances) {
  const double d = p.shapeDistanceMm[c];
  std::array<bool, kFitTerms> active;
  active.fill(true);
  std::array<double, kFitTerms> w{};
  for (size_t round = 0; round < kFitTerms; ++round) {
    std::array<size_t, kFitTerms> index{};
    size_t n = 0;
    for (size_t k = 0; k < kFitTerms; ++k)
      if (active[k]) index[n++] = k;
    std::array<std::array<double, kFitTerms>, kFitTerms> ata{};
    std::array<double, kFitTerms> atb{};
    auto addRow = [&](const std::array<double, kFitTerms>& row, double target, double rowWeight) {
      for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j) ata[i][j] += rowWeight * row[index[i]] * row[index[j]];
        atb[i] += rowWeight * row[index[i]] * target;
      }
    };
    for (int s = 0; s < kFitSamples; ++s) {
      const double r = d * 0.02 * std::pow(1500.0, double(s) / (kFitSamples - 1));  // 0.02 d .. 30 d
      std::array<double, kFitTerms> row{};
      for (size_t k = 0; k < kFitTerms; ++k) row[k] = -std::expm1(-r * r / (2.0 * variances[k]));
      addRow(row, p.energyWithin(r)[c], 1.0);
    }
    std::array<double, kFitTerms> ones;
    ones.fill(1.0);
    addRow(ones, 1.0, 1e4);
    if (!solve(ata, atb, n))
      return makeError(
          ErrorCode::InvalidArgument, MessageId::KernelProfileFit,
          "Gaussian fit of the Burley profile: singular system for channel " + std::to_string(c));
    w.fill(0.0);
    size_t worst = kFitTerms;
    for (size_t i = 0; i < n; ++i) {
      w[index[i]] = atb[i];
      if (atb[i] < 0.0 && (worst == kFitTerms || atb[i] < w[worst])) worst = index[i];
    }
    if (worst == kFitTerms) break;
    active[worst] = false;
    w[worst] = 0.0;
  }
  double sum = 0.0;
  for (double& weight : w) sum += (weight = std::max(weight, 0.0));
  if (!(sum > 0.0 && std::isfinite(sum)))
    return makeError(ErrorCode::InvalidArgument, MessageId::KernelProfileFit,
                     "Gaussian fit of the Burley profile failed for channel " + std::to_string(c));
  for (double& weight : w) weight /= sum;
  return w;
}

double maxComponent(const glm::dvec3& v) {
  return std::max({v.x, v.y, v.z});
}

}  // namespace

const char* blurKernelName(BlurKernel kernel) {
  switch (kernel) {
    case BlurKernel::PoissonDisc:
      return "poisson-disc";
    case BlurKernel::SeparableSumOfGaussians:
      return "separable-sum-of-gaussians";
    case BlurKernel::SeparableGaussian:
      return "separable-gaussian";
  }
  return "unknown";
}

Status checkBlurSettings(const RenderSettings& s) {
  DERMIS_TRY(checkBlurKernelSettings(s));
  return validateProfile(s.profile);
}

Status checkBlurKernelSettings(const RenderSettings& s) {
  if (uint32_t(s.blurKernel) >= kBlurKernelCount)
    return kernelError("blurKernel " + std::to_string(uint32_t(s.blurKernel)) + " is not a BlurKernel");
  if (s.blurKernel == BlurKernel::PoissonDisc && !isPoissonTapCount(s.blurTaps))
    return kernelError("blurTaps " + std::to_string(s.blurTaps) +
                       ": the Poisson-disc tables have 8, 16, 32 or 64 taps");
  if (s.blurKernel != BlurKernel::PoissonDisc) {
    if (s.gaussianTaps < kMinGaussianTaps || s.gaussianTaps > kMaxGaussianTaps || s.gaussianTaps % 2 == 0)
      return kernelError("gaussianTaps " + std::to_string(s.gaussianTaps) + " must be odd and in 3..31");
    if (s.blurImplementation != RenderSettings::BlurImplementation::Compute)
      return kernelError(std::string(blurKernelName(s.blurKernel)) + " has a compute implementation only");
  }
  return okStatus();
}

Result<std::vector<GaussianTerm>> fitGaussians(const DiffusionProfile& profile) {
  DERMIS_TRY(validateProfile(profile));
  std::vector<GaussianTerm> terms;
  if (profile.kind == ProfileKind::SixGaussianSkin) {
    terms = profile.gaussians;
  } else {
    const glm::dvec3& d = profile.shapeDistanceMm;
    const double lo = 0.1 * std::min({d.x, d.y, d.z}), hi = 6.0 * maxComponent(d);
    std::array<double, kFitTerms> variances;
    for (size_t k = 0; k < kFitTerms; ++k) {
      const double sigma = lo * std::pow(hi / lo, double(k) / (kFitTerms - 1));
      variances[k] = sigma * sigma;
    }
    terms.resize(kFitTerms);
    for (size_t k = 0; k < kFitTerms; ++k) terms[k].varianceMm2 = variances[k];
    for (int c = 0; c < 3; ++c) {
      DERMIS_ASSIGN_OR_RETURN(auto weights, fitChannel(profile, c, variances));
      for (size_t k = 0; k < kFitTerms; ++k) terms[k].weight[c] = weights[k];
    }
  }
  std::sort(terms.begin(), terms.end(),
            [](const GaussianTerm& a, const GaussianTerm& b) { return a.varianceMm2 < b.varianceMm2; });
  return terms;
}

glm::vec3 poissonDiscRadiiMm(const DiffusionProfile& profile, uint32_t taps) {
  double weighted = 0.0, total = 0.0;
  for (const PoissonTap& tap : poissonDisc(taps)) {
    weighted += double(tap.weight) * glm::length(glm::dvec2(tap.offset));
    total += tap.weight;
  }
  const double meanTapRadius = total > 0.0 ? weighted / total : 1.0;
  return glm::vec3(profile.meanRadiusMm() / meanTapRadius);
}

Result<SeparableKernel> separableKernel(const DiffusionProfile& profile, BlurKernel kernel,
                                        double finestMmPerTexel) {
  if (kernel == BlurKernel::PoissonDisc) return kernelError("separableKernel: poisson-disc is not separable");
  std::vector<GaussianTerm> fitted;
  if (kernel == BlurKernel::SeparableSumOfGaussians) {
    DERMIS_ASSIGN_OR_RETURN(fitted, fitGaussians(profile));
  } else {
    DERMIS_TRY(validateProfile(profile));
  }
  return separableKernel(profile, fitted, kernel, finestMmPerTexel);
}

Result<SeparableKernel> separableKernel(const DiffusionProfile& profile, std::span<const GaussianTerm> fitted,
                                        BlurKernel kernel, double finestMmPerTexel) {
  if (kernel == BlurKernel::PoissonDisc) return kernelError("separableKernel: poisson-disc is not separable");
  if (!(finestMmPerTexel > 0.0 && std::isfinite(finestMmPerTexel)))
    return kernelError("separableKernel: the finest millimetres per texel must be finite and > 0");
  const double subTexelSigmaMm = kSubTexelSigma * finestMmPerTexel;
  SeparableKernel result;
  if (kernel == BlurKernel::SeparableGaussian) {
    // Per-axis sigma with the profile's mean radius: mean = sqrt(pi v / 2).
    const glm::dvec3 sigma = profile.meanRadiusMm() * std::sqrt(2.0 / kPi);
    result.steps.push_back({glm::vec3(sigma), glm::vec3(1.0f)});
    result.supportMm = glm::vec3(double(kSeparableExtentSigmas) * sigma);
    return result;
  }
  double previousVariance = 0.0;
  for (const GaussianTerm& term : fitted) {
    if (term.weight == glm::dvec3(0.0)) continue;  // composes through the next step's variance difference
    if (std::sqrt(term.varianceMm2) < subTexelSigmaMm) {
      result.identityWeight += glm::vec3(term.weight);
      continue;
    }
    const double increment = std::sqrt(std::max(term.varianceMm2 - previousVariance, 0.0));
    previousVariance = term.varianceMm2;
    result.steps.push_back({glm::vec3(float(increment)), glm::vec3(term.weight)});
    result.supportMm = glm::vec3(float(kSeparableExtentSigmas * std::sqrt(term.varianceMm2)));
  }
  if (result.steps.empty()) result.steps.push_back({});
  return result;
}

Result<double> kernelReachMm(const RenderSettings& settings, double finestMmPerTexel) {
  if (settings.blurKernel == BlurKernel::PoissonDisc) {
    const glm::vec3 radii = poissonDiscRadiiMm(settings.profile, settings.blurTaps);
    return double(std::max({radii.x, radii.y, radii.z}));
  }
  DERMIS_ASSIGN_OR_RETURN(SeparableKernel kernel,
                          separableKernel(settings.profile, settings.blurKernel, finestMmPerTexel));
  return double(std::max({kernel.supportMm.x, kernel.supportMm.y, kernel.supportMm.z}));
}

uint32_t blurBandTexels(double reachMm, double finestMmPerTexel) {
  const double texels = reachMm / finestMmPerTexel;
  if (!(texels < double(kMaxBlurBandTexels))) return kMaxBlurBandTexels;  // NaN included
  return std::min(uint32_t(std::ceil(std::max(texels, 0.0))) + 2, kMaxBlurBandTexels);
}

}  // namespace dermis
