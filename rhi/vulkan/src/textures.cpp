// Textures: optimal-tiling 2D images with a view of every mip level (sampling) and one per level
// (attachments, storage). writeTexture uploads one level through a staging buffer.
#include <cstring>
#include <string>

#include "barriers.h"
#include "dermis/rhi/common/description_checks.h"
#include "formats.h"
#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {

Result<VkImageView> VulkanDevice::createView(VkImage image, Format format, uint32_t baseMip,
                                             uint32_t mipCount, const std::string& name) {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image;
  info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  info.format = vkFormat(format);
  info.subresourceRange = {aspectOf(format), baseMip, mipCount, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  DERMIS_TRY(
      noteLoss(check(vkCreateImageView(device_, &info, allocator_, &view), "vkCreateImageView for " + name)));
  debug_.name(device_, VK_OBJECT_TYPE_IMAGE_VIEW, uint64_t(view), name);
  return view;
}

Result<TextureHandle> VulkanDevice::createTexture(const TextureDesc& desc) {
  DERMIS_TRY(checkLost());
  const std::string label = describe("texture", desc.debugName);
  const std::string name = "createTexture " + label;
  const FormatInfo& info = formatInfo(desc.format);
  DERMIS_TRY(common::checkTextureDesc(desc, desc.format != Format::Undefined, limits_, kLimitNames, name));
  VkFormatProperties properties;
  vkGetPhysicalDeviceFormatProperties(physical_, vkFormat(desc.format), &properties);
  const VkFormatFeatureFlags needed = requiredFeatures(desc.usage, desc.format);
  if ((properties.optimalTilingFeatures & needed) != needed || (desc.format == Format::BC5 && !info_.bc5))
    return makeError(ErrorCode::UnsupportedFormat, MessageId::TextureUnsupportedFormat,
                     name + ": the device cannot use format " + info.name + " for this usage");

  VulkanTexture texture;
  texture.desc = desc;
  VkImageCreateInfo imageInfo{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  imageInfo.imageType = VK_IMAGE_TYPE_2D;
  imageInfo.format = vkFormat(desc.format);
  imageInfo.extent = {desc.width, desc.height, 1};
  imageInfo.mipLevels = desc.mipLevels;
  imageInfo.arrayLayers = 1;
  imageInfo.samples = VK_SAMPLE_COUNT_1_BIT;
  imageInfo.tiling = VK_IMAGE_TILING_OPTIMAL;
  imageInfo.usage = imageUsage(desc.usage, desc.format);
  imageInfo.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  imageInfo.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  DERMIS_TRY(noteLoss(
      check(vkCreateImage(device_, &imageInfo, allocator_, &texture.image), "vkCreateImage for " + label)));
  auto fail = [&](const Error& error) {
    for (VkImageView view : texture.mipViews) vkDestroyImageView(device_, view, allocator_);
    if (texture.view) vkDestroyImageView(device_, texture.view, allocator_);
    vkDestroyImage(device_, texture.image, allocator_);
    if (texture.memory) vkFreeMemory(device_, texture.memory, allocator_);
    return error;
  };
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device_, texture.image, &requirements);
  Result<VkDeviceMemory> memory = allocate(requirements, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, label);
  if (!memory.ok()) return fail(memory.error());
  texture.memory = memory.value();
  if (Status s = noteLoss(check(vkBindImageMemory(device_, texture.image, texture.memory, 0),
                                "vkBindImageMemory for " + label));
      !s)
    return fail(s.error());
  Result<VkImageView> view = createView(texture.image, desc.format, 0, desc.mipLevels, desc.debugName);
  if (!view.ok()) return fail(view.error());
  texture.view = view.value();
  if (hasFlag(desc.usage, TextureUsage::Storage) || hasFlag(desc.usage, TextureUsage::RenderTarget) ||
      hasFlag(desc.usage, TextureUsage::DepthTarget)) {
    for (uint32_t level = 0; level < desc.mipLevels; ++level) {
      Result<VkImageView> mip = createView(texture.image, desc.format, level, 1, desc.debugName);
      if (!mip.ok()) return fail(mip.error());
      texture.mipViews.push_back(mip.value());
    }
  }
  debug_.name(device_, VK_OBJECT_TYPE_IMAGE, uint64_t(texture.image), desc.debugName);
  return textures_.insert(std::move(texture));
}

Result<TextureHandle> VulkanDevice::importImage(const HostImage& host) {
  DERMIS_TRY(checkLost());
  const TextureDesc& desc = host.desc;
  const std::string label = describe("host image", desc.debugName);
  const FormatInfo& info = formatInfo(desc.format);
  if (!host.image || desc.format == Format::Undefined || desc.width == 0 || desc.height == 0 ||
      desc.mipLevels == 0 || desc.usage == TextureUsage::None || common::usageProblem(info, desc.usage))
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdHostImageInvalid,
                     "importImage " + label +
                         ": needs an image, a format, a size, mip levels and a usage the format supports");
  VulkanTexture texture;
  texture.desc = desc;
  texture.image = host.image;
  texture.imported = true;
  texture.state = stateOfLayout(host.layout);
  texture.hostLayout = texture.state == ResourceState::Undefined ? host.layout : VK_IMAGE_LAYOUT_UNDEFINED;
  auto fail = [&](const Error& error) {
    for (VkImageView view : texture.mipViews) vkDestroyImageView(device_, view, allocator_);
    if (texture.view) vkDestroyImageView(device_, texture.view, allocator_);
    return error;
  };
  Result<VkImageView> view = createView(texture.image, desc.format, 0, desc.mipLevels, desc.debugName);
  if (!view.ok()) return fail(view.error());
  texture.view = view.value();
  for (uint32_t level = 0; level < desc.mipLevels; ++level) {
    Result<VkImageView> mip = createView(texture.image, desc.format, level, 1, desc.debugName);
    if (!mip.ok()) return fail(mip.error());
    texture.mipViews.push_back(mip.value());
  }
  return textures_.insert(std::move(texture));
}

