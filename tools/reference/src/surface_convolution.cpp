#include "dermis/reference/surface_convolution.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace dermis::reference {
namespace {

constexpr double kPi = std::numbers::pi;
// Grid cells at most, for memory (4 bytes each).
constexpr double kMaxCells = double(1 << 26);
// exp(-x) below e^-40 (4e-18) is dropped from a Gaussian term.
constexpr double kGaussianTail = 40.0;

// exp(x^2) erfc(x), without overflow for large x (asymptotic series beyond 25).
double scaledErfc(double x) {
  if (x < 25.0) return std::exp(x * x) * std::erfc(x);
  const double inv2 = 1.0 / (2.0 * x * x);
  return (1.0 - inv2 + 3.0 * inv2 * inv2) / (x * std::sqrt(kPi));
}

// The near part R w of one Burley channel, w = exp(-r^2 / 2 tau^2), R = (e^{-r/d} + e^{-r/3d}) / (8 pi d r):
//   energy  ∫ R w dA = (1 / 4d) sum_a I0(a),
//   per-axis second moment ∫ x^2 R w dA = (1 / 8d) sum_a I2(a), a in {1/d, 1/3d},
// with In(a) = ∫0^inf r^n e^{-a r} e^{-r^2 / 2 tau^2} dr: I0 = tau sqrt(pi / 2) erfcx(a tau / sqrt 2), and by
// parts I1 = tau^2 (1 - a I0), I2 = tau^2 (I0 - a I1).
struct NearPart {
  double energy = 0.0;
  double moment = 0.0;
};
NearPart burleyNearPart(double d, double tau) {
  NearPart part;
  for (double a : {1.0 / d, 1.0 / (3.0 * d)}) {
    const double i0 = tau * std::sqrt(kPi / 2.0) * scaledErfc(a * tau / std::sqrt(2.0));
    const double i1 = tau * tau * (1.0 - a * i0);
    const double i2 = tau * tau * (i0 - a * i1);
    part.energy += i0 / (4.0 * d);
    part.moment += i2 / (8.0 * d);
  }
  return part;
}

Error settingsError(std::string message) {
  return makeError(ErrorCode::InvalidArgument, MessageId::ReferenceSettings, std::move(message));
}

Status checkArguments(const DiffusionProfile& profile, const SurfaceSamples& samples,
                      std::span<const glm::dvec3> irradiance, double spacingMm, double cutoffFraction) {
  DERMIS_TRY(validateProfile(profile));
  if (!(cutoffFraction > 0.0 && cutoffFraction < 1.0))
    return settingsError("cut-off fraction must be in (0, 1)");
  if (!(spacingMm > 0.0 && std::isfinite(spacingMm)))
    return settingsError("spacing must be finite and > 0 mm");
  if (irradiance.size() != samples.size() || samples.normals.size() != samples.size() ||
      samples.areasMm2.size() != samples.size())
    return settingsError("one irradiance value, normal and area per sample is needed");
  return okStatus();
}

}  // namespace

Result<SurfaceConvolution> SurfaceConvolution::create(const DiffusionProfile& profile,
                                                      const SurfaceSamples& samples,
                                                      std::span<const glm::dvec3> irradiance,
                                                      double spacingMm, double cutoffFraction) {
  DERMIS_TRY(checkArguments(profile, samples, irradiance, spacingMm, cutoffFraction));
  SurfaceConvolution c;
  c.profile_ = profile;
  const glm::dvec3 radius = profile.radiusHolding(cutoffFraction);
  c.cutoff_ = std::max({radius.x, radius.y, radius.z});
  // The local part (unresolved Gaussians, Burley's near part) has weight W and per-axis second moment m per
  // channel. Applied as W E(x) it drops m / 2 laplacian(E), which at 1 mm spacing is most of red's blur
  // (every six-Gaussian term but the widest is unresolved). It is applied as (W - b) E(x) + b (G_s * E)(x)
  // instead, G_s the narrowest resolvable Gaussian (s = (kResolvedSigmaOverSpacing h)^2) and b = m / s: the
  // same energy and second moment, so the error falls to fourth order. m < W s, so W - b > 0.
  const double resolvedSigma = kResolvedSigmaOverSpacing * spacingMm;
  c.moment_.varianceMm2 = resolvedSigma * resolvedSigma;
  glm::dvec3 moment(0.0);
  if (profile.kind == ProfileKind::BurleyNormalized) {
    for (int ch = 0; ch < 3; ++ch) {
      c.nearWidth_[ch] = resolvedSigma;
      const NearPart near = burleyNearPart(profile.shapeDistanceMm[ch], c.nearWidth_[ch]);
      c.localWeight_[ch] = near.energy;
      moment[ch] = near.moment;
    }
  } else {
    for (const GaussianTerm& g : profile.gaussians) {
      if (std::sqrt(g.varianceMm2) >= resolvedSigma) {
        c.resolved_.push_back(g);
      } else {
        c.localWeight_ += g.weight;
        moment += g.weight * g.varianceMm2;
      }
    }
  }
  c.moment_.weight = moment / c.moment_.varianceMm2;
  c.localWeight_ -= c.moment_.weight;

  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& p : samples.positionsMm) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (samples.size() == 0) lo = hi = glm::dvec3(0.0);
  const glm::dvec3 extent = (hi - lo) / c.cutoff_;
  const double cellCount =
      (std::floor(extent.x) + 1) * (std::floor(extent.y) + 1) * (std::floor(extent.z) + 1);
  if (!(cellCount <= kMaxCells))
    return settingsError("the surface spans " + std::to_string(glm::length(hi - lo)) + " mm, " +
                         std::to_string(cellCount) + " grid cells of the " + std::to_string(c.cutoff_) +
                         " mm cut-off: check the millimetres-per-unit scale");
  c.origin_ = lo;
  c.cells_ = glm::ivec3(glm::floor(extent)) + 1;

  auto cellOf = [&](const glm::dvec3& p) {
    const glm::ivec3 cell =
        glm::clamp(glm::ivec3(glm::floor((p - c.origin_) / c.cutoff_)), glm::ivec3(0), c.cells_ - 1);
    return (size_t(cell.z) * c.cells_.y + cell.y) * c.cells_.x + cell.x;
  };
  // Counting sort of the samples by cell.
  c.cellStart_.assign(size_t(cellCount) + 1, 0);
  std::vector<uint32_t> cellOfSample(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    cellOfSample[i] = uint32_t(cellOf(samples.positionsMm[i]));
    ++c.cellStart_[cellOfSample[i] + 1];
  }
  for (size_t i = 1; i < c.cellStart_.size(); ++i) c.cellStart_[i] += c.cellStart_[i - 1];
  std::vector<uint32_t> next(c.cellStart_.begin(), c.cellStart_.end() - 1);
  c.points_.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    Point& p = c.points_[next[cellOfSample[i]]++];
    p.position = samples.positionsMm[i];
    p.power = irradiance[i] * samples.areasMm2[i];
  }
  return c;
}

