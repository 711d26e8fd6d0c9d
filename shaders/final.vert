#version 450
// Final camera pass, vertex stage: the mesh in the camera's view, with what shading needs in world space.
#include "include/dermis/final_params.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;
layout(location = 3) out vec4 worldTangent;

void main() {
  vec4 world = params.model * vec4(inPosition, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(params.normalMatrix) * inNormal;
  // Tangents are surface directions: they move with the model matrix itself, not its inverse transpose.
  worldTangent = vec4(mat3(params.model) * inTangent.xyz, inTangent.w);
  uv = inUv;
  // viewProjection gives clip y up the screen. Framebuffers whose row 0 is the top
  // (DeviceInfo::originTopLeft) need y negated for the image to come out upright; GL's bottom-left origin
  // needs nothing (lightInfo.z = +1).
  gl_Position = params.viewProjection * world;
  gl_Position.y *= float(params.lightInfo.z);
}
