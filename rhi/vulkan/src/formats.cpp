#include "formats.h"

namespace dermis::rhi::vulkan {

VkFormat vkFormat(Format format) {
  switch (format) {
    case Format::Undefined:
      return VK_FORMAT_UNDEFINED;
    case Format::RGBA8:
      return VK_FORMAT_R8G8B8A8_UNORM;
    case Format::RGBA8_SRGB:
      return VK_FORMAT_R8G8B8A8_SRGB;
    case Format::RG8:
      return VK_FORMAT_R8G8_UNORM;
    case Format::RGBA16F:
      return VK_FORMAT_R16G16B16A16_SFLOAT;
    case Format::R16F:
      return VK_FORMAT_R16_SFLOAT;
    case Format::R32F:
      return VK_FORMAT_R32_SFLOAT;
    case Format::RGBA32F:
      return VK_FORMAT_R32G32B32A32_SFLOAT;
    case Format::D32F:
      return VK_FORMAT_D32_SFLOAT;
    case Format::BC5:
      return VK_FORMAT_BC5_UNORM_BLOCK;
  }
  return VK_FORMAT_UNDEFINED;
}

VkImageAspectFlags aspectOf(Format format) {
  return formatInfo(format).isDepth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

VkFormat vkVertexFormat(VertexFormat format) {
  switch (format) {
    case VertexFormat::Float1:
      return VK_FORMAT_R32_SFLOAT;
    case VertexFormat::Float2:
      return VK_FORMAT_R32G32_SFLOAT;
    case VertexFormat::Float3:
      return VK_FORMAT_R32G32B32_SFLOAT;
    case VertexFormat::Float4:
      return VK_FORMAT_R32G32B32A32_SFLOAT;
    // Joint indices and the like stay integers in the shader (uvec4 inputs), as in the GL backend.
    case VertexFormat::UInt4:
      return VK_FORMAT_R32G32B32A32_UINT;
    case VertexFormat::UShort4:
      return VK_FORMAT_R16G16B16A16_UINT;
    case VertexFormat::UByte4Norm:
      return VK_FORMAT_R8G8B8A8_UNORM;
  }
  return VK_FORMAT_UNDEFINED;
}

VkFormatFeatureFlags requiredFeatures(TextureUsage usage, Format format) {
  // Uploads (writeTexture) and readbacks copy through transfers whatever the declared usage.
  VkFormatFeatureFlags flags = VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if (hasFlag(usage, TextureUsage::Sampled)) {
    flags |= VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    if (!formatInfo(format).isDepth) flags |= VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  }
  if (hasFlag(usage, TextureUsage::Storage)) flags |= VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
  if (hasFlag(usage, TextureUsage::RenderTarget))
    flags |= VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT;
  if (hasFlag(usage, TextureUsage::DepthTarget)) flags |= VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT;
  return flags;
}

VkImageUsageFlags imageUsage(TextureUsage usage, Format) {
  VkImageUsageFlags flags = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (hasFlag(usage, TextureUsage::Sampled)) flags |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (hasFlag(usage, TextureUsage::Storage)) flags |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (hasFlag(usage, TextureUsage::RenderTarget)) flags |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (hasFlag(usage, TextureUsage::DepthTarget)) flags |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  return flags;
}

VkCompareOp vkCompareOp(CompareOp op) {
  switch (op) {
    case CompareOp::Never:
      return VK_COMPARE_OP_NEVER;
    case CompareOp::Less:
      return VK_COMPARE_OP_LESS;
    case CompareOp::LessEqual:
      return VK_COMPARE_OP_LESS_OR_EQUAL;
    case CompareOp::Greater:
      return VK_COMPARE_OP_GREATER;
    case CompareOp::GreaterEqual:
      return VK_COMPARE_OP_GREATER_OR_EQUAL;
    case CompareOp::Equal:
      return VK_COMPARE_OP_EQUAL;
    case CompareOp::NotEqual:
      return VK_COMPARE_OP_NOT_EQUAL;
    case CompareOp::Always:
      return VK_COMPARE_OP_ALWAYS;
  }
  return VK_COMPARE_OP_ALWAYS;
}

}  // namespace dermis::rhi::vulkan
