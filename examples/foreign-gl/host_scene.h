// The foreign host's own GL work, written as an engine would: its own EGL context and function table, its own
// framebuffer (colour GL_SRGB8_ALPHA8 + depth GL_DEPTH_COMPONENT32F textures), program, vertex array and
// state.
#pragma once

#include <glad/gl.h>

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace foreign {

// A surfaceless EGL context of the host (Mesa's surfaceless platform, else the default display), current on
// the calling thread. The host's getProcAddress is plain eglGetProcAddress.
class HostContext {
 public:
  // A 4.5 core-profile context, or a compatibility-profile one (as classic engines use). Empty string on
  // success, else what failed.
  std::string create(bool compatibility);
  ~HostContext();
  static void* getProcAddress(const char* name);

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

// The host's scene: a sky gradient, a floor, a pillar standing between the camera and the left of the head,
// and (after Dermis's frame) a marker quad in a corner, drawn with the state the host left bound.
class HostScene {
 public:
  // Loads the host's GL table and creates its framebuffer, program and geometry. Empty string on success.
  std::string create(uint32_t size);
  ~HostScene();

  // Draws the sky, floor and pillar with depth into the host framebuffer, camera = projection * view; the
  // floor goes under and the pillar in front of the box [lo, hi] the character occupies.
  void drawBefore(const glm::mat4& viewProjection, const glm::vec3& lo, const glm::vec3& hi);
  // Where the pillar's middle lands in the frame, in pixels (row 0 at the bottom).
  glm::ivec2 pillarPixel(const glm::mat4& viewProjection, const glm::vec3& lo, const glm::vec3& hi) const;
  // Compatibility contexts only: leaves the alpha test (passing the host's opaque fragments), a checkerboard
  // polygon stipple and fragment colour clamping set, as a classic engine may. Dermis must neither obey nor
  // change them: the marker drawn after it is alpha-tested and colour-clamped with the host's settings.
  void setCompatibilityState();
  // Turns the stipple off again before drawAfter, so the marker is whole where it is checked.
  void clearStipple();
  // Draws the marker with whatever is still bound from drawBefore (program, vertex array, framebuffer,
  // viewport, depth state): only correct if Dermis restored the host's state.
  void drawAfter();
  // The host framebuffer's colour, row 0 at the bottom, RGBA8 sRGB-encoded.
  std::vector<uint8_t> readColor() const;

  uint32_t colorTexture() const { return color_; }
  uint32_t depthTexture() const { return depth_; }

 private:
  GladGLContext gl_{};
  uint32_t size_ = 0;
  GLuint color_ = 0, depth_ = 0, framebuffer_ = 0, program_ = 0, vertexArray_ = 0, vertices_ = 0;
  GLint transformLocation_ = -1, colorLocation_ = -1;

  static glm::mat4 pillarTransform(const glm::vec3& lo, const glm::vec3& hi);
};

}  // namespace foreign
