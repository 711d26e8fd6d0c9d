// The colour and depth textures the renderer draws the final image into, sized to the window's framebuffer.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "dermis/frame.h"
#include "dermis/result.h"
#include "dermis/rhi/owned.h"

namespace dermis::view {

class FrameTargets {
 public:
  // Tone-mapped 8-bit sRGB: what a window shows, at half the memory and bandwidth of RGBA16F.
  static constexpr rhi::Format kColorFormat = rhi::Format::RGBA8_SRGB;

  // (Re)creates both textures when the size differs from the current one.
  Status resize(rhi::Device& device, uint32_t width, uint32_t height);

  FrameTarget target(const glm::vec4& clearColor) const;
  rhi::TextureHandle color() const { return color_.get(); }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  rhi::OwnedTexture color_;
  rhi::OwnedTexture depth_;
  uint32_t width_ = 0;
  uint32_t height_ = 0;
};

}  // namespace dermis::view
