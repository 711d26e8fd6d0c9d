// A host's GL context around Dermis: every piece of state a host can set is set to a non-default value, a
// whole Dermis frame runs (device and renderer creation, resource uploads, recordFrame + submit into the
// host's own imported textures, a readback), and the full state snapshot must come back identical. The same
// frame rendered on a clean context must match pixel for pixel, so no host state leaks into Dermis's
// rendering either. Every test runs on a core and on a compatibility-profile context; on the latter the host
// also sets the compatibility profile's own state (fixed-function lighting, fog, texturing, alpha test,
// stipples, colour clamping, unit LOD bias, pixel transfer), which must neither change the image nor stay
// changed.
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/integrations/gl_host.h"
#include "dermis/integrations/gl_state.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/gl/gl_device.h"
#include "dermis/rhi/owned.h"

namespace dermis {
namespace egl {
// Names the parameter in test listings ("GetParam() = compatibility").
void PrintTo(GlProfile profile, std::ostream* out) {
  *out << (profile == GlProfile::Core ? "core" : "compatibility");
}
}  // namespace egl

namespace {

#define ASSERT_OK(expr)                                                    \
  do {                                                                     \
    const auto& dermis_result_ = (expr);                                   \
    ASSERT_TRUE(dermis_result_.ok()) << dermis_result_.error().describe(); \
  } while (0)

constexpr uint32_t kSize = 128;

GLADapiproc loadFunction(void*, const char* name) {
  return reinterpret_cast<GLADapiproc>(egl::HeadlessContext::getProcAddress(name));
}

// What the host made before handing its context to Dermis: objects of every kind, and its own colour and
// depth textures for Dermis's frame.
struct HostObjects {
  std::array<GLuint, 8> buffers{};
  std::array<GLuint, 4> textures{};
  GLuint cube = 0, colorTarget = 0, depthTarget = 0;
  std::array<GLuint, 2> samplers{};
  std::array<GLuint, 2> framebuffers{};
  GLuint vertexArray = 0, program = 0, pipeline = 0, renderbuffer = 0, feedback = 0;
};

GLuint linkedProgram(const GladGLContext& gl) {
  const char* vs = "#version 450\nlayout(location = 0) in vec4 p;\nvoid main() { gl_Position = p; }\n";
  const char* fs = "#version 450\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  const GLuint program = gl.CreateProgram();
  for (auto [stage, source] :
       {std::pair{GLenum(GL_VERTEX_SHADER), vs}, std::pair{GLenum(GL_FRAGMENT_SHADER), fs}}) {
    const GLuint shader = gl.CreateShader(stage);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    gl.AttachShader(program, shader);
    gl.DeleteShader(shader);
  }
  gl.LinkProgram(program);
  return program;
}

HostObjects createHostObjects(const GladGLContext& gl) {
  HostObjects o;
  gl.CreateBuffers(GLsizei(o.buffers.size()), o.buffers.data());
  for (GLuint b : o.buffers) gl.NamedBufferStorage(b, 4096, nullptr, GL_DYNAMIC_STORAGE_BIT);
  gl.CreateTextures(GL_TEXTURE_2D, GLsizei(o.textures.size()), o.textures.data());
  for (GLuint t : o.textures) gl.TextureStorage2D(t, 1, GL_RGBA8, 4, 4);
  gl.CreateTextures(GL_TEXTURE_CUBE_MAP, 1, &o.cube);
  gl.TextureStorage2D(o.cube, 1, GL_RGBA8, 4, 4);
  gl.CreateTextures(GL_TEXTURE_2D, 1, &o.colorTarget);
  gl.TextureStorage2D(o.colorTarget, 1, GL_RGBA16F, kSize, kSize);
  gl.CreateTextures(GL_TEXTURE_2D, 1, &o.depthTarget);
  gl.TextureStorage2D(o.depthTarget, 1, GL_DEPTH_COMPONENT32F, kSize, kSize);
  gl.CreateSamplers(GLsizei(o.samplers.size()), o.samplers.data());
  gl.CreateFramebuffers(GLsizei(o.framebuffers.size()), o.framebuffers.data());
  for (size_t i = 0; i < o.framebuffers.size(); ++i) {
    gl.NamedFramebufferTexture(o.framebuffers[i], GL_COLOR_ATTACHMENT0, o.textures[i], 0);
    gl.NamedFramebufferTexture(o.framebuffers[i], GL_COLOR_ATTACHMENT1, o.textures[i + 2], 0);
  }
  const std::array<GLenum, 2> drawBuffers = {GL_NONE, GL_COLOR_ATTACHMENT1};
  gl.NamedFramebufferDrawBuffers(o.framebuffers[0], 2, drawBuffers.data());
  gl.NamedFramebufferReadBuffer(o.framebuffers[1], GL_COLOR_ATTACHMENT1);
  gl.CreateVertexArrays(1, &o.vertexArray);
  gl.VertexArrayElementBuffer(o.vertexArray, o.buffers[5]);
  gl.VertexArrayVertexBuffer(o.vertexArray, 2, o.buffers[6], 64, 32);
  gl.EnableVertexArrayAttrib(o.vertexArray, 0);
  o.program = linkedProgram(gl);
  gl.CreateProgramPipelines(1, &o.pipeline);
  gl.CreateRenderbuffers(1, &o.renderbuffer);
  gl.CreateTransformFeedbacks(1, &o.feedback);
  return o;
}

void deleteHostObjects(const GladGLContext& gl, const HostObjects& o) {
  // Program and pipeline unbound first, in this order. Mesa (22.3) skips glBindProgramPipeline(0) while a
  // glUseProgram program is current (its "same pipeline" early-out compares with that program's pipeline
  // name, 0), so glDeleteProgramPipelines on the bound pipeline leaves it referenced as the current pipeline,
  // and it leaks when the context is destroyed (LeakSanitizer: 192 bytes from glCreateProgramPipelines).
  gl.UseProgram(0);
  gl.BindProgramPipeline(0);
  gl.DeleteBuffers(GLsizei(o.buffers.size()), o.buffers.data());
  gl.DeleteTextures(GLsizei(o.textures.size()), o.textures.data());
  for (GLuint t : {o.cube, o.colorTarget, o.depthTarget}) gl.DeleteTextures(1, &t);
  gl.DeleteSamplers(GLsizei(o.samplers.size()), o.samplers.data());
  gl.DeleteFramebuffers(GLsizei(o.framebuffers.size()), o.framebuffers.data());
  gl.DeleteVertexArrays(1, &o.vertexArray);
  gl.DeleteProgram(o.program);
  gl.DeleteProgramPipelines(1, &o.pipeline);
  gl.DeleteRenderbuffers(1, &o.renderbuffer);
  gl.DeleteTransformFeedbacks(1, &o.feedback);
}

GLint limit(const GladGLContext& gl, GLenum name) {
  GLint value = 0;
  gl.GetIntegerv(name, &value);
  return value;
}

// The compatibility-only calls the test makes (the loader is generated for the core profile), with the
// enums they take (values from the Khronos registry).
struct CompatibilityCalls {
  void(GLAD_API_PTR* AlphaFunc)(GLenum, GLfloat) = nullptr;
  void(GLAD_API_PTR* PolygonStipple)(const GLubyte*) = nullptr;
  void(GLAD_API_PTR* LineStipple)(GLint, GLushort) = nullptr;
  void(GLAD_API_PTR* TexEnvf)(GLenum, GLenum, GLfloat) = nullptr;
  void(GLAD_API_PTR* TexEnvi)(GLenum, GLenum, GLint) = nullptr;
  void(GLAD_API_PTR* PixelTransferf)(GLenum, GLfloat) = nullptr;
  void(GLAD_API_PTR* ShadeModel)(GLenum) = nullptr;
  void(GLAD_API_PTR* Fogf)(GLenum, GLfloat) = nullptr;
  void(GLAD_API_PTR* Fogfv)(GLenum, const GLfloat*) = nullptr;
  void(GLAD_API_PTR* LightModelfv)(GLenum, const GLfloat*) = nullptr;
  void(GLAD_API_PTR* Color4f)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
  void(GLAD_API_PTR* MatrixMode)(GLenum) = nullptr;

