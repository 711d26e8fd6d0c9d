#version 450
// Texture-space lighting, fragment stage: the irradiance of up to three lights at one texel, and its blur size
// (include/dermis/texture_light.glsl, shared with the compute form texture_light.comp).
#include "include/dermis/texture_light.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;

layout(location = 0) out vec4 outLight;

void main() {
  outLight = dermisLightTexel(worldPosition, worldNormal, uv);
}
