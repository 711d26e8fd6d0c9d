#version 450
// Texture-space lighting, vertex stage: the mesh is rasterised with its texture coordinates as position, so each
// fragment is one texel of the light texture; world position, normal and uv travel along for the lighting.
#include "include/dermis/texture_light_params.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;

void main() {
  vec4 world = params.model * vec4(inPosition, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(params.normalMatrix) * inNormal;
  uv = inUv;
  // uv (0,0) lands on texel row 0 in both GL and Vulkan: NDC y = -1 is row 0 of an attachment in GL
  // (bottom-left origin) and also row 0 in Vulkan (top-left origin, y down). Sampling at uv reads it back.
  gl_Position = vec4(inUv * 2.0 - 1.0, 0.0, 1.0);
}
