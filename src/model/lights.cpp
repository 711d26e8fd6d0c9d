#include "dermis/lights.h"

#include <cmath>
#include <string>

namespace dermis {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Error lightError(size_t index, const std::string& what) {
  return makeError(ErrorCode::InvalidArgument, MessageId::RendererLights,
                   "light " + std::to_string(index) + ": " + what);
}

}  // namespace

Status validateLights(std::span<const Light> lights) {
  if (lights.size() > size_t(kMaxLights))
    return makeError(ErrorCode::InvalidArgument, MessageId::RendererLights,
                     std::to_string(lights.size()) + " lights given; at most " + std::to_string(kMaxLights) +
                         " are supported");
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    if (!finite(light.color) || !std::isfinite(light.intensity) || light.intensity < 0.0f ||
        light.color.x < 0.0f || light.color.y < 0.0f || light.color.z < 0.0f)
      return lightError(i, "colour and intensity must be finite and >= 0");
    if (light.type == LightType::Point && !finite(light.position))
      return lightError(i, "point light position is not finite");
    // Shaders normalise the direction; one of zero (or subnormal) length has none and would turn NaN.
    if (light.type == LightType::Directional &&
        (!finite(light.direction) || !(glm::length(glm::dvec3(light.direction)) > 1e-30)))
      return lightError(i, "directional light direction is zero or not finite");
  }
  return okStatus();
}

}  // namespace dermis
