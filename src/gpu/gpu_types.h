// CPU mirrors of the std140/std430 blocks in shaders/include/dermis/*.glsl. Layouts are asserted, so a change
// on one side without the other fails to compile.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "dermis/lights.h"

namespace dermis::gpu {

// DermisLight in lights.glsl.
struct Light {
  glm::vec4 position;  // xyz position (w = 1) or direction towards the light (w = 0)
  glm::vec4 radiance;  // rgb colour x intensity
};
static_assert(sizeof(Light) == 32);

Light toGpu(const dermis::Light& light);

// One vertex of a GPU mesh: 12 floats, the layout compute passes write as std430 `float[]`.
struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  float tangent[4];
};
static_assert(sizeof(Vertex) == 48);

// Influence in skinning.comp: four joints and their weights.
struct Influence {
  glm::uvec4 joints;
  glm::vec4 weights;
};
static_assert(sizeof(Influence) == 32);

// RenderVertexInfo in refine.comp.
struct RenderVertexInfo {
  glm::vec4 tangentCoefficients;  // tangent = a du + b dv + c n at rest; w = bitangent sign
  glm::uvec4 refinedVertex;       // x: stencil row
};
static_assert(sizeof(RenderVertexInfo) == 32);

// TextureLightParams in texture_light_params.glsl.
struct TextureLightUniforms {
  glm::mat4 model;
  glm::mat4 normalMatrix;
  Light lights[kMaxLights];
  glm::ivec4 lightCount;
  glm::mat4 shadowViewProjection;  // world to the key light's clip space
  glm::vec4 cameraPosition;        // xyz world position (forward scatter)
  glm::vec4 scatter;               // x strength, y Fresnel reflectance at normal incidence
  glm::vec4
      shadow;  // x world texel size per clip w, y normal offset (texels), z depth bias, w face shadow factor
  glm::vec4 shadowFilter;  // x PCF disc radius in shadow-map uv
  glm::vec4 blurSize;      // x scale of the blur-size map
  glm::ivec4 options;      // x key light index
};
static_assert(sizeof(TextureLightUniforms) == 400);

// ShadowParams in shaders/shadow.vert.
struct ShadowUniforms {
  glm::mat4 modelViewProjection;  // model to the light's clip space
};
static_assert(sizeof(ShadowUniforms) == 64);

// FinalParams in final_params.glsl.
struct FinalUniforms {
  glm::mat4 model;
  glm::mat4 normalMatrix;
  glm::mat4 viewProjection;
  glm::vec4 camera;  // xyz world position, w exposure
  glm::vec4 baseColorFactor;
  glm::vec4 specular;    // intensity, exponent, normal scale, green sign
  glm::ivec4 lightInfo;  // light count, key light index (-1: none), clip y sign
  Light lights[kMaxLights];
};
static_assert(sizeof(FinalUniforms) == 352);

// FinalDirectParams in shaders/final.frag (the direct-lighting variant).
struct FinalDirectUniforms {
  glm::mat4 shadowViewProjection;  // world to the key light's clip space
  glm::vec4 shadow;                // as TextureLightUniforms::shadow
  glm::vec4 shadowFilter;          // x PCF disc radius in shadow-map uv
  glm::vec4 scatter;               // x strength, y Fresnel reflectance at normal incidence
};
static_assert(sizeof(FinalDirectUniforms) == 112);

// DilationParams in shaders/dilate_*.comp.
struct DilationUniforms {
  glm::uvec4
      sizeAndStep;  // x, y: texture size; z: the round's step (dilate_jump), the fill radius (dilate_resolve)
};
static_assert(sizeof(DilationUniforms) == 16);

// DermisBlurParams in shaders/include/dermis/blur.glsl.
struct BlurUniforms {
  glm::vec4 radius;    // xyz: disc radius in texels per channel at alpha 1; w: the maximum radius
  glm::ivec4 options;  // x, y: texture size; z: taps in use; w: 1 rotates the disc per texel
  glm::vec4 taps[64];  // DERMIS_BLUR_MAX_TAPS (= kMaxPoissonTaps): xy offset in the unit disc, z weight
};
static_assert(sizeof(BlurUniforms) == 1056);

// DermisGaussianParams in shaders/include/dermis/gaussian_blur.glsl.
struct GaussianBlurUniforms {
  glm::vec4 sigmaMm;   // xyz: sigma of the pass per channel, mm at blur size 1
  glm::vec4 weight;    // xyz: weight of the step's result in the output
  glm::vec4 identity;  // xyz: weight of the unblurred light
  glm::ivec4 size;     // x, y: texture size; z: taps; w: direction (0 along u, 1 along v)
  glm::ivec4 mode;     // x: accumulation (0 none, 1 first, 2 add)
};
static_assert(sizeof(GaussianBlurUniforms) == 80);

}  // namespace dermis::gpu
