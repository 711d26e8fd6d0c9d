#version 450
// The stretch map, vertex stage: the mesh rasterised with its texture coordinates as position (as
// texture_light.vert), carrying the world position to the fragment stage, which differentiates it.
layout(std140, binding = 0) uniform StretchParams {
  mat4 model;
  vec4 scale;  // x: millimetres per world unit
}
params;

layout(location = 0) in vec3 inPosition;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 worldPosition;

void main() {
  worldPosition = (params.model * vec4(inPosition, 1.0)).xyz;
  gl_Position = vec4(inUv * 2.0 - 1.0, 0.0, 1.0);  // row 0 is v = 0 in GL and Vulkan alike
}
