#include "presenter.h"

#include <glad/gl.h>

#include <algorithm>
#include <string>

#include "present_shaders.h"

namespace dermis::view {
namespace {

GLADapiproc loadFunction(void* userptr, const char* name) {
  return reinterpret_cast<GLADapiproc>((*static_cast<rhi::gl::GetProcAddressFn*>(userptr))(name));
}

Error glError(std::string message) {
  return makeError(ErrorCode::ShaderCompile, MessageId::RendererShader, "dermis-view presenter: " + message);
}

// The shared presenter shader's GLSL text (examples/view/shaders).
Result<GLuint> compile(const GladGLContext& gl, GLenum stage, const char* name) {
  const dermis::shaders::EmbeddedShader* embedded = shaders::find(name);
  if (!embedded) return glError(std::string("no embedded shader ") + name);
  const char* source = embedded->text;
  const GLuint shader = gl.CreateShader(stage);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  char log[1024] = {};
  gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
  gl.DeleteShader(shader);
  return glError(std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log);
}

bool isSingleChannel(rhi::Format format) {
  return rhi::formatInfo(format).channels == 1;
}

}  // namespace

Result<std::unique_ptr<Presenter>> Presenter::create(rhi::gl::GetProcAddressFn getProcAddress) {
  std::unique_ptr<Presenter> presenter(new Presenter());
  presenter->gl_ = std::make_unique<GladGLContext>();
  if (!gladLoadGLContextUserPtr(presenter->gl_.get(), &loadFunction, &getProcAddress))
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceLoaderFailed,
                     "dermis-view presenter: could not load OpenGL on the window's context");
  const GladGLContext& gl = *presenter->gl_;

  DERMIS_ASSIGN_OR_RETURN(GLuint vertex, compile(gl, GL_VERTEX_SHADER, "present.vert"));
  Result<GLuint> fragment = compile(gl, GL_FRAGMENT_SHADER, "present.frag");
  if (!fragment.ok()) {
    gl.DeleteShader(vertex);
    return fragment.error();
  }
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vertex);
  gl.AttachShader(program, fragment.value());
  gl.LinkProgram(program);
  gl.DeleteShader(vertex);
  gl.DeleteShader(fragment.value());
  // Owned from here: the destructor deletes whatever was created.
  presenter->program_ = program;
  GLint linked = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[1024] = {};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    return glError(std::string("link: ") + log);
  }
  presenter->greyLocation_ = gl.GetUniformLocation(program, "grey");
  presenter->scaleLocation_ = gl.GetUniformLocation(program, "scale");

  gl.CreateVertexArrays(1, &presenter->vertexArray_);
  // Its own sampler, so the device's textures are read with linear filtering and no depth comparison
  // whatever their own parameters say, and with no mip chain required.
  gl.CreateSamplers(1, &presenter->sampler_);
  gl.SamplerParameteri(presenter->sampler_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.SamplerParameteri(presenter->sampler_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.SamplerParameteri(presenter->sampler_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.SamplerParameteri(presenter->sampler_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.SamplerParameteri(presenter->sampler_, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  return presenter;
}

Presenter::~Presenter() {
  if (!gl_ || !gl_->DeleteProgram) return;
  gl_->DeleteSamplers(1, &sampler_);
  gl_->DeleteVertexArrays(1, &vertexArray_);
  gl_->DeleteProgram(program_);
}

void Presenter::draw(const PresentSource& source, uint32_t windowWidth, uint32_t windowHeight) {
  const GladGLContext& gl = *gl_;
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.Disable(GL_FRAMEBUFFER_SRGB);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_SCISSOR_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.Viewport(0, 0, GLsizei(windowWidth), GLsizei(windowHeight));
  gl.ClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  if (source.glTexture == 0 || source.width == 0 || source.height == 0) return;

  // The largest rectangle of the source's aspect ratio that fits the window, centred.
  const float fit =
      std::min(float(windowWidth) / float(source.width), float(windowHeight) / float(source.height));
  const auto width = GLsizei(float(source.width) * fit + 0.5f);
  const auto height = GLsizei(float(source.height) * fit + 0.5f);
  gl.Viewport((GLint(windowWidth) - width) / 2, (GLint(windowHeight) - height) / 2, width, height);

  gl.UseProgram(program_);
  gl.ProgramUniform1i(program_, greyLocation_, isSingleChannel(source.format) ? 1 : 0);
  gl.ProgramUniform1f(program_, scaleLocation_, source.scale);
  gl.BindVertexArray(vertexArray_);
  gl.BindTextureUnit(0, source.glTexture);
  gl.BindSampler(0, sampler_);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

std::vector<uint8_t> Presenter::readPixels(uint32_t width, uint32_t height) const {
  const GladGLContext& gl = *gl_;
  std::vector<uint8_t> pixels(size_t(width) * height * 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, GLsizei(width), GLsizei(height), GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

}  // namespace dermis::view
