// Constants and binding numbers that GLSL and C++ both need, written once. Only preprocessor lines, so the
// same file is valid GLSL (shaders: #include "include/dermis/shared/constants.h") and C++ (the plugin:
// #include "dermis/shared/constants.h"; src/gpu/gpu_types.h turns them into typed constants).
#ifndef DERMIS_SHARED_CONSTANTS_H
#define DERMIS_SHARED_CONSTANTS_H

// Lights one frame shades (DermisLight arrays; dermis::kMaxLights is asserted equal).
#define DERMIS_MAX_LIGHTS 3

// Poisson-disc taps in DermisBlurParams (dermis::kMaxPoissonTaps is asserted equal).
#define DERMIS_BLUR_MAX_TAPS 64

// gpu::Vertex as the compute passes see it: a std430 float[] of 12 floats per vertex, each attribute at its
// float offset.
#define DERMIS_VERTEX_FLOATS 12
#define DERMIS_OFFSET_POSITION 0
#define DERMIS_OFFSET_NORMAL 3
#define DERMIS_OFFSET_UV 6
#define DERMIS_OFFSET_TANGENT 8

// Work-group sizes: local_size_x of every 1D compute shader, local_size_x and _y of every 2D one.
#define DERMIS_GROUP_SIZE_1D 64
#define DERMIS_TILE_SIZE 8

// Bindings of the texture-space lighting pass (texture_light_params.glsl, texture_light.glsl).
#define DERMIS_TEXTURE_LIGHT_BINDING_PARAMS 0
#define DERMIS_TEXTURE_LIGHT_BINDING_SHADOW_MAP 1
#define DERMIS_TEXTURE_LIGHT_BINDING_BLUR_SIZE_MAP 2

// Bindings of the final camera pass (final_params.glsl, final.frag).
#define DERMIS_FINAL_BINDING_PARAMS 0
#define DERMIS_FINAL_BINDING_LIGHT_TEXTURE 1
#define DERMIS_FINAL_BINDING_BASE_COLOR 2
#define DERMIS_FINAL_BINDING_SPECULAR 3
#define DERMIS_FINAL_BINDING_NORMAL 4
#define DERMIS_FINAL_BINDING_DIRECT_PARAMS 5
#define DERMIS_FINAL_BINDING_SHADOW_MAP 6

#endif
