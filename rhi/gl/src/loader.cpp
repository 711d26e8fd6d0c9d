#include "loader.h"

#include <string>

namespace dermis::rhi::gl {
namespace {

// Every GL function the backend calls. A context that reports 4.5 but lacks one of them (a broken driver, or
// a getProcAddress that only resolves extensions) is refused here instead of crashing on first use. A new
// call in the backend belongs in this list.
// clang-format off
#define DERMIS_GL_FUNCTIONS(X) \
  X(ActiveTexture) X(AttachShader) X(BindBuffer) X(BindBufferBase) X(BindBufferRange) X(BindFramebuffer) \
  X(BindImageTexture) X(BindSampler) X(BindTexture) X(BindTextures) X(BindTextureUnit) X(BindVertexArray) X(BlendEquationi) \
  X(BlendEquationSeparatei) X(BlendFunci) X(BlendFuncSeparatei) X(CheckNamedFramebufferStatus) X(ClampColor) \
  X(ClearNamedFramebufferfv) X(ClipControl) X(ColorMaski) X(CompileShader) X(CompressedTextureSubImage2D) \
  X(CopyImageSubData) X(CopyNamedBufferSubData) X(CreateBuffers) X(CreateFramebuffers) X(CreateProgram) \
  X(CreateQueries) X(CreateSamplers) X(CreateShader) X(CreateTextures) X(CreateVertexArrays) X(CullFace) \
  X(DebugMessageCallback) X(DeleteBuffers) X(DeleteFramebuffers) X(DeleteProgram) X(DeleteQueries) \
  X(DeleteSamplers) X(DeleteShader) X(DeleteTextures) X(DeleteVertexArrays) X(DepthFunc) X(DepthMask) \
  X(DepthRangeIndexed) X(DetachShader) X(Disable) X(Disablei) X(DispatchCompute) \
  X(DrawArraysInstancedBaseInstance) X(DrawElementsInstancedBaseVertexBaseInstance) X(Enable) X(Enablei) \
  X(EnableVertexArrayAttrib) X(Finish) X(FrontFace) X(GetBooleani_v) X(GetBooleanv) \
  X(GetCompressedTextureImage) X(GetError) X(GetFloati_v) X(GetFloatv) X(GetGraphicsResetStatus) \
  X(GetInteger64i_v) X(GetIntegeri_v) X(GetIntegerv) X(GetNamedBufferSubData) X(GetPointerv) \
  X(GetProgramInfoLog) X(GetProgramiv) X(GetQueryiv) X(GetQueryObjectui64v) X(GetQueryObjectuiv) \
  X(GetShaderInfoLog) X(GetShaderiv) X(GetString) X(GetTextureImage) X(GetTextureLevelParameteriv) \
  X(GetTextureParameteriv) X(InvalidateNamedFramebufferData) X(IsEnabled) X(IsEnabledi) X(IsTexture) \
  X(LinkProgram) X(MemoryBarrier) X(NamedBufferStorage) X(NamedBufferSubData) X(NamedFramebufferDrawBuffer) \
  X(NamedFramebufferDrawBuffers) X(NamedFramebufferTexture) X(ObjectLabel) X(PixelStorei) X(PolygonMode) \
  X(PolygonOffset) X(ProvokingVertex) X(PopDebugGroup) X(PushDebugGroup) X(QueryCounter) X(SamplerParameterf) \
  X(SamplerParameterfv) X(SamplerParameteri) X(ScissorIndexed) X(ShaderSource) X(TextureStorage2D) \
  X(TextureSubImage2D) X(UseProgram) X(VertexArrayAttribBinding) X(VertexArrayAttribFormat) \
  X(VertexArrayAttribIFormat) X(VertexArrayBindingDivisor) X(VertexArrayElementBuffer) \
  X(VertexArrayVertexBuffer) X(ViewportIndexedf) X(ViewportIndexedfv)
// clang-format on

GLADapiproc loadFunction(void* userptr, const char* name) {
  // The host's loader returns void*; GL function pointers travel through it, as with every GL loader.
  return reinterpret_cast<GLADapiproc>((*static_cast<GetProcAddressFn*>(userptr))(name));
}

std::string missingFunctions(const GladGLContext& gl) {
  std::string missing;
#define DERMIS_GL_CHECK(name) \
  if (!gl.name) missing.append(missing.empty() ? "gl" : ", gl").append(#name);
  DERMIS_GL_FUNCTIONS(DERMIS_GL_CHECK)
#undef DERMIS_GL_CHECK
  return missing;
}

}  // namespace

Status loadGl(GladGLContext& gl, GetProcAddressFn getProcAddress) {
  if (!getProcAddress)
    return makeError(ErrorCode::InvalidArgument, MessageId::DeviceLoaderFailed,
                     "createDevice: GlDeviceDesc::getProcAddress is null");
  // glad reads GL_VERSION first; it fails when no context is current on this thread.
  if (!gladLoadGLContextUserPtr(&gl, &loadFunction, &getProcAddress))
    return makeError(ErrorCode::Unsupported, MessageId::DeviceLoaderFailed,
                     "createDevice: could not load OpenGL (is a GL context current on this thread?)");
  if (!gl.GetIntegerv || !gl.GetString)
    return makeError(ErrorCode::Unsupported, MessageId::DeviceLoaderFailed,
                     "createDevice: glGetIntegerv or glGetString did not load");

  // GL_MAJOR/MINOR_VERSION exist from 3.0 on; older contexts leave them 0 and fail the check below as well.
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 4 || (major == 4 && minor < 5)) {
    const GLubyte* version = gl.GetString(GL_VERSION);
    return makeError(ErrorCode::Unsupported, MessageId::DeviceVersionTooLow,
                     "createDevice: OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                         " found (\"" + (version ? reinterpret_cast<const char*>(version) : "?") +
                         "\"); Dermis needs OpenGL 4.5");
  }
  if (const std::string missing = missingFunctions(gl); !missing.empty())
    return makeError(ErrorCode::Unsupported, MessageId::DeviceLoaderFailed,
                     "createDevice: the OpenGL 4.5 context lacks " + missing);
  return okStatus();
}

}  // namespace dermis::rhi::gl
