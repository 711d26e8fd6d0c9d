#version 450
// Final camera pass, fragment stage: blurred texture-space light times base colour, plus normal-mapped
// Blinn-Phong specular. Defines (from FinalPass): DERMIS_SPECULAR, DERMIS_NORMAL_MAP (needs DERMIS_SPECULAR),
// DERMIS_TONEMAP, and DERMIS_DIRECT_LIGHT: no light texture (subsurface off), the irradiance is computed per
// pixel as the texture-space pass would (skin_irradiance.glsl), with DERMIS_SHADOWS (+ DERMIS_PCF_TAPS) and
// DERMIS_FORWARD_SCATTER as in texture_light.frag.
#include "include/dermis/final_params.glsl"
#include "include/dermis/math.glsl"
#include "include/dermis/normal_map.glsl"
#include "include/dermis/specular.glsl"
#include "include/dermis/tonemap.glsl"

#ifdef DERMIS_DIRECT_LIGHT
#include "include/dermis/skin_irradiance.glsl"
// Must match dermis::gpu::FinalDirectUniforms (src/gpu/gpu_types.h) under std140.
layout(std140, binding = DERMIS_FINAL_BINDING_DIRECT_PARAMS) uniform FinalDirectParams {
  mat4 shadowViewProjection;  // world to the key light's clip space (depth [0, 1])
  vec4 shadow;                // as TextureLightParams.shadow
  vec4 shadowFilter;          // x: PCF disc radius in shadow-map uv
  vec4 scatter;               // x: forward-scatter strength, y: Fresnel reflectance at normal incidence
} direct;
#ifdef DERMIS_SHADOWS
layout(binding = DERMIS_FINAL_BINDING_SHADOW_MAP) uniform sampler2DShadow shadowMap;
#endif
#else
layout(binding = DERMIS_FINAL_BINDING_LIGHT_TEXTURE) uniform sampler2D lightTexture;
#endif
layout(binding = DERMIS_FINAL_BINDING_BASE_COLOR) uniform sampler2D baseColorMap;
#ifdef DERMIS_SPECULAR
layout(binding = DERMIS_FINAL_BINDING_SPECULAR) uniform sampler2D specularMap;
#endif
#ifdef DERMIS_NORMAL_MAP
layout(binding = DERMIS_FINAL_BINDING_NORMAL) uniform sampler2D normalMap;
#endif

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 worldTangent;

layout(location = 0) out vec4 outColor;

void main() {
  // A back face reaches here only for a double-sided material (the pipeline culls them otherwise); it is
  // shaded as the surface seen from that side.
  vec3 facingNormal = gl_FrontFacing ? worldNormal : -worldNormal;
#ifdef DERMIS_DIRECT_LIGHT
  vec3 surfaceNormal = dermisSafeNormalize(facingNormal, vec3(0.0, 0.0, 1.0));
  vec3 viewDirection = dermisSafeNormalize(params.camera.xyz - worldPosition, surfaceNormal);
  float keyFactor = 1.0;
#ifdef DERMIS_SHADOWS
  // The variant is compiled only when a key light exists (lightInfo.y >= 0).
  keyFactor = dermisKeyLightFactor(shadowMap, params.lights[max(params.lightInfo.y, 0)], direct.shadowViewProjection,
                                   direct.shadow, direct.shadowFilter.x, worldPosition, surfaceNormal);
#endif
  // Clamped as the half-float light texture clamps it, so both paths agree where a point light sits on the skin.
  vec3 irradiance = min(dermisSkinIrradiance(params.lights, params.lightInfo.x, params.lightInfo.y, keyFactor,
                                             worldPosition, surfaceNormal, viewDirection, direct.scatter.xy),
                        vec3(65504.0));
#else
  vec3 irradiance = texture(lightTexture, uv).rgb;
#endif
  vec3 color = (texture(baseColorMap, uv) * params.baseColorFactor).rgb * irradiance;

#ifdef DERMIS_SPECULAR
  vec3 normal = dermisSafeNormalize(facingNormal, vec3(0.0, 0.0, 1.0));
#ifdef DERMIS_NORMAL_MAP
  vec3 tangentSpace =
      dermisTangentSpaceNormal(texture(normalMap, uv).rg, params.specular.z, params.specular.w);
  normal = dermisTangentToWorld(tangentSpace, normal, worldTangent);
#endif
  vec2 specularScale = texture(specularMap, uv).rg;
  float exponent = max(1.0, params.specular.y * specularScale.g);
  vec3 toView = dermisSafeNormalize(params.camera.xyz - worldPosition, normal);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < params.lightInfo.x; ++i) {
    vec3 light = dermisBlinnPhong(params.lights[i], worldPosition, normal, toView, exponent);
    specular += i == params.lightInfo.y ? light * dermisSpecularShadow(irradiance) : light;
  }
  color += params.specular.x * specularScale.r * specular;
#endif

  // Saturate at the largest finite half: bright lights with a narrow highlight ((n + 8) / 8 is 1251 at n = 1e4)
  // exceed it, and finite lights near FLT_MAX overflow float to +Inf. An RGBA16F target may store either as
  // +Inf (the conversion is the driver's choice), and the ACES fit turns +Inf into NaN.
  color = min(color, vec3(65504.0));
#ifdef DERMIS_TONEMAP
  outColor = vec4(dermisTonemapAcesFit(color * params.camera.w), 1.0);
#else
  outColor = vec4(color, 1.0);
#endif
}
