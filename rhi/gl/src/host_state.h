// Saving and restoring the host's GL state around submit. The executor changes context state freely; this
// scope queries (glGet*) every piece of it the executor may change before the first command and puts it back
// after the last, so the host finds its context exactly as it left it.
//
// Why querying rather than a known-state contract: a plugin dropped into an existing engine cannot know what
// the engine last set, and a contract ("Dermis leaves X at its default") moves the bookkeeping to every host.
// The cost is measured in tests/gl/host_state_test.cpp (HostState.SaveRestoreCost) and documented in
// docs/integration.md.
#pragma once

#include <glad/gl.h>

#include <array>
#include <cstdint>
#include <vector>

#include "gl_device_impl.h"
#include "neutral_state.h"

namespace dermis::rhi::gl {

// The indexed bindings a recorded list uses: only these are saved, so the cost follows the list, not the
// context's limits.
struct TouchedBindings {
  std::vector<uint32_t> uniformBuffers;
  std::vector<uint32_t> storageBuffers;
  std::vector<uint32_t> textureUnits;  // texture and sampler bindings
  std::vector<uint32_t> imageUnits;

  static TouchedBindings of(const RecordedList& list);
};

// The capabilities the executor enables or disables (glEnable/glDisable without an index).
inline constexpr std::array<GLenum, 21> kExecutorCapabilities = {GL_STENCIL_TEST,
                                                                 GL_RASTERIZER_DISCARD,
                                                                 GL_COLOR_LOGIC_OP,
                                                                 GL_PRIMITIVE_RESTART,
                                                                 GL_PRIMITIVE_RESTART_FIXED_INDEX,
                                                                 GL_SAMPLE_ALPHA_TO_COVERAGE,
                                                                 GL_SAMPLE_COVERAGE,
                                                                 GL_SAMPLE_MASK,
                                                                 GL_DEPTH_CLAMP,
                                                                 GL_FRAMEBUFFER_SRGB,
                                                                 GL_CULL_FACE,
                                                                 GL_POLYGON_OFFSET_FILL,
                                                                 GL_DEPTH_TEST,
                                                                 GL_CLIP_DISTANCE0,
                                                                 GL_CLIP_DISTANCE1,
                                                                 GL_CLIP_DISTANCE2,
                                                                 GL_CLIP_DISTANCE3,
                                                                 GL_CLIP_DISTANCE4,
                                                                 GL_CLIP_DISTANCE5,
                                                                 GL_CLIP_DISTANCE6,
                                                                 GL_CLIP_DISTANCE7};

class HostStateScope {
 public:
  // `drawBuffers`: how many draw-buffer indices the executor sets blend and colour-mask state for.
  // `compatibility`: the device's compatibility functions, null on a core context.
  HostStateScope(const GladGLContext& gl, const CompatibilityGl* compatibility, uint32_t drawBuffers,
                 TouchedBindings touched);
  ~HostStateScope();
  HostStateScope(const HostStateScope&) = delete;
  HostStateScope& operator=(const HostStateScope&) = delete;

 private:
  struct BufferBinding {
    GLint name = 0;
    GLint64 start = 0;
    GLint64 size = 0;  // 0: bound whole (glBindBufferBase)
  };
  struct TextureUnit {
    GLint texture2D = 0;
    GLint sampler = 0;
  };
  struct ImageUnit {
    GLint name = 0, level = 0, layered = 0, layer = 0, access = 0, format = 0;
  };
  struct DrawBufferState {
    GLboolean blend = GL_FALSE;
    GLint srcRgb = 0, dstRgb = 0, srcAlpha = 0, dstAlpha = 0, equationRgb = 0, equationAlpha = 0;
    std::array<GLboolean, 4> colorMask{};
  };

  void saveBuffers(GLenum target, const std::vector<uint32_t>& indices, std::vector<BufferBinding>& out);
  void restoreBuffers(GLenum target, const std::vector<uint32_t>& indices,
                      const std::vector<BufferBinding>& saved);

  const GladGLContext& gl_;
  const bool compatibility_;
  TouchedBindings touched_;
  NeutralStateScope neutral_;  // after touched_, whose texture units it reads

  std::array<GLboolean, kExecutorCapabilities.size()> capabilities_{};
  GLboolean scissorTest_ = GL_FALSE;  // index 0
  GLint clipOrigin_ = 0, clipDepthMode_ = 0;
  std::array<GLint, 2> polygonMode_{};  // front, back (set apart on compatibility contexts only)
  GLint provokingVertex_ = 0;
  GLint cullFace_ = 0, frontFace_ = 0;
  GLfloat polygonOffsetFactor_ = 0.0f, polygonOffsetUnits_ = 0.0f;
  GLint depthFunc_ = 0;
  GLboolean depthMask_ = GL_TRUE;
  std::array<GLfloat, 4> viewport_{};  // index 0
  std::array<GLfloat, 2> depthRange_{};
  std::array<GLint, 4> scissorBox_{};
  std::vector<DrawBufferState> drawBuffers_;
  GLint program_ = 0, vertexArray_ = 0, drawFramebuffer_ = 0, activeTexture_ = 0;
  GLint uniformBuffer_ = 0, storageBuffer_ = 0;  // the generic bindings glBindBufferRange also sets
  std::vector<BufferBinding> uniformBuffers_, storageBuffers_;
  std::vector<TextureUnit> textureUnits_;
  std::vector<ImageUnit> imageUnits_;
};

}  // namespace dermis::rhi::gl
