// What the blur derives from a diffusion profile, kept per distinct profile value across frames: whether it
// is valid, its fitted Gaussians and the separable kernels made from them at each finest texel seen. A host
// changes its profile rarely, and the Burley fit is a least-squares solve per channel, so a frame validates,
// fits and builds each kernel once per distinct input instead of once per character and use.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "dermis/diffusion_profile.h"
#include "dermis/frame.h"
#include "model/blur_kernel.h"

namespace dermis {

bool sameProfile(const DiffusionProfile& a, const DiffusionProfile& b);

class ProfileCache {
 public:
  // ProfileInvalid when validateProfile rejects it.
  Status validate(const DiffusionProfile& profile);
  // `kernel` is a separable one; the profile must validate.
  Result<SeparableKernel> separable(const DiffusionProfile& profile, BlurKernel kernel,
                                    double finestMmPerTexel);

 private:
  struct Kernel {
    BlurKernel kernel;
    double finestMmPerTexel;
    SeparableKernel separable;
  };
  struct Entry {
    DiffusionProfile profile;
    Status valid = okStatus();
    std::optional<std::vector<GaussianTerm>> fitted;  // on the first sum-of-Gaussians use
    std::vector<Kernel> kernels;
  };
  Entry& entry(const DiffusionProfile& profile);

  std::vector<Entry> entries_;  // most recently used last; a few at most
};

}  // namespace dermis
