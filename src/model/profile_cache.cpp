#include "model/profile_cache.h"

#include <algorithm>
#include <utility>

namespace dermis {
namespace {

// Profiles and kernels kept: enough for a host alternating between a few, bounded for one animating it.
constexpr size_t kMaxProfiles = 4;
constexpr size_t kMaxKernelsPerProfile = 16;

}  // namespace

bool sameProfile(const DiffusionProfile& a, const DiffusionProfile& b) {
  if (a.kind != b.kind || a.shapeDistanceMm != b.shapeDistanceMm || a.gaussians.size() != b.gaussians.size())
    return false;
  for (size_t i = 0; i < a.gaussians.size(); ++i)
    if (a.gaussians[i].varianceMm2 != b.gaussians[i].varianceMm2 ||
        a.gaussians[i].weight != b.gaussians[i].weight)
      return false;
  return true;
}

ProfileCache::Entry& ProfileCache::entry(const DiffusionProfile& profile) {
  auto it = std::find_if(entries_.begin(), entries_.end(),
                         [&](const Entry& e) { return sameProfile(e.profile, profile); });
  if (it != entries_.end()) {
    std::rotate(it, it + 1, entries_.end());
    return entries_.back();
  }
  if (entries_.size() == kMaxProfiles) entries_.erase(entries_.begin());
  Entry fresh;
  fresh.profile = profile;
  fresh.valid = validateProfile(profile);
  entries_.push_back(std::move(fresh));
  return entries_.back();
}

Status ProfileCache::validate(const DiffusionProfile& profile) {
  return entry(profile).valid;
}

Result<SeparableKernel> ProfileCache::separable(const DiffusionProfile& profile, BlurKernel kernel,
                                                double finestMmPerTexel) {
  Entry& e = entry(profile);
  DERMIS_TRY(e.valid);
  for (const Kernel& k : e.kernels)
    if (k.kernel == kernel && k.finestMmPerTexel == finestMmPerTexel) return k.separable;
  if (kernel == BlurKernel::SeparableSumOfGaussians && !e.fitted) {
    DERMIS_ASSIGN_OR_RETURN(e.fitted, fitGaussians(profile));
  }
  const std::vector<GaussianTerm> none;
  DERMIS_ASSIGN_OR_RETURN(SeparableKernel made,
                          separableKernel(profile, e.fitted ? *e.fitted : none, kernel, finestMmPerTexel));
  if (e.kernels.size() == kMaxKernelsPerProfile) e.kernels.erase(e.kernels.begin());
  e.kernels.push_back({kernel, finestMmPerTexel, made});
  return made;
}

}  // namespace dermis
