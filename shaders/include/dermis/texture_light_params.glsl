// Uniforms of the texture-space lighting pass. Must match dermis::TextureLightUniforms (src/passes) under std140.
#ifndef DERMIS_TEXTURE_LIGHT_PARAMS_GLSL
#define DERMIS_TEXTURE_LIGHT_PARAMS_GLSL

#include "include/dermis/lights.glsl"

layout(std140, binding = 0) uniform TextureLightParams {
  mat4 model;
  mat4 normalMatrix;  // inverse transpose of model's upper 3x3, in a mat4 for std140
  DermisLight lights[DERMIS_MAX_LIGHTS];
  ivec4 lightCount;  // x: lights in use
} params;

#endif