  bool load() {
    auto get = [](auto& function, const char* name) {
      function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(
          egl::HeadlessContext::getProcAddress(name));
      return function != nullptr;
    };
    return get(AlphaFunc, "glAlphaFunc") && get(PolygonStipple, "glPolygonStipple") &&
           get(LineStipple, "glLineStipple") && get(TexEnvf, "glTexEnvf") && get(TexEnvi, "glTexEnvi") &&
           get(PixelTransferf, "glPixelTransferf") && get(ShadeModel, "glShadeModel") &&
           get(Fogf, "glFogf") && get(Fogfv, "glFogfv") && get(LightModelfv, "glLightModelfv") &&
           get(Color4f, "glColor4f") && get(MatrixMode, "glMatrixMode");
  }
};

// State the compatibility profile adds, away from its default: what still applies to GLSL programs (alpha
// test, stipples, point smoothing, colour clamping, the units' LOD bias, pixel transfer) and what shaders
// replace (lighting, colour material, fog, colour sum, texturing enables and environments, shade model).
void setCompatibilityHostState(const GladGLContext& gl, const CompatibilityCalls& compat) {
  gl.Enable(0x0BC0);                   // GL_ALPHA_TEST
  compat.AlphaFunc(GL_LESS, 0.25f);    // passes only nearly transparent fragments
  std::array<GLubyte, 128> stipple{};  // 32x32 bits: a checkerboard
  for (size_t row = 0; row < 32; ++row)
    for (size_t byte = 0; byte < 4; ++byte) stipple[row * 4 + byte] = row % 2 ? 0xAA : 0x55;
  compat.PolygonStipple(stipple.data());
  gl.Enable(0x0B42);  // GL_POLYGON_STIPPLE
  compat.LineStipple(3, 0xF0F0);
  gl.Enable(0x0B24);  // GL_LINE_STIPPLE
  gl.Enable(0x0B10);  // GL_POINT_SMOOTH
  gl.Enable(GL_POLYGON_SMOOTH);
  gl.ClampColor(0x891B, GL_TRUE);   // GL_CLAMP_FRAGMENT_COLOR: would clamp the HDR light
  gl.ClampColor(0x891A, GL_FALSE);  // GL_CLAMP_VERTEX_COLOR
  // GL_MAP_COLOR with the default one-entry maps turns every uploaded and read-back colour to 0.
  compat.PixelTransferf(0x0D10, 1.0f);
  compat.PixelTransferf(0x0D14, 0.5f);   // GL_RED_SCALE
  compat.PixelTransferf(0x0D19, 0.25f);  // GL_GREEN_BIAS
  compat.PixelTransferf(0x0D1E, 0.5f);   // GL_DEPTH_SCALE
  for (GLenum capability : {0x0B50u /* GL_LIGHTING */, 0x4000u /* GL_LIGHT0 */, 0x0B60u /* GL_FOG */,
                            0x0B57u /* GL_COLOR_MATERIAL */, 0x0BA1u /* GL_NORMALIZE */,
                            0x8458u /* GL_COLOR_SUM */, 0x8643u /* GL_VERTEX_PROGRAM_TWO_SIDE */})
    gl.Enable(capability);
  compat.Fogf(0x0B65, GLfloat(0x2601));  // GL_FOG_MODE GL_LINEAR
  compat.Fogf(0x0B62, 5.0f);             // GL_FOG_DENSITY
  const GLfloat red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  compat.Fogfv(0x0B66, red);         // GL_FOG_COLOR
  compat.LightModelfv(0x0B53, red);  // GL_LIGHT_MODEL_AMBIENT
  compat.ShadeModel(0x1D00);         // GL_FLAT
  compat.Color4f(0.2f, 0.3f, 0.4f, 0.5f);
  compat.MatrixMode(0x1702);  // GL_TEXTURE
  GLint active = 0;
  gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  for (GLint unit = 0; unit < limit(gl, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS); ++unit) {
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    compat.TexEnvf(0x8500, GL_TEXTURE_LOD_BIAS, 2.5f);  // GL_TEXTURE_FILTER_CONTROL
    if (unit >= limit(gl, 0x84E2 /* GL_MAX_TEXTURE_UNITS */)) continue;
    gl.Enable(GL_TEXTURE_2D);
    compat.TexEnvi(0x2300, 0x2200, 0x1E01);  // GL_TEXTURE_ENV_MODE GL_REPLACE
  }
  gl.ActiveTexture(GLenum(active));
}

// Every piece of state the snapshot reads, away from its default.
void setHostState(const GladGLContext& gl, const HostObjects& o) {
  const auto& b = o.buffers;
  const GLint uniformAlign = limit(gl, GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT);
  const GLint storageAlign = limit(gl, GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT);
  for (GLint i = 0; i < limit(gl, GL_MAX_UNIFORM_BUFFER_BINDINGS); ++i) {
    if (i % 3 == 2) continue;  // some stay unbound
    if (i % 3 == 0)
      gl.BindBufferRange(GL_UNIFORM_BUFFER, GLuint(i), b[size_t(i) % 8], uniformAlign * (i % 2), 64);
    else
      gl.BindBufferBase(GL_UNIFORM_BUFFER, GLuint(i), b[size_t(i) % 8]);
  }
  for (GLint i = 0; i < limit(gl, GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS); ++i)
    gl.BindBufferRange(GL_SHADER_STORAGE_BUFFER, GLuint(i), b[size_t(i + 3) % 8], storageAlign * (i % 3),
                       128);
  gl.BindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, b[3]);
  gl.BindTransformFeedback(GL_TRANSFORM_FEEDBACK, o.feedback);
  gl.BindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 1, b[4], 0, 256);
  gl.BindBuffer(GL_ARRAY_BUFFER, b[0]);
  gl.BindBuffer(GL_UNIFORM_BUFFER, b[1]);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, b[2]);
  gl.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, b[7]);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, b[3]);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, b[4]);
  gl.BindBuffer(GL_COPY_READ_BUFFER, b[5]);
  gl.BindBuffer(GL_COPY_WRITE_BUFFER, b[6]);
  gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, b[7]);
  gl.BindBuffer(GL_DISPATCH_INDIRECT_BUFFER, b[0]);
  gl.BindBuffer(GL_QUERY_BUFFER, b[1]);

  gl.UseProgram(o.program);
  gl.BindProgramPipeline(o.pipeline);
  gl.BindVertexArray(o.vertexArray);
  gl.BindRenderbuffer(GL_RENDERBUFFER, o.renderbuffer);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, o.framebuffers[0]);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, o.framebuffers[1]);

  for (GLint unit = 0; unit < limit(gl, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS); ++unit) {
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    if (unit % 4 != 3) gl.BindTexture(GL_TEXTURE_2D, o.textures[size_t(unit) % 4]);
    if (unit % 2 == 0) gl.BindTexture(GL_TEXTURE_CUBE_MAP, o.cube);
    if (unit % 5 != 4) gl.BindSampler(GLuint(unit), o.samplers[size_t(unit) % 2]);
  }
  gl.ActiveTexture(GL_TEXTURE5);
  for (GLint unit = 0; unit < limit(gl, GL_MAX_IMAGE_UNITS); ++unit)
    gl.BindImageTexture(GLuint(unit), o.textures[size_t(unit) % 4], 0, GL_FALSE, 0,
                        unit % 2 ? GL_READ_ONLY : GL_WRITE_ONLY, GL_RGBA8);

  for (GLint i = 0; i < limit(gl, GL_MAX_DRAW_BUFFERS); ++i) {
    if (i % 2 == 0) gl.Enablei(GL_BLEND, GLuint(i));
    gl.BlendFuncSeparatei(GLuint(i), GL_SRC_COLOR, GLenum(i % 2 ? GL_DST_ALPHA : GL_ONE_MINUS_SRC_ALPHA),
                          GL_CONSTANT_COLOR, GL_ZERO);
    gl.BlendEquationSeparatei(GLuint(i), GL_FUNC_SUBTRACT, GLenum(i % 2 ? GL_MAX : GL_FUNC_REVERSE_SUBTRACT));
    gl.ColorMaski(GLuint(i), i % 2 == 0, GL_FALSE, GL_TRUE, i % 3 == 0);
  }
  gl.BlendColor(0.1f, 0.2f, 0.3f, 0.4f);
  gl.Enable(GL_COLOR_LOGIC_OP);
  gl.LogicOp(GL_XOR);

  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GEQUAL);
  gl.DepthMask(GL_FALSE);
  gl.ClearDepth(0.25);
  gl.Enable(GL_STENCIL_TEST);
  gl.StencilFuncSeparate(GL_FRONT, GL_LESS, 3, 0x0F);
  gl.StencilFuncSeparate(GL_BACK, GL_GREATER, 5, 0xF0);
  gl.StencilOpSeparate(GL_FRONT, GL_INCR, GL_DECR, GL_INVERT);
  gl.StencilOpSeparate(GL_BACK, GL_REPLACE, GL_INCR_WRAP, GL_DECR_WRAP);
  gl.StencilMaskSeparate(GL_FRONT, 0x3C);
  gl.StencilMaskSeparate(GL_BACK, 0xC3);
  gl.ClearStencil(7);

  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_FRONT_AND_BACK);
  gl.FrontFace(GL_CW);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.Enable(GL_POLYGON_OFFSET_LINE);
  gl.PolygonOffset(1.5f, 2.5f);
  gl.PointSize(3.0f);
  gl.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
  gl.Enable(GL_PRIMITIVE_RESTART);
  gl.Enable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
  gl.PrimitiveRestartIndex(77);
  gl.PatchParameteri(GL_PATCH_VERTICES, 4);
  gl.ClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  gl.Enable(GL_DEPTH_CLAMP);
  gl.Enable(GL_FRAMEBUFFER_SRGB);
  gl.Enable(GL_RASTERIZER_DISCARD);
  gl.Enable(GL_CLIP_DISTANCE0);
  gl.Enable(GL_CLIP_DISTANCE5);
  gl.Enable(GL_PROGRAM_POINT_SIZE);
  gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  gl.Enable(GL_LINE_SMOOTH);
  gl.Disable(GL_DITHER);
  gl.Disable(GL_MULTISAMPLE);
  gl.Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  gl.Enable(GL_SAMPLE_ALPHA_TO_ONE);
  gl.Enable(GL_SAMPLE_COVERAGE);
  gl.SampleCoverage(0.5f, GL_TRUE);
  gl.Enable(GL_SAMPLE_MASK);
  gl.SampleMaski(0, 0x5);
  gl.Enable(GL_SAMPLE_SHADING);
  gl.MinSampleShading(0.5f);
  gl.Hint(GL_FRAGMENT_SHADER_DERIVATIVE_HINT, GL_NICEST);
  gl.Hint(GL_LINE_SMOOTH_HINT, GL_FASTEST);

  const GLint viewports = limit(gl, GL_MAX_VIEWPORTS);
  for (GLint i = 0; i < viewports; ++i) {
    gl.ViewportIndexedf(GLuint(i), 3.0f + float(i), 4.0f, 50.0f, 60.0f + float(i));
    gl.DepthRangeIndexed(GLuint(i), 0.1 + 0.01 * i, 0.9);
    gl.ScissorIndexed(GLuint(i), 5 + i, 6, 70, 80);
    if (i % 2 == 0) gl.Enablei(GL_SCISSOR_TEST, GLuint(i));
  }
  gl.ClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  gl.ClampColor(GL_CLAMP_READ_COLOR, GL_TRUE);

  const std::array<std::pair<GLenum, GLint>, 24> store = {{
      {GL_PACK_SWAP_BYTES, 1},
      {GL_PACK_LSB_FIRST, 1},
      {GL_PACK_ROW_LENGTH, 7},
      {GL_PACK_IMAGE_HEIGHT, 3},
      {GL_PACK_SKIP_ROWS, 1},
      {GL_PACK_SKIP_PIXELS, 2},
      {GL_PACK_SKIP_IMAGES, 1},
      {GL_PACK_ALIGNMENT, 2},
      {GL_PACK_COMPRESSED_BLOCK_WIDTH, 4},
      {GL_PACK_COMPRESSED_BLOCK_HEIGHT, 4},
      {GL_PACK_COMPRESSED_BLOCK_DEPTH, 1},
      {GL_PACK_COMPRESSED_BLOCK_SIZE, 16},
      {GL_UNPACK_SWAP_BYTES, 1},
      {GL_UNPACK_LSB_FIRST, 1},
      {GL_UNPACK_ROW_LENGTH, 9},
      {GL_UNPACK_IMAGE_HEIGHT, 5},
      {GL_UNPACK_SKIP_ROWS, 3},
      {GL_UNPACK_SKIP_PIXELS, 1},
      {GL_UNPACK_SKIP_IMAGES, 2},
      {GL_UNPACK_ALIGNMENT, 8},
      {GL_UNPACK_COMPRESSED_BLOCK_WIDTH, 4},
      {GL_UNPACK_COMPRESSED_BLOCK_HEIGHT, 4},
      {GL_UNPACK_COMPRESSED_BLOCK_DEPTH, 1},
      {GL_UNPACK_COMPRESSED_BLOCK_SIZE, 16},
  }};
  for (auto [name, value] : store) gl.PixelStorei(name, value);

  // The host's debug output is on (the device's debug callback chains to it), with two groups open.
  gl.Enable(GL_DEBUG_OUTPUT);
  gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  gl.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, -1, "host frame");
  gl.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 2, -1, "host pass");
}

