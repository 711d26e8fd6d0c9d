// What the backend needs of the compatibility profile. The loader is generated for the 4.5 core profile, so
// the few compatibility-only functions and enums Dermis touches are declared here (values from the Khronos
// registry, gl.xml) and loaded only when the context is a compatibility one.
//
// Which compatibility state can change what a GLSL 4.50 program draws, by the GL 4.5 compatibility
// specification: the fixed-function vertex stage (lighting, colour material, texture coordinate generation,
// normalisation) is replaced by the vertex shader and the fixed-function fragment stage (texture
// environments and enables, colour sum, fog) by the fragment shader, so those cannot. What still applies with
// shaders: rasterisation (polygon, line and point stipple/smoothing, point sprites), the per-fragment alpha
// test, fragment colour clamping (glClampColor), the texture unit's LOD bias (added to the sampler's for
// every lookup), and the pixel transfer scale, bias and maps of uploads and readbacks.
#pragma once

#include <glad/gl.h>

#include <array>

#include "dermis/rhi/gl/gl_device.h"
#include "dermis/rhi/result.h"

namespace dermis::rhi::gl {

inline constexpr GLenum kGlAlphaTest = 0x0BC0;
inline constexpr GLenum kGlPolygonStipple = 0x0B42;
inline constexpr GLenum kGlLineStipple = 0x0B24;
inline constexpr GLenum kGlPointSmooth = 0x0B10;
inline constexpr GLenum kGlPointSprite = 0x8861;
inline constexpr GLenum kGlClampVertexColor = 0x891A;
inline constexpr GLenum kGlClampFragmentColor = 0x891B;
inline constexpr GLenum kGlTextureFilterControl = 0x8500;  // glTexEnv target of the unit's LOD bias

// The pixel transfer parameters that apply to RGBA and depth transfers, with their identity values. (The
// index shift and offset and GL_MAP_STENCIL only touch colour-index and stencil data, which Dermis never
// transfers.)
struct PixelTransferParameter {
  GLenum name;
  GLfloat identity;
};
inline constexpr std::array<PixelTransferParameter, 11> kPixelTransferParameters = {{
    {0x0D10, 0.0f},  // GL_MAP_COLOR
    {0x0D14, 1.0f},  // GL_RED_SCALE
    {0x0D15, 0.0f},  // GL_RED_BIAS
    {0x0D18, 1.0f},  // GL_GREEN_SCALE
    {0x0D19, 0.0f},  // GL_GREEN_BIAS
    {0x0D1A, 1.0f},  // GL_BLUE_SCALE
    {0x0D1B, 0.0f},  // GL_BLUE_BIAS
    {0x0D1C, 1.0f},  // GL_ALPHA_SCALE
    {0x0D1D, 0.0f},  // GL_ALPHA_BIAS
    {0x0D1E, 1.0f},  // GL_DEPTH_SCALE
    {0x0D1F, 0.0f},  // GL_DEPTH_BIAS
}};

// The compatibility-only functions the backend calls; all null on a core context.
struct CompatibilityGl {
  void(GLAD_API_PTR* TexEnvf)(GLenum target, GLenum name, GLfloat value) = nullptr;
  void(GLAD_API_PTR* GetTexEnvfv)(GLenum target, GLenum name, GLfloat* values) = nullptr;
  void(GLAD_API_PTR* PixelTransferf)(GLenum name, GLfloat value) = nullptr;
};

// Whether the current context is a compatibility-profile one (GL_CONTEXT_PROFILE_MASK).
bool isCompatibilityProfile(const GladGLContext& gl);

// Loads the table on a compatibility context (DeviceLoaderFailed naming what is missing); leaves it null on
// a core one.
Status loadCompatibilityGl(const GladGLContext& gl, GetProcAddressFn getProcAddress, CompatibilityGl& out);

}  // namespace dermis::rhi::gl
