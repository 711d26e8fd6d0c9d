// CPU reference of the texture-space lighting pass: for every texel centre, the triangle covering it in UV
// space, the interpolated world position and normal, and the irradiance of the lights, in double precision.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "dermis/lights.h"
#include "dermis/mesh.h"

namespace dermis::test {

enum class TexelCoverage : uint8_t {
  Covered,
  Uncovered,
  Ambiguous /* centre within a hair of a chart edge */
};

struct ReferenceTexel {
  TexelCoverage coverage = TexelCoverage::Uncovered;
  glm::dvec3 irradiance{0.0};
};

// Irradiance of `lights` at a surface point, mirroring shaders/include/dermis/lights.glsl.
glm::dvec3 referenceIrradiance(std::span<const Light> lights, const glm::dvec3& position,
                               const glm::dvec3& normal);

// Texels are addressed row 0 first, texel (x, y) centred at uv ((x + 0.5) / width, (y + 0.5) / height).
std::vector<ReferenceTexel> referenceTextureLight(const RenderMesh& mesh, const glm::mat4& modelToWorld,
                                                  std::span<const Light> lights, uint32_t width,
                                                  uint32_t height);

// ---- the optional features of the pass (TextureLightPass::Features) ----

// What the reference found at one texel centre, world space, for tests that build their own expectations.
struct ReferenceSurface {
  TexelCoverage coverage = TexelCoverage::Uncovered;
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  // unit (the pass's fallback +Z for a zero or non-finite one)
  glm::dvec2 uv{0.0};                // the texel centre
};
std::vector<ReferenceSurface> referenceSurfaces(const RenderMesh& mesh, const glm::mat4& modelToWorld,
                                                uint32_t width, uint32_t height);

struct ReferenceFeatures {
  glm::dvec3 cameraPosition{0.0};
  double scatterStrength = 0.0;  // forward scatter off at 0
  double scatterF0 = 0.028;
  // The key light's (first castsShadows) diffuse factor at a surface point, mix(1, visibility,
  // faceShadowFactor) as the test defines visibility; empty: unshadowed.
  std::function<double(const glm::dvec3& position, const glm::dvec3& normal)> keyLightFactor;
};

// Schlick's Fresnel, cosine clamped to [0, 1], as dermisFresnelSchlick.
double referenceFresnelSchlick(double cosTheta, double f0);

// Irradiance with the features: N.L of every light, the key light's times keyLightFactor where it faces the
// light, plus forward scatter of every light (lights.glsl, dermisForwardScatter).
glm::dvec3 referenceIrradiance(std::span<const Light> lights, const glm::dvec3& position,
                               const glm::dvec3& normal, const ReferenceFeatures& features);

// The blur size a covered texel stores for map value x scale: clamped to [1/256, 65504], NaN to 1/256.
double referenceBlurSize(double scaledMapValue);

}  // namespace dermis::test
