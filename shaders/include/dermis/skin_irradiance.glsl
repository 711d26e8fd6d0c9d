// The diffuse light arriving at skin: N.L irradiance of up to three lights, the key light's scaled by its shadow
// factor, plus forward scatter from every light when DERMIS_FORWARD_SCATTER is defined. Shared by the texture-space
// lighting pass (texture_light.frag, into the light texture) and the final pass's direct-lighting variant
// (final.frag with DERMIS_DIRECT_LIGHT, when no blur needs a light texture), so both compute the same value.
#ifndef DERMIS_SKIN_IRRADIANCE_GLSL
#define DERMIS_SKIN_IRRADIANCE_GLSL

#include "include/dermis/lights.glsl"
#include "include/dermis/math.glsl"

#ifdef DERMIS_SHADOWS
#include "include/dermis/shadow.glsl"

// How much of the key light reaches `position`: mix(1, visibility, face shadow factor). `shadow` packs x: world
// texel size per unit clip w, y: normal offset in texels, z: depth bias, w: face shadow factor; `radiusUv` is the
// PCF disc radius in shadow-map uv. Callers evaluate it outside any branch: llvmpipe ran the lookup about 5x slower
// inside the light loop's N.L > 0 branch.
float dermisKeyLightFactor(sampler2DShadow map, DermisLight key, mat4 shadowViewProjection, vec4 shadow,
                           float radiusUv, vec3 position, vec3 normal) {
  vec3 toLight;
  vec3 incident;
  dermisLightIncidence(key, position, toLight, incident);
  vec4 clip = shadowViewProjection * vec4(position, 1.0);
  float texelWorld = shadow.x * max(clip.w, 0.0);
  vec3 lookup = dermisShadowLookupPosition(position, normal, dot(normal, toLight), texelWorld, shadow.y);
  clip = shadowViewProjection * vec4(lookup, 1.0);
  // Behind a point light's eye plane: outside its frustum, which the fit makes hold the whole character; lit.
  bool inFront = clip.w > 0.0;
  vec3 ndc = clip.xyz / (inFront ? clip.w : 1.0);
  vec3 coord = vec3(ndc.xy * 0.5 + 0.5, ndc.z - shadow.z);
  float visibility = dermisShadowVisibility(map, coord, radiusUv);
  visibility = inFront ? visibility : 1.0;
  return mix(1.0, visibility, shadow.w);
}
#endif

// Irradiance at `position` with unit `normal`: the key light (index `keyIndex`, -1 for none) is multiplied by
// `keyFactor`. `toView` (unit, surface to camera) and `scatter` (x strength, y Fresnel f0) are read by forward
// scatter only.
vec3 dermisSkinIrradiance(DermisLight lights[DERMIS_MAX_LIGHTS], int count, int keyIndex, float keyFactor,
                          vec3 position, vec3 normal, vec3 toView, vec2 scatter) {
  vec3 irradiance = vec3(0.0);
  for (int i = 0; i < count; ++i) {
    vec3 toLight;
    vec3 incident;
    dermisLightIncidence(lights[i], position, toLight, incident);
    vec3 diffuse = incident * max(dot(normal, toLight), 0.0);
    if (i == keyIndex) diffuse *= keyFactor;
    irradiance += diffuse;
#ifdef DERMIS_FORWARD_SCATTER
    irradiance += dermisForwardScatter(lights[i], position, normal, toView, scatter.x, scatter.y);
#endif
  }
  return irradiance;
}

#endif
