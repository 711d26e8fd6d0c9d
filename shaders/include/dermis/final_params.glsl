// Uniforms and bindings of the final camera pass. Must match dermis::gpu::FinalUniforms
// (src/gpu/gpu_types.h) under std140.
#ifndef DERMIS_FINAL_PARAMS_GLSL
#define DERMIS_FINAL_PARAMS_GLSL

#include "include/dermis/lights.glsl"

layout(std140, binding = DERMIS_FINAL_BINDING_PARAMS) uniform FinalParams {
  mat4 model;
  mat4 normalMatrix;  // inverse transpose of model's upper 3x3, in a mat4 for std140
  mat4 viewProjection;
  vec4 camera;     // xyz: world position; w: exposure (tone-mapped output only)
  vec4 baseColorFactor;
  vec4 specular;   // x: intensity, y: exponent, z: normal scale, w: green sign (+1 along +v, -1 along -v)
  ivec4 lightInfo; // x: lights in use, y: key light (-1: none), z: clip-space y sign
  DermisLight lights[DERMIS_MAX_LIGHTS];
} params;

#endif
