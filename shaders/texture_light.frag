#version 450
// Texture-space lighting, fragment stage: diffuse irradiance of up to three lights at one texel.
#include "include/dermis/lights.glsl"
#include "include/dermis/texture_light_params.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;

layout(location = 0) out vec4 outLight;

void main() {
  vec3 normal = dermisSafeNormalize(worldNormal, vec3(0.0, 0.0, 1.0));
  vec3 irradiance = vec3(0.0);
  for (int i = 0; i < params.lightCount.x; ++i) irradiance += dermisDiffuseIrradiance(params.lights[i], worldPosition, normal);
  // Alpha marks coverage: texels no triangle touched keep the clear value (alpha 0), which dilation uses.
  outLight = vec4(irradiance, 1.0);
}
