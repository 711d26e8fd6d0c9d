#include "frame_targets.h"

namespace dermis::view {

Status FrameTargets::resize(rhi::Device& device, uint32_t width, uint32_t height) {
  if (color_ && width == width_ && height == height_) return okStatus();
  // Release first: at a large size the old pair and the new one need not coexist.
  color_.reset();
  depth_.reset();
  width_ = height_ = 0;
  rhi::TextureDesc color{width,
                         height,
                         1,
                         kColorFormat,
                         rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled,
                         "dermis-view.color"};
  DERMIS_ASSIGN_OR_RETURN(color_, rhi::own(device, device.createTexture(color)));
  rhi::TextureDesc depth{
      width, height, 1, rhi::Format::D32F, rhi::TextureUsage::DepthTarget, "dermis-view.depth"};
  DERMIS_ASSIGN_OR_RETURN(depth_, rhi::own(device, device.createTexture(depth)));
  width_ = width;
  height_ = height;
  return okStatus();
}

FrameTarget FrameTargets::target(const glm::vec4& clearColor) const {
  FrameTarget target;
  target.color = color_.get();
  target.colorFormat = kColorFormat;
  target.depth = depth_.get();
  target.width = width_;
  target.height = height_;
  target.clear = true;
  target.clearColor = clearColor;
  return target;
}

}  // namespace dermis::view
