// Light description and diffuse irradiance, shared by every pass and includable by hosts.
// DermisLight must match dermis::gpu::Light (src/gpu/gpu_types.h) under std140 rules.
#ifndef DERMIS_LIGHTS_GLSL
#define DERMIS_LIGHTS_GLSL

#include "include/dermis/math.glsl"
// DERMIS_MAX_LIGHTS comes from the constants C++ shares.
#include "include/dermis/shared/constants.h"

struct DermisLight {
  vec4 position;  // xyz world position (w = 1, point light) or direction towards the light (w = 0)
  vec4 radiance;  // rgb colour x intensity; a unused
};

// Unit vector from the surface towards the light, and the light's radiance arriving there. Point lights fall off
// with the inverse square of distance; distances below 1e-4 are clamped so a light on the surface stays finite.
void dermisLightIncidence(DermisLight light, vec3 surfacePosition, out vec3 toLight, out vec3 incident) {
  if (light.position.w > 0.5) {
    vec3 d = light.position.xyz - surfacePosition;
    float distanceSquared = max(dot(d, d), 1e-8);
    toLight = d * inversesqrt(distanceSquared);
    incident = light.radiance.rgb / distanceSquared;
  } else {
    toLight = normalize(light.position.xyz);
    incident = light.radiance.rgb;
  }
}

// Irradiance E = L_in * max(N.L, 0) from one light, N unit length.
vec3 dermisDiffuseIrradiance(DermisLight light, vec3 surfacePosition, vec3 normal) {
  vec3 toLight;
  vec3 incident;
  dermisLightIncidence(light, surfacePosition, toLight, incident);
  return incident * max(dot(normal, toLight), 0.0);
}

// Schlick's Fresnel reflectance for the cosine `cosTheta` (clamped to [0, 1]) and reflectance `f0` at normal
// incidence.
float dermisFresnelSchlick(float cosTheta, float f0) {
  float m = 1.0 - clamp(cosTheta, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

// Forward scatter of ATI's Ruby-demo skin (texture-space lighting, GDC 2004): light from behind the skin, as the
// camera sees it, shining through thin parts at the silhouette (ears, nostrils). With unit N, V (surface to
// camera) and L (surface to light):
//   scatter = strength * fresnelSchlick(N.V, f0) * max(0, dot(-V, L)) * incident radiance
// The Fresnel factor keeps it to grazing views, max(0, -V.L) to lights behind the surface from the viewer; there is
// no N.L, since the light crosses the skin rather than landing on it. N.V below 0 (texels facing away from the
// camera, never seen directly) clamps to the grazing value, so the term is continuous across the silhouette where
// the blur mixes both sides.
vec3 dermisForwardScatter(DermisLight light, vec3 surfacePosition, vec3 normal, vec3 toView, float strength,
                          float f0) {
  vec3 toLight;
  vec3 incident;
  dermisLightIncidence(light, surfacePosition, toLight, incident);
  return incident * (strength * dermisFresnelSchlick(dot(normal, toView), f0) * max(dot(-toView, toLight), 0.0));
}

#endif
