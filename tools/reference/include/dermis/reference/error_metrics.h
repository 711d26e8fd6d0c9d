// Error of a GPU light texture (or image) against the CPU reference.
//
// Texel classes (covered = TexelCoverage::Covered in the reference):
//   interior: a covered texel whose whole (2k+1) x (2k+1) neighbourhood is covered and on the same chart;
//   seam band: every other covered texel, i.e. within k texels of a chart border or UV seam.
// Relative RMSE per channel over a class: sqrt(sum a_t (gpu_t - ref_t)^2 / sum a_t ref_t^2), weighted by
// each texel's surface area a_t, so it measures error on the skin regardless of UV density.
// Energy ratio per channel: sum a_t out_t / sum a_t in_t over covered texels (1: the blur moved light without
// creating or absorbing it).
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "dermis/reference/message_id.h"
#include "dermis/reference/reference_light.h"
#include "dermis/result.h"

namespace dermis::reference {

// k: 1/256 of the texture's larger side, at least 2 (4 texels at 1024^2).
uint32_t seamBandTexels(uint32_t width, uint32_t height);

struct LightTextureError {
  glm::dvec3 interior{0.0}, seam{0.0};  // relative RMSE per channel
  size_t interiorTexels = 0, seamTexels = 0;
  glm::dvec3 energyRatio{0.0};           // GPU: blurred over unblurred light
  glm::dvec3 referenceEnergyRatio{0.0};  // reference: M over E
};

// `blurred` and `light` are RGBA floats (4 per texel, row 0 first) of the reference's size: the GPU's output
// and its input (the unblurred light texture). Fails with ReferenceMismatch on a size mismatch.
Result<LightTextureError> compareLightTexture(const ReferenceLight& reference, std::span<const float> blurred,
                                              std::span<const float> light);

// Relative RMSE per channel of two RGBA images over pixels whose alpha is > 0 in both (uniform weights):
// sqrt(sum (a - b)^2 / sum b^2). `b` is the reference.
Result<glm::dvec3> imageRelativeRmse(std::span<const float> a, std::span<const float> b);

// Largest channel of a per-channel error, the number tables quote.
inline double worstChannel(const glm::dvec3& e) {
  return glm::max(e.x, glm::max(e.y, e.z));
}

}  // namespace dermis::reference
