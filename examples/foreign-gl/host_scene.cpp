#include "host_scene.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <array>

namespace foreign {
namespace {

GLADapiproc loadFunction(void*, const char* name) {
  return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name));
}

// Unit quads as triangle pairs in object space, each drawn with its own transform.
constexpr std::array<float, 12> kQuad = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 corner;
uniform mat4 transform;
out vec2 uv;
void main() {
  uv = corner * 0.5 + 0.5;
  gl_Position = transform * vec4(corner, 0.0, 1.0);
}
)";

// Linear colour, with a vertical gradient for the sky; the framebuffer encodes sRGB.
const char* kFragmentShader = R"(#version 330 core
in vec2 uv;
uniform vec4 color;
out vec4 fragment;
void main() { fragment = vec4(color.rgb * mix(1.0, 0.6, uv.y * color.a), 1.0); }
)";

}  // namespace

std::string HostContext::create(bool compatibility) {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay display = getPlatformDisplay
                           ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                           : EGL_NO_DISPLAY;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) {
    display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) return "no EGL display";
  }
  display_ = display;
  if (!eglBindAPI(EGL_OPENGL_API)) return "eglBindAPI(EGL_OPENGL_API) failed";
  // No window: any surface type will do (the default, EGL_WINDOW_BIT, matches nothing on surfaceless).
  const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE,
                                     EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count == 0) return "no EGL config";
  const EGLint contextAttributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,
      4,
      EGL_CONTEXT_MINOR_VERSION,
      5,
      EGL_CONTEXT_OPENGL_PROFILE_MASK,
      compatibility ? EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT : EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
      EGL_NONE};
  context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (!context_)
    return std::string("eglCreateContext (OpenGL 4.5 ") + (compatibility ? "compatibility" : "core") +
           ") failed";
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    return "eglMakeCurrent without a surface failed (EGL_KHR_surfaceless_context)";
  return {};
}

HostContext::~HostContext() {
  if (context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  if (display_) eglTerminate(display_);
}

void* HostContext::getProcAddress(const char* name) {
  return reinterpret_cast<void*>(eglGetProcAddress(name));
}

std::string HostScene::create(uint32_t size) {
  if (!gladLoadGLContextUserPtr(&gl_, &loadFunction, nullptr)) return "could not load OpenGL";
  size_ = size;
  const auto s = GLsizei(size);
  gl_.GenTextures(1, &color_);
  gl_.BindTexture(GL_TEXTURE_2D, color_);
  gl_.TexStorage2D(GL_TEXTURE_2D, 1, GL_SRGB8_ALPHA8, s, s);
  gl_.GenTextures(1, &depth_);
  gl_.BindTexture(GL_TEXTURE_2D, depth_);
  gl_.TexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, s, s);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  gl_.GenFramebuffers(1, &framebuffer_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return "host framebuffer incomplete";

  program_ = gl_.CreateProgram();
  for (auto [stage, source] : {std::pair{GLenum(GL_VERTEX_SHADER), kVertexShader},
                               std::pair{GLenum(GL_FRAGMENT_SHADER), kFragmentShader}}) {
    const GLuint shader = gl_.CreateShader(stage);
    gl_.ShaderSource(shader, 1, &source, nullptr);
    gl_.CompileShader(shader);
    gl_.AttachShader(program_, shader);
    gl_.DeleteShader(shader);
  }
  gl_.LinkProgram(program_);
  GLint linked = GL_FALSE;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &linked);
  if (!linked) return "host program did not link";
  transformLocation_ = gl_.GetUniformLocation(program_, "transform");
  colorLocation_ = gl_.GetUniformLocation(program_, "color");

  gl_.GenVertexArrays(1, &vertexArray_);
  gl_.BindVertexArray(vertexArray_);
  gl_.GenBuffers(1, &vertices_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vertices_);
  gl_.BufferData(GL_ARRAY_BUFFER, sizeof kQuad, kQuad.data(), GL_STATIC_DRAW);
  gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl_.EnableVertexAttribArray(0);
  return gl_.GetError() == GL_NO_ERROR ? std::string() : "GL error while creating the host scene";
}

HostScene::~HostScene() {
  if (!gl_.DeleteTextures) return;
  gl_.DeleteBuffers(1, &vertices_);
  gl_.DeleteVertexArrays(1, &vertexArray_);
  gl_.DeleteProgram(program_);
  gl_.DeleteFramebuffers(1, &framebuffer_);
  gl_.DeleteTextures(1, &color_);
  gl_.DeleteTextures(1, &depth_);
}

glm::mat4 HostScene::pillarTransform(const glm::vec3& lo, const glm::vec3& hi) {
  // A vertical quad a tenth of the box wide and taller than it, in front of it: seen from the camera (up and
  // to the right) it crosses the face left of the middle.
  const glm::vec3 center = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
  return glm::mat4(glm::vec4(0.1f * half.x, 0, 0, 0), glm::vec4(0, 1.5f * half.y, 0, 0),
                   glm::vec4(0, 0, 1, 0),
                   glm::vec4(center.x + 0.1f * half.x, center.y, hi.z + 0.2f * half.z, 1));
}

