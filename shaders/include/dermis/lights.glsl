// Light description and diffuse irradiance, shared by every pass and includable by hosts.
// Must match dermis::GpuLight (src/core/gpu_types.h) under std140 rules.
#ifndef DERMIS_LIGHTS_GLSL
#define DERMIS_LIGHTS_GLSL

#define DERMIS_MAX_LIGHTS 3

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

// A normal that is safe to use: the normalised input, or `fallback` where the input is zero or not finite.
vec3 dermisSafeNormalize(vec3 v, vec3 fallback) {
  float lengthSquared = dot(v, v);
  return (lengthSquared > 1e-20 && !isinf(lengthSquared) && !isnan(lengthSquared)) ? v * inversesqrt(lengthSquared)
                                                                                   : fallback;
}

#endif
