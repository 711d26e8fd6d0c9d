// Samplers: filtering, addressing, border colour, depth comparison (hardware PCF) and anisotropy.
#include <algorithm>
#include <cmath>
#include <string>

#include "formats.h"
#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {
namespace {

VkSamplerAddressMode addressMode(AddressMode mode) {
  switch (mode) {
    case AddressMode::Repeat:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case AddressMode::ClampToEdge:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case AddressMode::ClampToBorder:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    case AddressMode::MirroredRepeat:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  }
  return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
}

VkBorderColor borderColor(BorderColor color) {
  switch (color) {
    case BorderColor::TransparentBlack:
      return VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    case BorderColor::OpaqueBlack:
      return VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
    case BorderColor::OpaqueWhite:
      return VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
  }
  return VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
}

VkFilter filter(Filter f) {
  return f == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

}  // namespace

Result<SamplerHandle> VulkanDevice::createSampler(const SamplerDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string name = describe("sampler", desc.debugName);
  if (!(desc.maxAnisotropy >= 1.0f) || !std::isfinite(desc.maxAnisotropy))
    return makeError(ErrorCode::InvalidArgument, MessageId::SamplerInvalid,
                     "createSampler " + name + ": maxAnisotropy must be >= 1 (got " +
                         std::to_string(desc.maxAnisotropy) + ")");
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = filter(desc.magFilter);
  info.minFilter = filter(desc.minFilter);
  info.mipmapMode =
      desc.mipFilter == Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
  info.addressModeU = addressMode(desc.addressU);
  info.addressModeV = addressMode(desc.addressV);
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  // Without the feature anisotropy is silently 1, as in the GL backend.
  info.anisotropyEnable = limits_.maxAnisotropy >= 1.0f && desc.maxAnisotropy > 1.0f;
  info.maxAnisotropy = info.anisotropyEnable ? std::min(desc.maxAnisotropy, limits_.maxAnisotropy) : 1.0f;
  info.compareEnable = desc.compareEnable;
  info.compareOp = vkCompareOp(desc.compare);
  info.minLod = 0.0f;
  info.maxLod = VK_LOD_CLAMP_NONE;
  info.borderColor = borderColor(desc.border);
  VulkanSampler sampler;
  DERMIS_TRY(noteLoss(
      check(vkCreateSampler(device_, &info, allocator_, &sampler.sampler), "vkCreateSampler for " + name)));
  debug_.name(device_, VK_OBJECT_TYPE_SAMPLER, uint64_t(sampler.sampler), desc.debugName);
  return samplers_.insert(sampler);
}

void VulkanDevice::destroy(SamplerHandle handle) {
  if (handle.isNull()) return;
  VulkanSampler sampler;
  if (!samplers_.erase(handle, &sampler)) return reportStale("sampler", samplers_.wasIssued(handle));
  deferDestroy([device = device_, allocator = allocator_, sampler] {
    vkDestroySampler(device, sampler.sampler, allocator);
  });
}

}  // namespace dermis::rhi::vulkan
