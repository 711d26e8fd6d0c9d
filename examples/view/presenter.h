// What dermis-view draws and reads in the window with its own GL, beside the device's: the chosen texture
// (the final image or a debug view) fitted to the window, and the window's pixels for screenshots. Runs after
// Device::submit() and sets every piece of GL state it relies on, since the device leaves bindings as its
// last command set them.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dermis/result.h"
#include "dermis/rhi/format.h"
#include "dermis/rhi/gl/gl_device.h"

struct GladGLContext;

namespace dermis::view {

struct PresentSource {
  uint32_t glTexture = 0;  // rhi::gl::nativeTexture of a texture in ShaderRead
  rhi::Format format = rhi::Format::Undefined;
  uint32_t width = 0, height = 0;
  float scale = 1.0f;  // multiplies the (linear) value before display encoding
};

class Presenter {
 public:
  // Loads its own GL table through `getProcAddress` on the current context and builds its program.
  static Result<std::unique_ptr<Presenter>> create(rhi::gl::GetProcAddressFn getProcAddress);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // Clears the window's back buffer and draws `source` centred in it at its own aspect ratio, sRGB-encoded
  // for display. Single-channel formats (depth, blur size) show as grey, colour as it is; texture row 0 goes
  // at the bottom, as GL's framebuffer row 0 is, so images rendered by the device come out upright.
  void draw(const PresentSource& source, uint32_t windowWidth, uint32_t windowHeight);

  // The back buffer as 8-bit RGBA, bottom row first (call before swapping buffers).
  std::vector<uint8_t> readPixels(uint32_t width, uint32_t height) const;

 private:
  Presenter() = default;

  std::unique_ptr<GladGLContext> gl_;
  uint32_t program_ = 0;
  uint32_t vertexArray_ = 0;  // empty: the triangle comes from gl_VertexID, but core GL needs one bound
  uint32_t sampler_ = 0;
  int greyLocation_ = -1;
  int scaleLocation_ = -1;
};

}  // namespace dermis::view
