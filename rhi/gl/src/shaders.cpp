// Shaders: GLSL 450 compiled per stage; failures name the shader and the files of its #line-marked parts.
#include <algorithm>
#include <string>

#include "gl_device_impl.h"
#include "gl_util.h"
#include "shader_log.h"

namespace dermis::rhi::gl {
namespace {

GLenum shaderType(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex:
      return GL_VERTEX_SHADER;
    case ShaderStage::Fragment:
      return GL_FRAGMENT_SHADER;
    case ShaderStage::Compute:
      return GL_COMPUTE_SHADER;
  }
  return GL_VERTEX_SHADER;
}

std::string shaderInfoLog(const GladGLContext& gl, GLuint shader) {
  GLint length = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(size_t(std::max(length, 1)), '\0');
  GLsizei written = 0;
  gl.GetShaderInfoLog(shader, GLsizei(log.size()), &written, log.data());
  log.resize(size_t(written));
  return log;
}

}  // namespace

Result<ShaderHandle> GlDevice::createShader(const ShaderDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string name = desc.name.empty() ? std::string("(unnamed)") : desc.name;
  const std::string what = std::string(shaderStageName(desc.stage)) + " shader " + name;
  if (desc.glsl.empty())
    return makeError(
        ErrorCode::InvalidArgument, MessageId::ShaderEmpty,
        "createShader: " + what + " has no GLSL source (the OpenGL backend compiles GLSL, not SPIR-V)");

  GlShader shader{gl_.CreateShader(shaderType(desc.stage)), desc.stage, name};
  const GLchar* source = desc.glsl.c_str();
  const GLint length = GLint(desc.glsl.size());
  gl_.ShaderSource(shader.name, 1, &source, &length);
  gl_.CompileShader(shader.name);
  GLint compiled = GL_FALSE;
  gl_.GetShaderiv(shader.name, GL_COMPILE_STATUS, &compiled);
  if (!compiled) {
    const std::string log = shaderInfoLog(gl_, shader.name);
    gl_.DeleteShader(shader.name);
    // Prefix each translated line with the shader, so a message reads
    // "texture_light.frag: include/dermis/lights.glsl:17: error: ...".
    std::string message = what + " failed to compile";
    const std::string translated = translateShaderLog(log, desc.sourceFiles, name);
    for (size_t start = 0; start < translated.size();) {
      const size_t end = std::min(translated.find('\n', start), translated.size());
      message.append("\n").append(name).append(": ").append(translated, start, end - start);
      start = end + 1;
    }
    message.append("\nraw log:\n").append(log);
    return makeError(ErrorCode::ShaderCompile, MessageId::ShaderCompileFailed, std::move(message));
  }
  labelObject(gl_, GL_SHADER, shader.name, name);
  return shaders_.insert(std::move(shader));
}

void GlDevice::destroy(ShaderHandle handle) {
  if (handle.isNull() || lost_) return;
  GlShader shader;
  if (!shaders_.erase(handle, &shader)) return reportStale("shader", shaders_.wasIssued(handle));
  gl_.DeleteShader(shader.name);
}

}  // namespace dermis::rhi::gl