// Back to what a fresh context has, so the host can delete its objects and the context is reusable.
void popHostGroups(const GladGLContext& gl) {
  gl.PopDebugGroup();
  gl.PopDebugGroup();
}

Camera frameCamera(const ControlMesh& cage) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : cage.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 center = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo);
  const float fovY = glm::radians(30.0f);
  const float distance = radius / std::sin(0.5f * fovY) * 1.05f;
  Camera camera;
  camera.position = center + glm::normalize(glm::vec3(0.3f, 0.12f, 1.0f)) * distance;
  camera.view = glm::lookAt(camera.position, center, glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(fovY, 1.0f, distance * 0.05f, distance * 3.0f);
  return camera;
}

CharacterDesc headCharacter() {
  CharacterDesc c;
  c.name = "default-head";
  c.cage = makeDefaultHeadCage();
  c.material = makeDefaultHeadMaterial(64);
  c.subdivision.level = 1;
  c.lightTextureWidth = c.lightTextureHeight = 256;
  return c;
}

// Everything a host does with Dermis in a frame, touching each kind of GL call: a renderer and a character
// (buffer and texture creation and uploads), a whole frame with shadows, dilation and compute blur into
// `target`, a readback, and one more upload and destruction. Returns the frame's colour.
void renderFrame(rhi::Device& device, const FrameTarget& target, TexturePixels& out) {
  auto renderer = Renderer::create(device);
  ASSERT_OK(renderer);
  const CharacterDesc character = headCharacter();
  auto id = renderer.value()->addCharacter(character);
  ASSERT_OK(id);
  RenderSettings settings;
  settings.shadowMapSize = 256;
  auto list = device.createCommandList();
  ASSERT_OK(list);
  ASSERT_OK(renderer.value()->recordFrame(*list.value(), frameCamera(character.cage), makeDefaultLights(),
                                          settings, target));
  ASSERT_OK(device.submit(*list.value()));
  auto pixels = readTexture(device, target.color, kSize, kSize, target.colorFormat);
  ASSERT_OK(pixels);
  out = std::move(pixels).value();

  const std::vector<std::byte> texels(4 * 4 * 4, std::byte{0x7F});
  auto texture = rhi::own(
      device, device.createTexture({4, 4, 1, rhi::Format::RGBA8, rhi::TextureUsage::Sampled, "late upload"}));
  ASSERT_OK(texture);
  ASSERT_OK(device.writeTexture(texture.value().get(), 0, texels));
  auto buffer = rhi::own(device, device.createBuffer({256, rhi::BufferUsage::Storage, "late buffer"}, {}));
  ASSERT_OK(buffer);
  ASSERT_OK(device.writeBuffer(buffer.value().get(), 16, std::span(texels).first(32)));
  ASSERT_OK(device.waitIdle());
}

