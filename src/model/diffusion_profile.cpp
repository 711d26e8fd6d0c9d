// Diffusion profiles: evaluation and their closed-form integrals.
#include "dermis/diffusion_profile.h"

#include <cmath>
#include <numbers>
#include <string>

namespace dermis {
namespace {

constexpr double kPi = std::numbers::pi;

// Radial distribution of one Gaussian, 2 pi r G(v, r), is Rayleigh with scale sqrt(v): mean sqrt(pi v / 2).
double gaussianMeanRadius(double variance) {
  return std::sqrt(kPi * variance / 2.0);
}

// Burley's radial distribution 2 pi r R(r) = (e^{-r/d} + e^{-r/3d}) / 4d has mean (d + 9 d) / 4 = 2.5 d.
constexpr double kBurleyMeanOverShape = 2.5;

double burleyEnergyWithin(double d, double r) {
  return 1.0 - 0.25 * std::exp(-r / d) - 0.75 * std::exp(-r / (3.0 * d));
}

double channel(const glm::dvec3& v, int c) {
  return v[c];
}

}  // namespace

DiffusionProfile DiffusionProfile::sixGaussianSkin() {
  DiffusionProfile p;
  p.kind = ProfileKind::SixGaussianSkin;
  p.gaussians = {
      {0.0064, {0.233, 0.455, 0.649}}, {0.0484, {0.100, 0.336, 0.344}}, {0.187, {0.118, 0.198, 0.000}},
      {0.567, {0.113, 0.007, 0.007}},  {1.99, {0.358, 0.004, 0.000}},   {7.41, {0.078, 0.000, 0.000}},
  };
  return p;
}

DiffusionProfile DiffusionProfile::burley(const glm::dvec3& shapeDistanceMm) {
  DiffusionProfile p;
  p.kind = ProfileKind::BurleyNormalized;
  p.shapeDistanceMm = shapeDistanceMm;
  return p;
}

DiffusionProfile DiffusionProfile::burleySkin() {
  return burley(sixGaussianSkin().meanRadiusMm() / kBurleyMeanOverShape);
}

glm::dvec3 DiffusionProfile::evaluate(double r) const {
  glm::dvec3 value(0.0);
  if (kind == ProfileKind::SixGaussianSkin) {
    for (const GaussianTerm& g : gaussians)
      value += g.weight * (std::exp(-r * r / (2.0 * g.varianceMm2)) / (2.0 * kPi * g.varianceMm2));
    return value;
  }
  for (int c = 0; c < 3; ++c) {
    const double d = shapeDistanceMm[c];
    value[c] = (std::exp(-r / d) + std::exp(-r / (3.0 * d))) / (8.0 * kPi * d * r);
  }
  return value;
}

glm::dvec3 DiffusionProfile::energyWithin(double r) const {
  glm::dvec3 energy(0.0);
  if (kind == ProfileKind::SixGaussianSkin) {
    // 2 pi ∫0^r G(v, s) s ds = 1 - exp(-r² / 2v); expm1 keeps small radii exact.
    for (const GaussianTerm& g : gaussians) energy += g.weight * -std::expm1(-r * r / (2.0 * g.varianceMm2));
    return energy;
  }
  for (int c = 0; c < 3; ++c) energy[c] = burleyEnergyWithin(shapeDistanceMm[c], r);
  return energy;
}

glm::dvec3 DiffusionProfile::meanRadiusMm() const {
  if (kind == ProfileKind::BurleyNormalized) return kBurleyMeanOverShape * shapeDistanceMm;
  glm::dvec3 mean(0.0);
  for (const GaussianTerm& g : gaussians) mean += g.weight * gaussianMeanRadius(g.varianceMm2);
  return mean;
}

glm::dvec3 DiffusionProfile::radiusHolding(double fraction) const {
  glm::dvec3 radius(0.0);
  for (int c = 0; c < 3; ++c) {
    // energyWithin is monotonic in r: bracket, then bisect to double precision.
    double lo = 0.0, hi = 1e-3;
    while (channel(energyWithin(hi), c) < fraction && hi < 1e9) hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (channel(energyWithin(mid), c) < fraction ? lo : hi) = mid;
    }
    radius[c] = hi;
  }
  return radius;
}

const char* DiffusionProfile::name() const {
  return kind == ProfileKind::SixGaussianSkin ? "six-gaussian-skin" : "burley-normalized";
}

Status validateProfile(const DiffusionProfile& p) {
  auto bad = [](std::string what) {
    return makeError(ErrorCode::InvalidArgument, MessageId::ProfileInvalid, std::move(what));
  };
  if (p.kind == ProfileKind::BurleyNormalized) {
    for (int c = 0; c < 3; ++c)
      if (!(std::isfinite(p.shapeDistanceMm[c]) && p.shapeDistanceMm[c] > 0.0))
        return bad("Burley profile: shape distance of channel " + std::to_string(c) +
                   " must be finite and > 0 mm");
    return okStatus();
  }
  if (p.gaussians.empty()) return bad("sum-of-Gaussians profile has no terms");
  glm::dvec3 sum(0.0);
  for (size_t i = 0; i < p.gaussians.size(); ++i) {
    const GaussianTerm& g = p.gaussians[i];
    if (!(std::isfinite(g.varianceMm2) && g.varianceMm2 > 0.0))
      return bad("Gaussian " + std::to_string(i) + ": variance must be finite and > 0 mm²");
    for (int c = 0; c < 3; ++c)
      if (!(std::isfinite(g.weight[c]) && g.weight[c] >= 0.0))
        return bad("Gaussian " + std::to_string(i) + ": weights must be finite and >= 0");
    sum += g.weight;
  }
  for (int c = 0; c < 3; ++c)
    if (std::abs(sum[c] - 1.0) > 1e-6)
      return bad("sum-of-Gaussians profile: weights of channel " + std::to_string(c) + " sum to " +
                 std::to_string(sum[c]) + ", not 1");
  return okStatus();
}

}  // namespace dermis
