#include "dermis/integrations/gl_host.h"

#include <string>
#include <utility>

#include "dermis/rhi/gl/gl_device.h"

namespace dermis::gl {

HostFrameTarget::HostFrameTarget(rhi::OwnedTexture color, rhi::OwnedTexture depth, const HostTargetDesc& desc)
    : color_(std::move(color)), depth_(std::move(depth)), desc_(desc) {}

Result<HostFrameTarget> HostFrameTarget::import(rhi::Device& device, const HostTargetDesc& desc) {
  if (desc.colorFormat != rhi::Format::RGBA16F && desc.colorFormat != rhi::Format::RGBA8_SRGB)
    return makeError(ErrorCode::InvalidArgument, MessageId::GlHostTarget,
                     std::string("HostFrameTarget::import: colour format ") +
                         rhi::formatName(desc.colorFormat) + " is neither RGBA16F nor RGBA8_SRGB");
  if (desc.width == 0 || desc.height == 0)
    return makeError(ErrorCode::InvalidArgument, MessageId::GlHostTarget,
                     "HostFrameTarget::import: width and height must be > 0");
  // Render target for the final pass; sampled and copy-source so debug views and readTexture work on it too.
  const rhi::TextureDesc color{
      desc.width,
      desc.height,
      1,
      desc.colorFormat,
      rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
      "host.color"};
  const rhi::TextureDesc depth{desc.width,  desc.height, 1, rhi::Format::D32F, rhi::TextureUsage::DepthTarget,
                               "host.depth"};
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture colorTexture,
                          rhi::own(device, rhi::gl::importTexture(device, desc.colorTexture, color)));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture depthTexture,
                          rhi::own(device, rhi::gl::importTexture(device, desc.depthTexture, depth)));
  return HostFrameTarget(std::move(colorTexture), std::move(depthTexture), desc);
}

FrameTarget HostFrameTarget::frameTarget(bool clear, const glm::vec4& clearColor) const {
  return FrameTarget{color_.get(), desc_.colorFormat, depth_.get(), desc_.width, desc_.height,
                     clear,        clearColor};
}

}  // namespace dermis::gl