class HostState : public ::testing::TestWithParam<egl::GlProfile> {
 protected:
  void SetUp() override {
    egl::HeadlessContextDesc desc;
    desc.profile = GetParam();
    auto context = egl::HeadlessContext::create(desc);
    ASSERT_OK(context);
    context_ = std::move(context).value();
    gl_ = std::make_unique<GladGLContext>();
    ASSERT_TRUE(gladLoadGLContextUserPtr(gl_.get(), &loadFunction, nullptr));
    GLint profile = 0;
    gl_->GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    ASSERT_EQ(profile, compatibility() ? GL_CONTEXT_COMPATIBILITY_PROFILE_BIT : GL_CONTEXT_CORE_PROFILE_BIT)
        << context_->description();
    if (compatibility()) {
      ASSERT_TRUE(compat_.load());
    }
    auto reader = gl::GlStateReader::create(&egl::HeadlessContext::getProcAddress);
    ASSERT_OK(reader);
    reader_ = std::make_unique<gl::GlStateReader>(std::move(reader).value());
  }

  bool compatibility() const { return GetParam() == egl::GlProfile::Compatibility; }

  std::unique_ptr<egl::HeadlessContext> context_;
  CompatibilityCalls compat_;
  std::unique_ptr<GladGLContext> gl_;
  std::unique_ptr<gl::GlStateReader> reader_;
};

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += "  " + line + "\n";
  return text;
}

