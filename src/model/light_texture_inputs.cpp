#include "model/light_texture_inputs.h"

#include "model/profile_cache.h"

namespace dermis {

bool operator==(const LightTextureInputs& a, const LightTextureInputs& b) {
  if (a.lights.size() != b.lights.size()) return false;
  for (size_t i = 0; i < a.lights.size(); ++i) {
    const Light& x = a.lights[i];
    const Light& y = b.lights[i];
    if (x.type != y.type || x.position != y.position || x.direction != y.direction || x.color != y.color ||
        x.intensity != y.intensity || x.castsShadows != y.castsShadows)
      return false;
  }
  return a.poseVersion == b.poseVersion && a.transformVersion == b.transformVersion &&
         a.shadows == b.shadows && a.shadowMapSize == b.shadowMapSize && a.shadowPcfTaps == b.shadowPcfTaps &&
         a.faceShadowFactor == b.faceShadowFactor && a.dilation == b.dilation && a.blur == b.blur &&
         a.computeLight == b.computeLight && a.blurFragment == b.blurFragment &&
         a.blurKernel == b.blurKernel && a.blurTaps == b.blurTaps && a.gaussianTaps == b.gaussianTaps &&
         sameProfile(a.profile, b.profile) && a.forwardScatter == b.forwardScatter &&
         a.cameraPosition == b.cameraPosition && a.width == b.width && a.height == b.height;
}

}  // namespace dermis
