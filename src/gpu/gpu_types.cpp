#include "gpu/gpu_types.h"

namespace dermis::gpu {

Light toGpu(const dermis::Light& light) {
  Light out;
  if (light.type == LightType::Point)
    out.position = glm::vec4(light.position, 1.0f);
  else
    out.position = glm::vec4(light.direction, 0.0f);
  out.radiance = glm::vec4(light.color * light.intensity, 0.0f);
  return out;
}

}  // namespace dermis::gpu
