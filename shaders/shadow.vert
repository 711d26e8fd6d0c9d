#version 450
// Shadow map, vertex stage: the mesh in the key light's clip space (depth [0, 1]). The pipeline has no fragment
// stage; depth is all it writes.
layout(std140, binding = 0) uniform ShadowParams {
  mat4 modelViewProjection;  // model to the light's clip space; must match dermis::gpu::ShadowUniforms
} params;

layout(location = 0) in vec3 inPosition;

void main() { gl_Position = params.modelViewProjection * vec4(inPosition, 1.0); }
