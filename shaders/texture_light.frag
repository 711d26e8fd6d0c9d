#version 450
// Texture-space lighting, fragment stage: the irradiance of up to three lights at one texel, and its blur size.
// Features are compiled in by define (TextureLightPass::Features), so a variant carries only the code and
// bindings it uses:
//   DERMIS_SHADOWS          the key light's diffuse is shadow-tested (binding 1: its shadow map, compare sampler)
//                           with DERMIS_PCF_TAPS taps (shadow.glsl)
//   DERMIS_FORWARD_SCATTER  every light adds forward scatter (lights.glsl), which depends on the camera position
//   DERMIS_BLUR_SIZE_MAP    alpha = blur-size map (binding 2, red) times a scale, instead of 1
#include "include/dermis/lights.glsl"
#include "include/dermis/math.glsl"
#include "include/dermis/texture_light_params.glsl"
#ifdef DERMIS_SHADOWS
#include "include/dermis/shadow.glsl"
layout(binding = 1) uniform sampler2DShadow shadowMap;
#endif
#ifdef DERMIS_BLUR_SIZE_MAP
layout(binding = 2) uniform sampler2D blurSizeMap;
#endif

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;

layout(location = 0) out vec4 outLight;

#ifdef DERMIS_SHADOWS
// How much of the key light reaches the texel: mix(1, visibility, face shadow factor). Evaluated for every texel,
// outside any branch: llvmpipe ran the lookup about 5x slower inside the light loop's N.L > 0 branch.
float keyLightFactor(vec3 normal) {
  vec3 toLight;
  vec3 incident;
  dermisLightIncidence(params.lights[params.options.x], worldPosition, toLight, incident);
  vec4 clip = params.shadowViewProjection * vec4(worldPosition, 1.0);
  float texelWorld = params.shadow.x * max(clip.w, 0.0);
  vec3 lookup = dermisShadowLookupPosition(worldPosition, normal, dot(normal, toLight), texelWorld, params.shadow.y);
  clip = params.shadowViewProjection * vec4(lookup, 1.0);
  // Behind a point light's eye plane: outside its frustum, which the fit makes hold the whole character; lit.
  bool inFront = clip.w > 0.0;
  vec3 ndc = clip.xyz / (inFront ? clip.w : 1.0);
  vec3 coord = vec3(ndc.xy * 0.5 + 0.5, ndc.z - params.shadow.z);
  float visibility = dermisShadowVisibility(shadowMap, coord, params.shadowFilter.x);
  visibility = inFront ? visibility : 1.0;
  return mix(1.0, visibility, params.shadow.w);
}
#endif

void main() {
  vec3 normal = dermisSafeNormalize(worldNormal, vec3(0.0, 0.0, 1.0));
#ifdef DERMIS_FORWARD_SCATTER
  vec3 toView = dermisSafeNormalize(params.cameraPosition.xyz - worldPosition, normal);
#endif
#ifdef DERMIS_SHADOWS
  float keyFactor = keyLightFactor(normal);
#endif
  vec3 irradiance = vec3(0.0);
  for (int i = 0; i < params.lightCount.x; ++i) {
    vec3 toLight;
    vec3 incident;
    dermisLightIncidence(params.lights[i], worldPosition, toLight, incident);
    float nDotL = dot(normal, toLight);
    vec3 diffuse = incident * max(nDotL, 0.0);
#ifdef DERMIS_SHADOWS
    if (i == params.options.x) diffuse *= keyFactor;
#endif
    irradiance += diffuse;
#ifdef DERMIS_FORWARD_SCATTER
    irradiance += dermisForwardScatter(params.lights[i], worldPosition, normal, toView, params.scatter.x,
                                       params.scatter.y);
#endif
  }
  // Alpha marks coverage (texels no triangle touched keep the clear's alpha 0, which dilation uses) and carries
  // the blur size, never below DERMIS_MIN_BLUR_SIZE on a covered texel.
  float blurSize = 1.0;
#ifdef DERMIS_BLUR_SIZE_MAP
  blurSize = dermisClampBlurSize(texture(blurSizeMap, uv).r * params.blurSize.x);
#endif
  outLight = vec4(min(irradiance, vec3(DERMIS_LIGHT_TEXTURE_MAX)), blurSize);
}
