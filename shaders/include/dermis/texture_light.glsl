// The light-texture texel, shared by the raster (texture_light.frag) and compute (texture_light.comp) forms of
// the texture-space lighting pass, so both write the same value for the same surface point. Features are
// compiled in by define (TextureLightPass::Features), so a variant carries only the code and bindings it uses:
//   DERMIS_SHADOWS          the key light's diffuse is shadow-tested (binding 1: its shadow map, compare sampler)
//                           with DERMIS_PCF_TAPS taps (shadow.glsl)
//   DERMIS_FORWARD_SCATTER  every light adds forward scatter (lights.glsl), which depends on the camera position
//   DERMIS_BLUR_SIZE_MAP    alpha = blur-size map (binding 2, red) times a scale, instead of 1
#ifndef DERMIS_TEXTURE_LIGHT_GLSL
#define DERMIS_TEXTURE_LIGHT_GLSL

#include "include/dermis/math.glsl"
#include "include/dermis/skin_irradiance.glsl"
#include "include/dermis/texture_light_params.glsl"
#ifdef DERMIS_SHADOWS
layout(binding = DERMIS_TEXTURE_LIGHT_BINDING_SHADOW_MAP) uniform sampler2DShadow shadowMap;
#endif
#ifdef DERMIS_BLUR_SIZE_MAP
layout(binding = DERMIS_TEXTURE_LIGHT_BINDING_BLUR_SIZE_MAP) uniform sampler2D blurSizeMap;
#endif

// Irradiance at a world-space point with (unnormalised) normal `worldNormal`, and in alpha the blur size read
// at `blurSizeUv`. Explicit LOD, so compute shaders may call it too; the blur-size map has one level.
vec4 dermisLightTexel(vec3 worldPosition, vec3 worldNormal, vec2 blurSizeUv) {
  vec3 normal = dermisSafeNormalize(worldNormal, vec3(0.0, 0.0, 1.0));
  vec3 toView = normal;
#ifdef DERMIS_FORWARD_SCATTER
  toView = dermisSafeNormalize(params.cameraPosition.xyz - worldPosition, normal);
#endif
  float keyFactor = 1.0;
#ifdef DERMIS_SHADOWS
  keyFactor = dermisKeyLightFactor(shadowMap, params.lights[params.options.x], params.shadowViewProjection,
                                   params.shadow, params.shadowFilter.x, worldPosition, normal);
#endif
  vec3 irradiance = dermisSkinIrradiance(params.lights, params.lightCount.x, params.options.x, keyFactor,
                                         worldPosition, normal, toView, params.scatter.xy);
  // Alpha marks coverage (texels no triangle touched keep alpha 0, which dilation uses) and carries the blur
  // size, never below DERMIS_MIN_BLUR_SIZE on a covered texel.
  float blurSize = 1.0;
#ifdef DERMIS_BLUR_SIZE_MAP
  blurSize = dermisClampBlurSize(textureLod(blurSizeMap, blurSizeUv, 0.0).r * params.blurSize.x);
#endif
  return vec4(min(irradiance, vec3(DERMIS_LIGHT_TEXTURE_MAX)), blurSize);
}

#endif