TEST_P(HostState, WholeFrameLeavesEveryHostStateAsItWas) {
  // The reference: the same frame on a fresh context with Dermis's own targets.
  TexturePixels clean;
  {
    auto headless = test::createCheckedGlDevice();
    ASSERT_OK(headless);
    rhi::Device& device = *headless.value().device;
    auto color =
        rhi::own(device, device.createTexture({kSize, kSize, 1, rhi::Format::RGBA16F,
                                               rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled |
                                                   rhi::TextureUsage::CopySrc,
                                               "clean.color"}));
    ASSERT_OK(color);
    auto depth = rhi::own(device, device.createTexture({kSize, kSize, 1, rhi::Format::D32F,
                                                        rhi::TextureUsage::DepthTarget, "clean.depth"}));
    ASSERT_OK(depth);
    renderFrame(device, {color.value().get(), rhi::Format::RGBA16F, depth.value().get(), kSize, kSize},
                clean);
    if (HasFatalFailure()) return;
    EXPECT_EQ(rhi::gl::debugErrorCount(device), 0u);
  }
  ASSERT_OK(context_->makeCurrent());

  const HostObjects host = createHostObjects(*gl_);
  // The compatibility state first: glPolygonStipple reads through the pixel unpack state setHostState sets.
  if (compatibility()) setCompatibilityHostState(*gl_, compat_);
  setHostState(*gl_, host);
  if (compatibility()) gl_->PolygonMode(GL_BACK, GL_POINT);  // faces apart: only compatibility allows it
  ASSERT_EQ(gl_->GetError(), GLenum(GL_NO_ERROR)) << "the test's own state setup is invalid";
  const gl::GlStateSnapshot before = reader_->read();
  ASSERT_GT(before.size(), 500u);
  std::printf("[ state    ] %zu snapshot entries\n", before.size());

  TexturePixels hosted;
  {
    rhi::gl::GlDeviceDesc desc;
    desc.getProcAddress = &egl::HeadlessContext::getProcAddress;
    auto device = rhi::gl::createDevice(desc);
    ASSERT_OK(device);
    auto target = gl::HostFrameTarget::import(
        *device.value(), {host.colorTarget, rhi::Format::RGBA16F, host.depthTarget, kSize, kSize});
    ASSERT_OK(target);
    renderFrame(*device.value(), target.value().frameTarget(true), hosted);
    if (HasFatalFailure()) return;
    EXPECT_EQ(rhi::gl::debugErrorCount(*device.value()), 0u);

    const std::vector<std::string> afterFrame = gl::differences(before, reader_->read());
    EXPECT_TRUE(afterFrame.empty()) << "state Dermis changed:\n" << joined(afterFrame);
  }
  // Destroying the imports, the renderer and the device restores the debug callback and deletes nothing of
  // the host's.
  const std::vector<std::string> afterDevice = gl::differences(before, reader_->read());
  EXPECT_TRUE(afterDevice.empty()) << "state changed by device destruction:\n" << joined(afterDevice);
  EXPECT_TRUE(gl_->IsTexture(host.colorTarget) && gl_->IsTexture(host.depthTarget));
  EXPECT_EQ(gl_->GetError(), GLenum(GL_NO_ERROR));

  // Nothing of the host's state leaked into the rendering: the same pixels as on the clean context.
  ASSERT_EQ(hosted.values.size(), clean.values.size());
  size_t mismatches = 0, covered = 0;
  for (size_t i = 0; i < clean.values.size(); i += 4) {
    bool same = true;
    for (size_t c = 0; c < 4; ++c)
      same = same && std::fabs(hosted.values[i + c] - clean.values[i + c]) <= 1e-6f;
    mismatches += same ? 0 : 1;
    covered += clean.values[i] > 0.0f ? 1 : 0;
  }
  EXPECT_EQ(mismatches, 0u) << "pixels differing from the clean context's frame";
  EXPECT_GT(covered, size_t(kSize * kSize / 10)) << "the head covers too little of the frame";

  popHostGroups(*gl_);
  deleteHostObjects(*gl_, host);
}