glm::dvec3 SurfaceConvolution::kernel(double d2) const {
  auto gaussian = [d2](const GaussianTerm& g) {
    const double x = d2 / (2.0 * g.varianceMm2);
    return x < kGaussianTail ? g.weight * (std::exp(-x) / (2.0 * kPi * g.varianceMm2)) : glm::dvec3(0.0);
  };
  glm::dvec3 value = gaussian(moment_);
  if (profile_.kind == ProfileKind::BurleyNormalized) {
    if (d2 == 0.0) return value;  // R (1 - w) vanishes at 0
    const glm::dvec3 r = profile_.evaluate(std::sqrt(d2));
    for (int c = 0; c < 3; ++c) value[c] += r[c] * -std::expm1(-d2 / (2.0 * nearWidth_[c] * nearWidth_[c]));
    return value;
  }
  for (const GaussianTerm& g : resolved_) value += gaussian(g);
  return value;
}

glm::dvec3 SurfaceConvolution::exitance(const glm::dvec3& x, const glm::dvec3& irradianceAtX) const {
  glm::dvec3 sum(0.0);
  const double cutoff2 = cutoff_ * cutoff_;
  // Clamped one cell beyond the grid, so a far-away point neither overflows nor finds samples.
  const glm::dvec3 cellPosition =
      glm::clamp(glm::floor((x - origin_) / cutoff_), glm::dvec3(-2.0), glm::dvec3(cells_) + 1.0);
  const glm::ivec3 centre(cellPosition);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const glm::ivec3 cell = centre + glm::ivec3(dx, dy, dz);
        if (glm::any(glm::lessThan(cell, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(cell, cells_)))
          continue;
        const size_t index = (size_t(cell.z) * cells_.y + cell.y) * cells_.x + cell.x;
        for (uint32_t i = cellStart_[index]; i < cellStart_[index + 1]; ++i) {
          const Point& p = points_[i];
          const glm::dvec3 d = p.position - x;
          const double d2 = glm::dot(d, d);
          if (d2 < cutoff2) sum += kernel(d2) * p.power;
        }
      }
  return sum + localWeight_ * irradianceAtX;
}

glm::dvec3 SurfaceConvolution::planeResponse() const {
  // The far part R (1 - w) is summed within the cut-off only; w's own tail beyond it (e^{-rc^2 / 2 tau^2}) is
  // below double rounding for any cut-off the tests and tools use.
  auto within = [this](const GaussianTerm& g) {
    return g.weight * -std::expm1(-cutoff_ * cutoff_ / (2.0 * g.varianceMm2));
  };
  // The moment term replaces part of the local weight: what it loses past the cut-off is lost here too.
  const glm::dvec3 momentLoss = moment_.weight - within(moment_);
  if (profile_.kind == ProfileKind::BurleyNormalized) return profile_.energyWithin(cutoff_) - momentLoss;
  glm::dvec3 response = localWeight_ + within(moment_);
  for (const GaussianTerm& g : resolved_) response += within(g);
  return response;
}

}  // namespace dermis::reference
