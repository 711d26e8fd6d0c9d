// Irradiance at a surface point from the same lights as the GPU's texture-space lighting pass
// (shaders/texture_light.frag, lights.glsl), in double precision: N.L of every light with point lights'
// inverse-square falloff in world units, the key light (the first with castsShadows) times
// mix(1, visibility, faceShadowFactor), and the optional forward-scatter term. Visibility is exact: a shadow
// ray through a TriangleBvh, not a shadow map.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/lights.h"
#include "dermis/reference/triangle_bvh.h"

namespace dermis::reference {

struct IrradianceOptions {
  bool shadows = true;  // false: the key light is unshadowed (isolates the blur in kernel comparisons)
  double faceShadowFactor = 1.0;
  double forwardScatter = 0.0;  // strength; 0 switches it off, as RenderSettings::forwardScatter
  double scatterF0 = 0.028;     // TextureLightPass::Inputs::scatterF0
  glm::dvec3 cameraPositionWorld{0.0};
};

class IrradianceModel {
 public:
  // Positions are millimetres (world units times millimetresPerUnit); lights are in world units as the host
  // gives them. `occluders` (millimetres) is used when options.shadows and a light casts shadows; it must
  // outlive the model.
  IrradianceModel(std::span<const Light> lights, double millimetresPerUnit, const TriangleBvh* occluders,
                  const IrradianceOptions& options);

  // `normal` unit. `rayOffsetMm` moves the shadow ray's origin off the surface (towards the light and along
  // the normal's side facing it) so it does not hit the triangle it starts on.
  glm::dvec3 at(const glm::dvec3& positionMm, const glm::dvec3& normal, double rayOffsetMm) const;

 private:
  std::vector<Light> lights_;
  double mmPerUnit_;
  const TriangleBvh* occluders_;
  IrradianceOptions options_;
  int key_ = -1;
};

}  // namespace dermis::reference
