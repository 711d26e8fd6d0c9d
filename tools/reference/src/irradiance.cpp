#include "dermis/reference/irradiance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dermis::reference {
namespace {

double fresnelSchlick(double cosTheta, double f0) {
  const double m = 1.0 - std::clamp(cosTheta, 0.0, 1.0);
  return f0 + (1.0 - f0) * (m * m * m * m * m);
}

}  // namespace

IrradianceModel::IrradianceModel(std::span<const Light> lights, double millimetresPerUnit,
                                 const TriangleBvh* occluders, const IrradianceOptions& options)
    : lights_(lights.begin(), lights.end()),
      mmPerUnit_(millimetresPerUnit),
      occluders_(occluders),
      options_(options) {
  for (size_t i = 0; i < lights_.size() && key_ < 0; ++i)
    if (lights_[i].castsShadows) key_ = int(i);
}

glm::dvec3 IrradianceModel::at(const glm::dvec3& positionMm, const glm::dvec3& normal,
                               double rayOffsetMm) const {
  // Lighting in world units, as the GPU computes it (point lights fall off with world distance squared).
  const glm::dvec3 position = positionMm / mmPerUnit_;
  const glm::dvec3 view = options_.cameraPositionWorld - position;
  const double viewLength = glm::length(view);
  const glm::dvec3 toView = viewLength > 1e-10 ? view / viewLength : normal;
  glm::dvec3 total(0.0);
  for (size_t i = 0; i < lights_.size(); ++i) {
    const Light& light = lights_[i];
    glm::dvec3 toLight;
    glm::dvec3 incident = glm::dvec3(light.color) * double(light.intensity);
    double distanceMm = std::numeric_limits<double>::infinity();
    if (light.type == LightType::Point) {
      const glm::dvec3 d = glm::dvec3(light.position) - position;
      const double distanceSquared = std::max(glm::dot(d, d), 1e-8);
      toLight = d / std::sqrt(distanceSquared);
      incident /= distanceSquared;
      distanceMm = std::sqrt(distanceSquared) * mmPerUnit_;
    } else {
      toLight = glm::normalize(glm::dvec3(light.direction));
    }
    const double nDotL = glm::dot(normal, toLight);
    double diffuse = std::max(nDotL, 0.0);
    if (int(i) == key_ && diffuse > 0.0 && options_.shadows && occluders_) {
      const glm::dvec3 origin = positionMm + rayOffsetMm * (toLight + normal);
      const bool blocked = occluders_->occluded(origin, toLight, 0.0, distanceMm);
      const double visibility = blocked ? 0.0 : 1.0;
      diffuse *= 1.0 + (visibility - 1.0) * options_.faceShadowFactor;
    }
    total += incident * diffuse;
    if (options_.forwardScatter > 0.0)
      total +=
          incident * (options_.forwardScatter * fresnelSchlick(glm::dot(normal, toView), options_.scatterF0) *
                      std::max(glm::dot(-toView, toLight), 0.0));
  }
  return total;
}

}  // namespace dermis::reference
