// Uniforms of the texture-space lighting pass. Must match dermis::gpu::TextureLightUniforms (src/gpu/gpu_types.h)
// under std140. The block is the same in every feature variant; a variant only reads the members it compiles in.
#ifndef DERMIS_TEXTURE_LIGHT_PARAMS_GLSL
#define DERMIS_TEXTURE_LIGHT_PARAMS_GLSL

#include "include/dermis/lights.glsl"

// Smallest blur size written to a covered texel's alpha, so alpha > 0 keeps marking coverage (exact in half float).
#define DERMIS_MIN_BLUR_SIZE (1.0 / 256.0)
// Largest finite half float: irradiance and blur size are clamped to it, so the RGBA16F light texture stays finite
// even with a point light on the surface (whose distance is clamped to 1e-4, lights.glsl).
#define DERMIS_LIGHT_TEXTURE_MAX 65504.0

layout(std140, binding = DERMIS_TEXTURE_LIGHT_BINDING_PARAMS) uniform TextureLightParams {
  mat4 model;
  mat4 normalMatrix;  // inverse transpose of model's upper 3x3, in a mat4 for std140
  DermisLight lights[DERMIS_MAX_LIGHTS];
  ivec4 lightCount;            // x: lights in use
  mat4 shadowViewProjection;   // world to the key light's clip space (depth [0, 1])
  vec4 cameraPosition;         // xyz: world position of the camera (forward scatter)
  vec4 scatter;                // x: strength, y: Fresnel reflectance at normal incidence
  vec4 shadow;                 // x: world texel size per unit clip w, y: normal offset in texels, z: depth bias,
                               // w: face shadow factor
  vec4 shadowFilter;           // x: PCF disc radius in shadow-map uv
  vec4 blurSize;               // x: scale of the blur-size map
  ivec4 options;               // x: key light index
} params;

// The blur size a covered texel stores: clamped to [DERMIS_MIN_BLUR_SIZE, DERMIS_LIGHT_TEXTURE_MAX], NaN to the
// minimum.
float dermisClampBlurSize(float size) {
  return (size >= DERMIS_MIN_BLUR_SIZE) ? min(size, DERMIS_LIGHT_TEXTURE_MAX) : DERMIS_MIN_BLUR_SIZE;
}

#endif
