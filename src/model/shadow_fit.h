// Fitting the key light's shadow map to a character: a bounding sphere of the mesh in world space, and the
// light's view and projection around it. Clip depth is [0, 1] (DeviceInfo::depthZeroToOne holds on every
// backend), clip y up, so shadow-map uv = clip.xy / clip.w * 0.5 + 0.5 lands on the texel the shadow pass
// wrote (row 0 is clip y = -1 in GL and Vulkan alike, as for the texture-space targets).
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "dermis/lights.h"
#include "dermis/result.h"

namespace dermis {

struct BoundingSphere {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
};

// Centre of the axis-aligned bounding box of the transformed points and the largest distance from it: at most
// sqrt(3) times the radius of the smallest enclosing sphere, never smaller than it, and exact for boxes and
// symmetric shapes. The radius is padded by a relative 1e-5 so float rounding cannot leave a point outside.
// RendererShadow error for no points or a non-finite result (a non-finite point or transform).
Result<BoundingSphere> boundingSphere(std::span<const glm::vec3> positions, const glm::mat4& modelToWorld);

struct ShadowProjection {
  glm::mat4 view{1.0f};        // world to light view (right-handed, the light looks down -z)
  glm::mat4 projection{1.0f};  // light view to clip, depth [0, 1]
  glm::mat4 viewProjection() const { return projection * view; }
};

// Directional key light: an orthographic box of half-width `sphereRadius` around the sphere, looking along
// -direction, near and far planes bracketing the sphere. Point key light: a square perspective frustum whose
// half-angle asin(radius / distance) makes it tangent to the sphere, near = distance - radius and far =
// distance + radius. Both are padded by 1e-3 (of the angle, and of the radius in depth) so the sphere's
// extreme points stay inside after rounding. RendererShadow errors: a point light inside or on the sphere (no
// single frustum sees all of it; the message gives the light's position and the sphere), a directional light
// with a zero or non-finite direction, a non-positive or non-finite radius, a non-finite centre or position.
Result<ShadowProjection> fitShadowProjection(const Light& key, glm::vec3 sphereCenter, float sphereRadius);

}  // namespace dermis
