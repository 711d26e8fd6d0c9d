// CPU mirrors of the std140/std430 blocks in shaders/include/dermis/*.glsl and the entry shaders. Every
// member's std140 offset is asserted here, and tests/plugin/gpu_layout_gl_test.cpp compares these offsets
// with the ones the GL compiler reports for the compiled shaders, so a change on one side fails on the other.
// Constants and bindings both sides need come from the one header they share (dermis/shared/constants.h).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "dermis/lights.h"
#include "dermis/shared/constants.h"

// Asserts the byte offset of Type::member, as std140 (or std430) places it.
#define DERMIS_ASSERT_OFFSET(Type, member, offset) \
  static_assert(offsetof(Type, member) == (offset), #Type "::" #member " is not at its std140 offset")

namespace dermis::gpu {

static_assert(dermis::kMaxLights == DERMIS_MAX_LIGHTS,
              "kMaxLights (dermis/lights.h) must be DERMIS_MAX_LIGHTS");

inline constexpr uint32_t kVertexFloats = DERMIS_VERTEX_FLOATS;
inline constexpr uint32_t kGroupSize1D = DERMIS_GROUP_SIZE_1D;  // local_size_x of the 1D compute shaders
inline constexpr uint32_t kTileSize = DERMIS_TILE_SIZE;         // local_size_x and _y of the 2D ones
inline constexpr uint32_t kMaxBlurTaps = DERMIS_BLUR_MAX_TAPS;

// DermisLight in lights.glsl.
struct Light {
  glm::vec4 position;  // xyz position (w = 1) or direction towards the light (w = 0)
  glm::vec4 radiance;  // rgb colour x intensity
};
static_assert(sizeof(Light) == 32);
DERMIS_ASSERT_OFFSET(Light, position, 0);
DERMIS_ASSERT_OFFSET(Light, radiance, 16);

Light toGpu(const dermis::Light& light);

// One vertex of a GPU mesh: DERMIS_VERTEX_FLOATS floats, the layout compute passes write as std430 `float[]`
// (vertex_buffer.glsl reads each attribute at its DERMIS_OFFSET_* float offset).
struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  float tangent[4];
};
static_assert(sizeof(Vertex) == kVertexFloats * sizeof(float));
DERMIS_ASSERT_OFFSET(Vertex, position, DERMIS_OFFSET_POSITION * sizeof(float));
DERMIS_ASSERT_OFFSET(Vertex, normal, DERMIS_OFFSET_NORMAL * sizeof(float));
DERMIS_ASSERT_OFFSET(Vertex, uv, DERMIS_OFFSET_UV * sizeof(float));
DERMIS_ASSERT_OFFSET(Vertex, tangent, DERMIS_OFFSET_TANGENT * sizeof(float));

// Influence in skinning.comp: four joints and their weights.
struct Influence {
  glm::uvec4 joints;
  glm::vec4 weights;
};
static_assert(sizeof(Influence) == 32);
DERMIS_ASSERT_OFFSET(Influence, joints, 0);
DERMIS_ASSERT_OFFSET(Influence, weights, 16);

// RenderVertexInfo in refine.comp.
struct RenderVertexInfo {
  glm::vec4 tangentCoefficients;  // tangent = a du + b dv + c n at rest; w = bitangent sign
  glm::uvec4 refinedVertex;       // x: stencil row
};
static_assert(sizeof(RenderVertexInfo) == 32);
DERMIS_ASSERT_OFFSET(RenderVertexInfo, tangentCoefficients, 0);
DERMIS_ASSERT_OFFSET(RenderVertexInfo, refinedVertex, 16);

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
DERMIS_ASSERT_OFFSET(TextureLightUniforms, model, 0);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, normalMatrix, 64);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, lights, 128);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, lightCount, 128 + 32 * DERMIS_MAX_LIGHTS);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, shadowViewProjection, 144 + 32 * DERMIS_MAX_LIGHTS);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, cameraPosition, 208 + 32 * DERMIS_MAX_LIGHTS);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, scatter, 224 + 32 * DERMIS_MAX_LIGHTS);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, shadow, 240 + 32 * DERMIS_MAX_LIGHTS);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, shadowFilter, 256 + 32 * DERMIS_MAX_LIGHTS);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, blurSize, 272 + 32 * DERMIS_MAX_LIGHTS);
DERMIS_ASSERT_OFFSET(TextureLightUniforms, options, 288 + 32 * DERMIS_MAX_LIGHTS);

