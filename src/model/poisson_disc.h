// Poisson-disc tap tables of the texture-space blur (BlurPass): points in the unit disc, the first at the
// centre, each with a Gaussian falloff weight. One table per supported tap count, generated once by
// Mitchell's best-candidate algorithm in exact integer arithmetic, so every platform and compiler gets the
// same taps.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace dermis {

struct PoissonTap {
  glm::vec2 offset;  // in the unit disc; tap 0 is (0, 0)
  float weight;      // exp(-|offset|^2 / (2 kPoissonFalloffSigma^2)): 1 at the centre, e^-2 on the rim
};

inline constexpr uint32_t kPoissonTapCounts[] = {8, 16, 32, 64};
inline constexpr uint32_t kMaxPoissonTaps = 64;
// Half the disc radius: a bell-shaped kernel like skin's diffusion profile, cut off at two standard
// deviations.
inline constexpr double kPoissonFalloffSigma = 0.5;

bool isPoissonTapCount(uint32_t taps);

// The table of `taps` taps (one of kPoissonTapCounts), or an empty span for any other count.
std::span<const PoissonTap> poissonDisc(uint32_t taps);

}  // namespace dermis