// What keeping the host's state costs: submit of an empty list is the save and restore alone, next to a
// whole frame's submit. Informational; printed for docs/integration.md.
TEST_P(HostState, SaveRestoreCost) {
  rhi::gl::GlDeviceDesc desc;
  desc.getProcAddress = &egl::HeadlessContext::getProcAddress;
  auto device = rhi::gl::createDevice(desc);
  ASSERT_OK(device);
  rhi::Device& dev = *device.value();
  using Clock = std::chrono::steady_clock;
  // The best of several batches: the machine running the tests is shared.
  constexpr int kBatches = 5, kRuns = 500;
  double emptyMicroseconds = 1e30;
  for (int batch = 0; batch < kBatches; ++batch) {
    const auto start = Clock::now();
    for (int i = 0; i < kRuns; ++i) {
      auto list = dev.createCommandList();
      ASSERT_OK(list);
      ASSERT_OK(dev.submit(*list.value()));
    }
    emptyMicroseconds = std::min(
        emptyMicroseconds, std::chrono::duration<double, std::micro>(Clock::now() - start).count() / kRuns);
  }

  auto renderer = Renderer::create(dev);
  ASSERT_OK(renderer);
  const CharacterDesc character = headCharacter();
  ASSERT_OK(renderer.value()->addCharacter(character));
  auto color = rhi::own(
      dev, dev.createTexture({kSize, kSize, 1, rhi::Format::RGBA16F,
                              rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled, "cost.color"}));
  ASSERT_OK(color);
  auto depth = rhi::own(dev, dev.createTexture({kSize, kSize, 1, rhi::Format::D32F,
                                                rhi::TextureUsage::DepthTarget, "cost.depth"}));
  ASSERT_OK(depth);
  RenderSettings settings;
  settings.shadowMapSize = 256;
  const FrameTarget target{color.value().get(), rhi::Format::RGBA16F, depth.value().get(), kSize, kSize};
  constexpr int kFrames = 5;
  double frameMicroseconds = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    auto list = dev.createCommandList();
    ASSERT_OK(list);
    ASSERT_OK(renderer.value()->recordFrame(*list.value(), frameCamera(character.cage), makeDefaultLights(),
                                            settings, target));
    ASSERT_OK(dev.waitIdle());
    const auto frameStart = Clock::now();
    ASSERT_OK(dev.submit(*list.value()));
    ASSERT_OK(dev.waitIdle());
    frameMicroseconds +=
        std::chrono::duration<double, std::micro>(Clock::now() - frameStart).count() / kFrames;
  }
  std::printf(
      "[ cost     ] %s\n[ cost     ] submit of an empty list (state save + restore): %.1f us; "
      "a whole 128x128 frame (submit + finish): %.0f us\n",
      dev.info().name.c_str(), emptyMicroseconds, frameMicroseconds);
  EXPECT_EQ(rhi::gl::debugErrorCount(dev), 0u);
}