glm::ivec2 HostScene::pillarPixel(const glm::mat4& viewProjection, const glm::vec3& lo,
                                  const glm::vec3& hi) const {
  const glm::vec4 clip = viewProjection * pillarTransform(lo, hi) * glm::vec4(0, 0, 0, 1);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return glm::ivec2((ndc * 0.5f + 0.5f) * float(size_));
}

void HostScene::drawBefore(const glm::mat4& viewProjection, const glm::vec3& lo, const glm::vec3& hi) {
  // The host's own conventions: GL's default clip control (depth -1..1), a less-or-equal depth test, sRGB
  // writes on. Dermis changes clip control for its own draws and puts all of this back.
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl_.Viewport(0, 0, GLsizei(size_), GLsizei(size_));
  gl_.Enable(GL_FRAMEBUFFER_SRGB);
  gl_.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_.UseProgram(program_);
  gl_.BindVertexArray(vertexArray_);

  // Sky: a full-screen quad at the far plane, without depth writes.
  gl_.Disable(GL_DEPTH_TEST);
  const glm::mat4 identity(1.0f);
  gl_.UniformMatrix4fv(transformLocation_, 1, GL_FALSE, &identity[0][0]);
  gl_.Uniform4f(colorLocation_, 0.25f, 0.45f, 0.8f, 1.0f);
  gl_.DrawArrays(GL_TRIANGLES, 0, 6);

  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  // Floor: a large quad just under the box, seen from above.
  const glm::vec3 center = 0.5f * (lo + hi);
  const float extent = 4.0f * glm::length(hi - lo);
  const glm::mat4 floor =
      viewProjection * glm::mat4(glm::vec4(extent, 0, 0, 0), glm::vec4(0, 0, extent, 0),
                                 glm::vec4(0, 1, 0, 0),
                                 glm::vec4(center.x, lo.y - 0.02f * (hi.y - lo.y), center.z, 1));
  gl_.UniformMatrix4fv(transformLocation_, 1, GL_FALSE, &floor[0][0]);
  gl_.Uniform4f(colorLocation_, 0.3f, 0.3f, 0.28f, 0.0f);
  gl_.DrawArrays(GL_TRIANGLES, 0, 6);
  // Pillar: in front of the character's left (screen) side, hiding part of it from the depth test.
  const glm::mat4 pillar = viewProjection * pillarTransform(lo, hi);
  gl_.UniformMatrix4fv(transformLocation_, 1, GL_FALSE, &pillar[0][0]);
  gl_.Uniform4f(colorLocation_, 0.1f, 0.6f, 0.2f, 0.0f);
  gl_.DrawArrays(GL_TRIANGLES, 0, 6);
}

void HostScene::setCompatibilityState() {
  // Compatibility-only functions and enums: the loader is generated for the core profile.
  using AlphaFunc = void(GLAD_API_PTR*)(GLenum, GLfloat);
  using PolygonStipple = void(GLAD_API_PTR*)(const GLubyte*);
  const auto alphaFunc = reinterpret_cast<AlphaFunc>(HostContext::getProcAddress("glAlphaFunc"));
  const auto polygonStipple =
      reinterpret_cast<PolygonStipple>(HostContext::getProcAddress("glPolygonStipple"));
  alphaFunc(GL_GREATER, 0.5f);
  gl_.Enable(0x0BC0);  // GL_ALPHA_TEST
  std::vector<GLubyte> checkerboard(128);
  for (size_t i = 0; i < checkerboard.size(); ++i) checkerboard[i] = (i / 4) % 2 ? 0xAA : 0x55;
  polygonStipple(checkerboard.data());
  gl_.Enable(0x0B42);  // GL_POLYGON_STIPPLE
  gl_.ClampColor(0x891B /* GL_CLAMP_FRAGMENT_COLOR */, GL_TRUE);
}

void HostScene::clearStipple() {
  gl_.Disable(0x0B42);  // GL_POLYGON_STIPPLE
}

void HostScene::drawAfter() {
  // No re-binding: the program, vertex array, framebuffer, viewport and depth test are still the host's.
  const glm::mat4 corner(glm::vec4(0.1f, 0, 0, 0), glm::vec4(0, 0.1f, 0, 0), glm::vec4(0, 0, 1, 0),
                         glm::vec4(0.85f, 0.85f, -1.0f, 1));
  gl_.UniformMatrix4fv(transformLocation_, 1, GL_FALSE, &corner[0][0]);
  gl_.Uniform4f(colorLocation_, 1.0f, 0.85f, 0.1f, 0.0f);
  gl_.DrawArrays(GL_TRIANGLES, 0, 6);
}

std::vector<uint8_t> HostScene::readColor() const {
  std::vector<uint8_t> pixels(size_t(size_) * size_ * 4);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, GLsizei(size_), GLsizei(size_), GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

}  // namespace foreign
