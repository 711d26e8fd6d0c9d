// State that no pipeline or command sets but that would still change what Dermis draws or reads back: saved
// when submit starts, set to the value Dermis's shaders assume, and put back when it ends. On every context:
// polygon smoothing and read colour clamping. On compatibility contexts also what still applies to
// GLSL programs there (compatibility.h says why these and not the rest): the alpha test, polygon and line
// stipple, point smoothing and sprites, fragment and vertex colour clamping, and the LOD bias of the texture
// units the list samples through.
#pragma once

#include <glad/gl.h>

#include <array>
#include <cstdint>
#include <vector>

#include "compatibility.h"

namespace dermis::rhi::gl {

class NeutralStateScope {
 public:
  // `compatibility`: the device's compatibility functions, null on a core context. `textureUnits`: the units
  // the list binds textures to; it must outlive the scope.
  NeutralStateScope(const GladGLContext& gl, const CompatibilityGl* compatibility,
                    const std::vector<uint32_t>& textureUnits);
  ~NeutralStateScope();
  NeutralStateScope(const NeutralStateScope&) = delete;
  NeutralStateScope& operator=(const NeutralStateScope&) = delete;

 private:
  struct Capability {
    GLenum name;
    GLboolean neutral;
  };
  static constexpr std::array<Capability, 1> kCoreCapabilities = {{
      {GL_POLYGON_SMOOTH, GL_FALSE},
  }};
  // Point sprites are always on in the core profile, so on means as on core.
  static constexpr std::array<Capability, 5> kCompatibilityCapabilities = {{
      {kGlAlphaTest, GL_FALSE},
      {kGlPolygonStipple, GL_FALSE},
      {kGlLineStipple, GL_FALSE},
      {kGlPointSmooth, GL_FALSE},
      {kGlPointSprite, GL_TRUE},
  }};
  struct Clamp {
    GLenum name;
    GLenum neutral;  // the context default: clamping as the core profile does
  };
  static constexpr std::array<Clamp, 3> kClamps = {{
      {GL_CLAMP_READ_COLOR, GL_FIXED_ONLY},
      {kGlClampFragmentColor, GL_FIXED_ONLY},
      {kGlClampVertexColor, GL_TRUE},
  }};

  void saveCapability(const Capability& capability, size_t slot);
  void saveTextureUnits();
  void restoreTextureUnits();

  const GladGLContext& gl_;
  const CompatibilityGl* compatibility_;
  const std::vector<uint32_t>& textureUnits_;
  std::array<GLboolean, kCoreCapabilities.size() + kCompatibilityCapabilities.size()> capabilities_{};
  std::array<GLint, kClamps.size()> clamps_{};
  std::vector<GLfloat> lodBiases_;  // compatibility only, per entry of textureUnits_
};

}  // namespace dermis::rhi::gl