// ShadowParams in shaders/shadow.vert.
struct ShadowUniforms {
  glm::mat4 modelViewProjection;  // model to the light's clip space
};
static_assert(sizeof(ShadowUniforms) == 64);
DERMIS_ASSERT_OFFSET(ShadowUniforms, modelViewProjection, 0);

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
DERMIS_ASSERT_OFFSET(FinalUniforms, model, 0);
DERMIS_ASSERT_OFFSET(FinalUniforms, normalMatrix, 64);
DERMIS_ASSERT_OFFSET(FinalUniforms, viewProjection, 128);
DERMIS_ASSERT_OFFSET(FinalUniforms, camera, 192);
DERMIS_ASSERT_OFFSET(FinalUniforms, baseColorFactor, 208);
DERMIS_ASSERT_OFFSET(FinalUniforms, specular, 224);
DERMIS_ASSERT_OFFSET(FinalUniforms, lightInfo, 240);
DERMIS_ASSERT_OFFSET(FinalUniforms, lights, 256);

// FinalDirectParams in shaders/final.frag (the direct-lighting variant).
struct FinalDirectUniforms {
  glm::mat4 shadowViewProjection;  // world to the key light's clip space
  glm::vec4 shadow;                // as TextureLightUniforms::shadow
  glm::vec4 shadowFilter;          // x PCF disc radius in shadow-map uv
  glm::vec4 scatter;               // x strength, y Fresnel reflectance at normal incidence
};
static_assert(sizeof(FinalDirectUniforms) == 112);
DERMIS_ASSERT_OFFSET(FinalDirectUniforms, shadowViewProjection, 0);
DERMIS_ASSERT_OFFSET(FinalDirectUniforms, shadow, 64);
DERMIS_ASSERT_OFFSET(FinalDirectUniforms, shadowFilter, 80);
DERMIS_ASSERT_OFFSET(FinalDirectUniforms, scatter, 96);

// DilationParams in shaders/dilate_*.comp.
struct DilationUniforms {
  glm::uvec4
      sizeAndStep;  // x, y: texture size; z: the round's step (dilate_jump), the fill radius (dilate_resolve)
};
static_assert(sizeof(DilationUniforms) == 16);
DERMIS_ASSERT_OFFSET(DilationUniforms, sizeAndStep, 0);

// DermisBlurParams in shaders/include/dermis/blur.glsl.
struct BlurUniforms {
  glm::vec4 radius;              // xyz: disc radius in texels per channel at alpha 1; w: the maximum radius
  glm::ivec4 options;            // x, y: texture size; z: taps in use; w: 1 rotates the disc per texel
  glm::vec4 taps[kMaxBlurTaps];  // xy offset in the unit disc, z weight
};
static_assert(sizeof(BlurUniforms) == 32 + 16 * DERMIS_BLUR_MAX_TAPS);
DERMIS_ASSERT_OFFSET(BlurUniforms, radius, 0);
DERMIS_ASSERT_OFFSET(BlurUniforms, options, 16);
DERMIS_ASSERT_OFFSET(BlurUniforms, taps, 32);

// DermisGaussianParams in shaders/include/dermis/gaussian_blur.glsl.
struct GaussianBlurUniforms {
  glm::vec4 sigmaMm;   // xyz: sigma of the pass per channel, mm at blur size 1
  glm::vec4 weight;    // xyz: weight of the step's result in the output
  glm::vec4 identity;  // xyz: weight of the unblurred light
  glm::ivec4 size;     // x, y: texture size; z: taps; w: direction (0 along u, 1 along v)
  glm::ivec4 mode;     // x: accumulation (0 none, 1 first, 2 add)
};
static_assert(sizeof(GaussianBlurUniforms) == 80);
DERMIS_ASSERT_OFFSET(GaussianBlurUniforms, sigmaMm, 0);
DERMIS_ASSERT_OFFSET(GaussianBlurUniforms, weight, 16);
DERMIS_ASSERT_OFFSET(GaussianBlurUniforms, identity, 32);
DERMIS_ASSERT_OFFSET(GaussianBlurUniforms, size, 48);
DERMIS_ASSERT_OFFSET(GaussianBlurUniforms, mode, 64);

}  // namespace dermis::gpu

#undef DERMIS_ASSERT_OFFSET
