// Dropping Dermis into a host that owns its OpenGL context: the host's colour and depth textures as the
// frame target. Includes no GL header. The device itself comes from rhi::gl::createDevice with the host's
// getProcAddress; what Dermis guarantees about the host's GL state is in dermis/rhi/gl/gl_device.h and
// docs/integration.md.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "dermis/foundation/result.h"
#include "dermis/frame.h"
#include "dermis/integrations/gl_host_message_id.h"
#include "dermis/rhi/device.h"
#include "dermis/rhi/owned.h"

namespace dermis::gl {

// GL texture names of the host's attachments, both GL_TEXTURE_2D with one mip level of width x height.
struct HostTargetDesc {
  uint32_t colorTexture = 0;                       // GL_RGBA16F (linear) or GL_SRGB8_ALPHA8 (toneMap)
  rhi::Format colorFormat = rhi::Format::RGBA16F;  // RGBA16F or RGBA8_SRGB
  uint32_t depthTexture = 0;                       // GL_DEPTH_COMPONENT32F
  uint32_t width = 0;
  uint32_t height = 0;
};

// The host's textures imported into a device (rhi::gl::importTexture), released again when this goes away:
// the handles are forgotten, the GL textures stay the host's. The host may attach the same textures to its
// own framebuffer and draw before and after Dermis's frame; the final pass depth-tests against what the
// host's depth texture holds when frameTarget(clear = false) is used.
class HostFrameTarget {
 public:
  // GlHostTarget for a colour format other than RGBA16F/RGBA8_SRGB or a zero size; the import errors of
  // rhi::gl::importTexture (GlImportNotTexture, GlImportMismatch, ...) otherwise. Nothing is kept on failure.
  static Result<HostFrameTarget> import(rhi::Device& device, const HostTargetDesc& desc);

  // clear = false keeps the host's colour and depth (compositing over its scene); true clears both first.
  FrameTarget frameTarget(bool clear = false, const glm::vec4& clearColor = glm::vec4(0, 0, 0, 1)) const;

  rhi::TextureHandle color() const { return color_.get(); }
  rhi::TextureHandle depth() const { return depth_.get(); }

 private:
  HostFrameTarget(rhi::OwnedTexture color, rhi::OwnedTexture depth, const HostTargetDesc& desc);
  rhi::OwnedTexture color_;
  rhi::OwnedTexture depth_;
  HostTargetDesc desc_;
};

}  // namespace dermis::gl