// importTexture checks what the host's texture is against the description, and never deletes it;
// resetStateCache notices a texture the host respecified behind Dermis's back.
TEST_P(HostState, ImportChecksTheHostTextureAndNeverDeletesIt) {
  rhi::gl::GlDeviceDesc desc;
  desc.getProcAddress = &egl::HeadlessContext::getProcAddress;
  auto created = rhi::gl::createDevice(desc);
  ASSERT_OK(created);
  rhi::Device& dev = *created.value();
  const rhi::TextureDesc target{8, 8, 1, rhi::Format::RGBA16F, rhi::TextureUsage::RenderTarget, "host"};
  auto failsWith = [](const auto& result, rhi::MessageId id, const char* needle) {
    return !result.ok() && result.error().id == uint32_t(id) &&
           result.error().message.find(needle) != std::string::npos;
  };

  EXPECT_TRUE(
      failsWith(rhi::gl::importTexture(dev, 0, target), rhi::MessageId::GlImportNotTexture, "GL name 0"));
  GLuint rgba8 = 0, cube = 0, mutableTexture = 0;
  gl_->CreateTextures(GL_TEXTURE_2D, 1, &rgba8);
  gl_->TextureStorage2D(rgba8, 1, GL_RGBA8, 8, 8);
  gl_->CreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
  gl_->TextureStorage2D(cube, 1, GL_RGBA16F, 8, 8);
  EXPECT_TRUE(failsWith(rhi::gl::importTexture(dev, rgba8, target), rhi::MessageId::GlImportMismatch,
                        "internal format 0x8058"));
  EXPECT_TRUE(failsWith(rhi::gl::importTexture(dev, cube, target), rhi::MessageId::GlImportMismatch,
                        "GL_TEXTURE_2D"));
  EXPECT_TRUE(failsWith(rhi::gl::importTexture(dev, cube, target), rhi::MessageId::GlImportMismatch,
                        "is a GL_TEXTURE_CUBE_MAP texture"));
  EXPECT_EQ(gl_->GetError(), GLenum(GL_NO_ERROR)) << "the target check left a GL error pending";
  rhi::TextureDesc larger = target;
  larger.width = 16;
  gl_->GenTextures(1, &mutableTexture);
  gl_->BindTexture(GL_TEXTURE_2D, mutableTexture);
  gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 8, 8, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
  EXPECT_TRUE(failsWith(rhi::gl::importTexture(dev, mutableTexture, larger), rhi::MessageId::GlImportMismatch,
                        "mip 0 is 8x8"));

  auto imported = rhi::gl::importTexture(dev, mutableTexture, target);
  ASSERT_OK(imported);
  GLint bound = 0;
  gl_->GetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(GLuint(bound), mutableTexture) << "the target check changed the host's binding";
  EXPECT_EQ(rhi::gl::nativeTexture(dev, imported.value()), mutableTexture);
  ASSERT_OK(rhi::gl::resetStateCache(dev));
  // Respecified behind Dermis's back: the reset names it; after destroying the handle all is well again.
  gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 16, 16, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
  const rhi::Status stale = rhi::gl::resetStateCache(dev);
  EXPECT_TRUE(failsWith(stale, rhi::MessageId::GlImportChanged, "respecified"))
      << (stale.ok() ? "ok" : stale.error().describe());
  dev.destroy(imported.value());
  ASSERT_OK(rhi::gl::resetStateCache(dev));
  EXPECT_TRUE(gl_->IsTexture(mutableTexture)) << "destroy() deleted the host's texture";
  EXPECT_EQ(rhi::gl::debugErrorCount(dev), 0u);

  EXPECT_EQ(gl_->GetError(), GLenum(GL_NO_ERROR));
  for (GLuint t : {rgba8, cube, mutableTexture}) gl_->DeleteTextures(1, &t);
}