void VulkanDevice::destroy(TextureHandle handle) {
  if (handle.isNull()) return;
  VulkanTexture texture;
  if (!textures_.erase(handle, &texture)) return reportStale("texture", textures_.wasIssued(handle));
  deferDestroy([device = device_, allocator = allocator_, texture] {
    for (VkImageView view : texture.mipViews) vkDestroyImageView(device, view, allocator);
    vkDestroyImageView(device, texture.view, allocator);
    if (!texture.imported) {
      vkDestroyImage(device, texture.image, allocator);
      vkFreeMemory(device, texture.memory, allocator);
    }
  });
}

Status VulkanDevice::writeTexture(TextureHandle handle, uint32_t mipLevel, std::span<const std::byte> data) {
  DERMIS_TRY(checkLost());
  DERMIS_ASSIGN_OR_RETURN(VulkanTexture * texture, findObject(*this, handle, "texture", "writeTexture"));
  const TextureDesc& desc = texture->desc;
  const std::string name = "writeTexture " + describe("texture", desc.debugName);
  DERMIS_TRY(common::checkTextureUpload(desc, mipLevel, data.size(), name));
  const uint32_t width = mipExtent(desc.width, mipLevel);
  const uint32_t height = mipExtent(desc.height, mipLevel);

  DERMIS_ASSIGN_OR_RETURN(HostBuffer staging,
                          createHostBuffer(data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, name));
  std::memcpy(staging.mapped, data.data(), data.size());
  // The whole image moves to TRANSFER_DST and then to the layout of the state the backend tracks; an image
  // still Undefined ends in ShaderRead, so the next transition keeps the uploaded contents.
  const bool depth = formatInfo(desc.format).isDepth;
  const StateUse before = stateUse(texture->state, depth);
  if (texture->state == ResourceState::Undefined) texture->state = ResourceState::ShaderRead;
  const StateUse after = stateUse(texture->state, depth);
  const VkImageLayout fromLayout = texture->hostLayout ? texture->hostLayout : before.layout;
  texture->hostLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  const VkImage image = texture->image;
  const VkImageAspectFlags aspect = aspectOf(desc.format);
  const uint32_t levels = desc.mipLevels;
  const Status status = runOneShot(name, [&](VkCommandBuffer commandBuffer) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.oldLayout = fromLayout;
    barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, 0, levels, 0, 1};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(commandBuffer, &dependency);
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, mipLevel, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyBufferToImage(commandBuffer, staging.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.dstAccessMask = after.access;
    barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barrier.newLayout = after.layout;
    vkCmdPipelineBarrier2(commandBuffer, &dependency);
  });
  destroyHostBuffer(staging);
  return status;
}

}  // namespace dermis::rhi::vulkan
