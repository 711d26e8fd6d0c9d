// CPU reference (double precision) of the separable Gaussian kernels (GaussianBlurPass): mirrors
// shaders/include/dermis/gaussian_blur.glsl and the pass's chain of steps (horizontal then vertical per step,
// the weighted sum starting from the identity weight x the light).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/readback.h"
#include "model/blur_kernel.h"

namespace dermis::test {

struct ReferenceSeparableTexel {
  glm::dvec4 value{0.0};
  // Some decision on the way (a tap's drop rule at a footprint boundary, a sigma at the sub-texel threshold)
  // was within float rounding of flipping: the GPU may take either side, so there is no single answer.
  bool ambiguous = false;
};

std::vector<ReferenceSeparableTexel> referenceSeparableBlur(const TexturePixels& source,
                                                            const TexturePixels& stretch,
                                                            const SeparableKernel& kernel, uint32_t taps);

}  // namespace dermis::test