// A GL error the host raised and left pending is the host's: Dermis's calls that read the error flags
// (resource creation, submit) still succeed, clear it, and log it as the host's (a warning), not as an error
// of theirs.
TEST_P(HostState, AnErrorTheHostLeftPendingIsReportedAsTheHosts) {
  std::vector<rhi::LogMessage> logged;
  std::vector<std::string> texts;
  rhi::gl::GlDeviceDesc desc;
  desc.getProcAddress = &egl::HeadlessContext::getProcAddress;
  desc.log = [&](const rhi::LogMessage& m) {
    logged.push_back(m);
    texts.emplace_back(m.text);
  };
  auto created = rhi::gl::createDevice(desc);
  ASSERT_OK(created);
  rhi::Device& dev = *created.value();
  auto raiseHostError = [&] {
    GLint ignored = 0;
    gl_->GetIntegerv(GL_NONE, &ignored);  // GL_INVALID_ENUM, left pending
  };
  auto hostWarnings = [&](const char* call) {
    size_t count = 0;
    for (size_t i = 0; i < logged.size(); ++i)
      count += logged[i].id == uint32_t(rhi::MessageId::DeviceDebugMessage) &&
               logged[i].level == rhi::LogLevel::Warning &&
               texts[i].find("GL_INVALID_ENUM was pending when") != std::string::npos &&
               texts[i].find(call) != std::string::npos;
    return count;
  };
  const uint32_t errorsBefore = rhi::gl::debugErrorCount(dev);

  raiseHostError();
  auto texture =
      rhi::own(dev, dev.createTexture({4, 4, 1, rhi::Format::RGBA8, rhi::TextureUsage::Sampled, "t"}));
  ASSERT_OK(texture);
  EXPECT_EQ(hostWarnings("createTexture"), 1u);
  raiseHostError();
  auto buffer = rhi::own(dev, dev.createBuffer({256, rhi::BufferUsage::Storage, "b"}, {}));
  ASSERT_OK(buffer);
  EXPECT_EQ(hostWarnings("createBuffer"), 1u);
  raiseHostError();
  auto list = dev.createCommandList();
  ASSERT_OK(list);
  ASSERT_OK(dev.submit(*list.value()));
  EXPECT_EQ(hostWarnings("submit"), 1u);
  EXPECT_EQ(gl_->GetError(), GLenum(GL_NO_ERROR));

  // Dermis's own calls raised nothing: every error message the device heard came from the three host calls.
  EXPECT_EQ(rhi::gl::debugErrorCount(dev) - errorsBefore, 3u);
}

INSTANTIATE_TEST_SUITE_P(Profiles, HostState,
                         ::testing::Values(egl::GlProfile::Core, egl::GlProfile::Compatibility),
                         [](const ::testing::TestParamInfo<egl::GlProfile>& param) {
                           return param.param == egl::GlProfile::Core ? "Core" : "Compatibility";
                         });

}  // namespace
}  // namespace dermis
