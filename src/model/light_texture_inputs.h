// Everything a character's light texture (and its dilated and blurred copies) is computed from. Two frames
// with equal inputs produce the same texels, so the second reuses the first's instead of re-rendering.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/frame.h"
#include "dermis/lights.h"

namespace dermis {

struct LightTextureInputs {
  uint64_t poseVersion = 0;
  uint64_t transformVersion = 0;
  std::vector<Light> lights;
  // The settings that shape the texels (RenderSettings fields of the same names).
  bool shadows = false;  // a shadow map is used (shadows on and a light casts shadows)
  uint32_t shadowMapSize = 0, shadowPcfTaps = 0;
  float faceShadowFactor = 0.0f;
  bool dilation = false, blur = false, blurFragment = false;
  bool computeLight = false;  // lit by the compute implementation (its gutter extrapolated, not dilated)
  BlurKernel blurKernel = BlurKernel::PoissonDisc;
  uint32_t blurTaps = 0, gaussianTaps = 0;
  DiffusionProfile profile;
  float forwardScatter = 0.0f;
  glm::vec3 cameraPosition{0.0f};  // only while forward scatter is on; zero otherwise
  uint32_t width = 0, height = 0;
};

bool operator==(const LightTextureInputs& a, const LightTextureInputs& b);

}  // namespace dermis
