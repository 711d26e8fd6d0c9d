// Device creation (own instance or a host's device), limits and strings, loss handling, and teardown.
#include <algorithm>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "barriers.h"
#include "dermis/rhi/validation/validating_device.h"
#include "formats.h"
#include "vk_device_impl.h"
#include "vk_util.h"

namespace dermis::rhi::vulkan {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool hasInstanceExtension(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data());
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

// The first queue family with graphics and compute (graphics families of conformant drivers also transfer).
std::optional<uint32_t> universalFamily(VkPhysicalDevice device) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT))
      return i;
  return std::nullopt;
}

std::string versionText(uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) +
         "." + std::to_string(VK_API_VERSION_PATCH(version));
}

// The first Vulkan 1.3 device with a graphics and compute queue (discrete GPUs first) whose name contains
// `nameContains` (any name when null).
Result<VkPhysicalDevice> pickPhysicalDevice(VkInstance instance, const char* nameContains) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  std::stable_sort(devices.begin(), devices.end(), [](VkPhysicalDevice a, VkPhysicalDevice b) {
    VkPhysicalDeviceProperties pa, pb;
    vkGetPhysicalDeviceProperties(a, &pa);
    vkGetPhysicalDeviceProperties(b, &pb);
    return (pa.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) >
           (pb.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
  });
  std::string seen;
  bool nameMatched = false;  // a device of the asked name exists, but too old or without a universal queue
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(candidate, &properties);
    seen += std::string(seen.empty() ? "" : ", ") + properties.deviceName + " (" +
            versionText(properties.apiVersion) + ")";
    if (nameContains && !std::strstr(properties.deviceName, nameContains)) continue;
    nameMatched = true;
    if (properties.apiVersion >= VK_API_VERSION_1_3 && universalFamily(candidate)) return candidate;
  }
  return makeError(ErrorCode::Unsupported,
                   nameMatched ? MessageId::DeviceVersionTooLow : MessageId::DeviceNoVulkanDevice,
                   "no Vulkan 1.3 device with a graphics and compute queue" +
                       std::string(nameContains ? std::string(" named like '") + nameContains + "'" : "") +
                       " (found: " + (seen.empty() ? "none" : seen) + ")");
}

// A device with one queue of `family`, dynamic rendering, synchronization2 and the optional features the
// physical device has that Dermis uses; `enabled` receives those features.
Status createLogicalDevice(VkPhysicalDevice physical, uint32_t family, VkDevice& device,
                           VkPhysicalDeviceFeatures& enabled) {
  VkPhysicalDeviceVulkan13Features have13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &have13};
  vkGetPhysicalDeviceFeatures2(physical, &have);
  if (!have13.dynamicRendering || !have13.synchronization2)
    return makeError(ErrorCode::Unsupported, MessageId::DeviceMissingFeature,
                     "the Vulkan device lacks dynamicRendering or synchronization2");

  VkPhysicalDeviceVulkan13Features want13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  want13.dynamicRendering = VK_TRUE;
  want13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &want13};
  want.features.textureCompressionBC = have.features.textureCompressionBC;
  want.features.samplerAnisotropy = have.features.samplerAnisotropy;
  want.features.shaderStorageImageWriteWithoutFormat = have.features.shaderStorageImageWriteWithoutFormat;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = family;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &want};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  DERMIS_TRY(check(vkCreateDevice(physical, &deviceInfo, nullptr, &device), "vkCreateDevice"));
  enabled = want.features;
  return okStatus();
}

}  // namespace

VulkanDevice::VulkanDevice(LogCallback log) : log_(std::move(log)) {}

VulkanDevice::~VulkanDevice() {
  if (device_) {
    // A lost device still needs its objects destroyed; waiting returns at once.
    vkDeviceWaitIdle(device_);
    for (Submission& submission : pending_) retire(submission);
    pending_.clear();
    for (Submission& submission : spare_) retire(submission);
    spare_.clear();
    freeGarbage(UINT64_MAX);
    destroyAll();
    if (commandPool_) vkDestroyCommandPool(device_, commandPool_, allocator_);
    if (ownsDevice_) vkDestroyDevice(device_, allocator_);
  }
  if (ownsDevice_ && instance_) {
    debug_.uninstallMessenger(instance_);
    vkDestroyInstance(instance_, allocator_);
  }
}

Status VulkanDevice::createOwn(const VulkanDeviceDesc& desc) {
  ownsDevice_ = true;
  uint32_t loaderVersion = VK_API_VERSION_1_0;
  vkEnumerateInstanceVersion(&loaderVersion);
  if (loaderVersion < VK_API_VERSION_1_3)
    return makeError(ErrorCode::Unsupported, MessageId::DeviceVersionTooLow,
                     "the Vulkan loader offers " + versionText(loaderVersion) + "; Dermis needs 1.3");

  std::vector<const char*> layers, extensions;
  const bool debugUtils = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  const bool validation = desc.validation && debugUtils && hasLayer(kValidationLayer);
  if (desc.validation && !validation)
    log(LogLevel::Warning, MessageId::DeviceInfo,
        "validation requested, but VK_LAYER_KHRONOS_validation or VK_EXT_debug_utils is not installed");
  if (validation) layers.push_back(kValidationLayer);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "dermis";
  app.pEngineName = "dermis";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instanceInfo.pApplicationInfo = &app;
  instanceInfo.enabledLayerCount = uint32_t(layers.size());
  instanceInfo.ppEnabledLayerNames = layers.data();
  instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
  instanceInfo.ppEnabledExtensionNames = extensions.data();
  VkDebugUtilsMessengerCreateInfoEXT messenger = debug_.messengerInfo(&log_);
  if (validation) instanceInfo.pNext = &messenger;
  const VkResult created = vkCreateInstance(&instanceInfo, nullptr, &instance_);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER || created == VK_ERROR_INITIALIZATION_FAILED)
    return makeError(
        ErrorCode::Unsupported, MessageId::DeviceNoVulkanDevice,
        std::string("no Vulkan driver is installed (vkCreateInstance: ") + vkResultName(created) + ")");
  DERMIS_TRY(check(created, "vkCreateInstance"));
  if (validation)
    DERMIS_TRY(check(debug_.installMessenger(instance_, &log_), "vkCreateDebugUtilsMessengerEXT"));
  if (debugUtils) debug_.load(instance_);

  DERMIS_ASSIGN_OR_RETURN(physical_, pickPhysicalDevice(instance_, desc.deviceNameContains));
  queueFamily_ = *universalFamily(physical_);
  DERMIS_TRY(createLogicalDevice(physical_, queueFamily_, device_, enabled_));
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
  return initialiseCommon();
}

Status VulkanDevice::adopt(const VulkanHostDevice& host) {
  ownsDevice_ = false;
  if (!host.instance || !host.physicalDevice || !host.device || !host.queue)
    return makeError(ErrorCode::InvalidArgument, MessageId::DeviceContextFailed,
                     "adoptDevice: the instance, physical device, device and queue must all be given");
  if (host.apiVersion < VK_API_VERSION_1_3)
    return makeError(ErrorCode::Unsupported, MessageId::DeviceVersionTooLow,
                     "adoptDevice: the host's instance is Vulkan " + versionText(host.apiVersion) +
                         "; Dermis needs 1.3 (dynamic rendering and synchronization2)");
  instance_ = host.instance;
  physical_ = host.physicalDevice;
  device_ = host.device;
  queue_ = host.queue;
  queueFamily_ = host.queueFamily;
  allocator_ = host.allocator;
  enabled_ = host.enabledFeatures;
  if (host.debugUtils) debug_.load(instance_);
  return initialiseCommon();
}

Status VulkanDevice::initialiseCommon() {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical_, &properties);
  const VkPhysicalDeviceFeatures& features = enabled_;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  const VkPhysicalDeviceLimits& l = properties.limits;
  limits_.maxTextureSize = l.maxImageDimension2D;
  limits_.maxDrawBuffers = std::min(l.maxColorAttachments, 8u);
  limits_.maxVertexAttribs = l.maxVertexInputAttributes;
  limits_.maxVertexBindings = std::min(l.maxVertexInputBindings, 32u);  // 32-bit slot masks in lists
  limits_.maxVertexStride = l.maxVertexInputBindingStride;
  limits_.maxVertexOffset = l.maxVertexInputAttributeOffset;
  // Binding numbers share one descriptor set; each type may use numbers up to its per-stage count.
  limits_.maxTextureUnits = l.maxPerStageDescriptorSampledImages;
  limits_.maxImageUnits = l.maxPerStageDescriptorStorageImages;
  limits_.maxUniformBindings = l.maxPerStageDescriptorUniformBuffers;
  limits_.maxStorageBindings = l.maxPerStageDescriptorStorageBuffers;
  limits_.uniformAlignment = uint32_t(std::max<VkDeviceSize>(l.minUniformBufferOffsetAlignment, 1));
  limits_.storageAlignment = uint32_t(std::max<VkDeviceSize>(l.minStorageBufferOffsetAlignment, 1));
  limits_.maxComputeInvocations = l.maxComputeWorkGroupInvocations;
  for (int i = 0; i < 3; ++i) limits_.maxComputeGroups[size_t(i)] = l.maxComputeWorkGroupCount[i];
  limits_.maxAnisotropy = features.samplerAnisotropy ? l.maxSamplerAnisotropy : 0.0f;
  limits_.maxDebugMessageLength = 1024;
  limits_.maxDebugGroupDepth = 64;
  limits_.timestampPeriod = l.timestampPeriod;
  limits_.nonCoherentAtomSize = std::max<VkDeviceSize>(l.nonCoherentAtomSize, 1);

  VkFormatProperties bc5;
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_BC5_UNORM_BLOCK, &bc5);

  info_.backend = Backend::Vulkan;
  info_.name = properties.deviceName;
  info_.version =
      "Vulkan " + versionText(properties.apiVersion) + ", driver " + std::to_string(properties.driverVersion);
  info_.maxTextureSize = limits_.maxTextureSize;
  info_.maxComputeGroupSize = limits_.maxComputeInvocations;
  info_.timestamps = l.timestampComputeAndGraphics && l.timestampPeriod > 0.0f;
  info_.bc5 =
      features.textureCompressionBC && (bc5.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT);
  info_.depthZeroToOne = true;
  info_.originTopLeft = true;

  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT | VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool.queueFamilyIndex = queueFamily_;
  DERMIS_TRY(check(vkCreateCommandPool(device_, &pool, allocator_, &commandPool_), "vkCreateCommandPool"));
  log(LogLevel::Info, MessageId::DeviceInfo, "Vulkan device: " + info_.name + ", " + info_.version);
  return okStatus();
}

Status VulkanDevice::checkLost() const {
  if (!lost_) return okStatus();
  return makeError(ErrorCode::DeviceLost, MessageId::DeviceLost,
                   "the Vulkan device was lost earlier; recreate the device");
}

Status VulkanDevice::noteLoss(Status status) {
  if (!status.ok() && status.error().code == ErrorCode::DeviceLost && !lost_) {
    lost_ = true;
    log(LogLevel::Error, MessageId::DeviceLost, status.error().message);
  }
  return status;
}

void VulkanDevice::reportStale(const char* kind, bool wasIssued) const {
  log(LogLevel::Warning, MessageId::HandleStale,
      std::string("destroy: ") + kind +
          (wasIssued ? " handle was already destroyed" : " handle was not created by this device") +
          "; nothing done");
}

Result<std::unique_ptr<CommandList>> VulkanDevice::createCommandList() {
  DERMIS_TRY(checkLost());
  return std::unique_ptr<CommandList>(std::make_unique<VulkanCommandList>(*this));
}

Status VulkanDevice::waitIdle() {
  DERMIS_TRY(checkLost());
  return retireFinished(true);
}

void VulkanDevice::destroyAll() {
  buffers_.forEach([&](BufferHandle, VulkanBuffer& b) {
    vkDestroyBuffer(device_, b.buffer, allocator_);
    vkFreeMemory(device_, b.memory, allocator_);
  });
  textures_.forEach([&](TextureHandle, VulkanTexture& t) {
    for (VkImageView view : t.mipViews) vkDestroyImageView(device_, view, allocator_);
    vkDestroyImageView(device_, t.view, allocator_);
    if (!t.imported) {
      vkDestroyImage(device_, t.image, allocator_);
      vkFreeMemory(device_, t.memory, allocator_);
    }
  });
  samplers_.forEach(
      [&](SamplerHandle, VulkanSampler& s) { vkDestroySampler(device_, s.sampler, allocator_); });
  shaders_.forEach(
      [&](ShaderHandle, VulkanShader& s) { vkDestroyShaderModule(device_, s.module, allocator_); });
  pipelines_.forEach([&](PipelineHandle, VulkanPipeline& p) {
    vkDestroyPipeline(device_, p.pipeline, allocator_);
    vkDestroyPipelineLayout(device_, p.layout, allocator_);
    vkDestroyDescriptorSetLayout(device_, p.setLayout, allocator_);
  });
  queryPools_.forEach(
      [&](QueryPoolHandle, VulkanQueryPool& q) { vkDestroyQueryPool(device_, q.pool, allocator_); });
}

// ---- public entry points --------------------------------------------------------------------------------

Result<std::unique_ptr<Device>> createDevice(const VulkanDeviceDesc& desc) {
  auto device = std::make_unique<VulkanDevice>(desc.log);
  DERMIS_TRY(device->createOwn(desc));
  auto facts = std::make_unique<common::DeviceObjectFacts<VulkanDevice>>(*device);
  return validated(std::move(device), std::move(facts), desc.validateUsage);
}

Result<std::unique_ptr<Device>> adoptDevice(const VulkanHostDevice& host) {
  auto device = std::make_unique<VulkanDevice>(host.log);
  DERMIS_TRY(device->adopt(host));
  auto facts = std::make_unique<common::DeviceObjectFacts<VulkanDevice>>(*device);
  return validated(std::move(device), std::move(facts), host.validateUsage);
}

uint32_t validationMessageCount(const Device& device) {
  auto* vk = dynamic_cast<const VulkanDevice*>(&unwrapDevice(device));
  return vk ? vk->validationMessages() : 0;
}

VkImage nativeImage(const Device& device, TextureHandle texture) {
  auto* vk = dynamic_cast<const VulkanDevice*>(&unwrapDevice(device));
  const VulkanTexture* object = vk ? vk->object(texture) : nullptr;
  return object ? object->image : VK_NULL_HANDLE;
}

Result<uint64_t> recordInto(Device& device, CommandList& list, VkCommandBuffer commandBuffer) {
  auto* vk = dynamic_cast<VulkanDevice*>(&unwrapDevice(device));
  if (!vk)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdBadArgument,
                     "recordInto: the device is not a Vulkan device");
  auto* validating = dynamic_cast<ValidatingDevice*>(&device);
  if (!validating) return vk->recordInto(list, commandBuffer);
  DERMIS_ASSIGN_OR_RETURN(CommandList * inner, validating->sealForBackend(list, "recordInto"));
  return vk->recordInto(*inner, commandBuffer);
}

void releaseRecorded(Device& device, uint64_t serial) {
  if (auto* vk = dynamic_cast<VulkanDevice*>(&unwrapDevice(device))) vk->releaseRecorded(serial);
}

Result<TextureHandle> importImage(Device& device, const HostImage& image) {
  auto* vk = dynamic_cast<VulkanDevice*>(&unwrapDevice(device));
  if (!vk)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdHostImageInvalid,
                     "importImage: the device is not a Vulkan device");
  return vk->importImage(image);
}

Result<VkImageLayout> currentLayout(const Device& device, TextureHandle texture) {
  auto* vk = dynamic_cast<const VulkanDevice*>(&unwrapDevice(device));
  const VulkanTexture* object = vk ? vk->object(texture) : nullptr;
  if (!object)
    return makeError(ErrorCode::InvalidHandle, MessageId::HandleStale,
                     "currentLayout: not a live texture of a Vulkan device");
  if (object->state == ResourceState::Undefined) return object->hostLayout;
  return stateUse(object->state, formatInfo(object->desc.format).isDepth).layout;
}

Status setCurrentLayout(Device& device, TextureHandle texture, VkImageLayout layout) {
  auto* vk = dynamic_cast<VulkanDevice*>(&unwrapDevice(device));
  VulkanTexture* object = vk ? vk->object(texture) : nullptr;
  if (!object)
    return makeError(ErrorCode::InvalidHandle, MessageId::HandleStale,
                     "setCurrentLayout: not a live texture of a Vulkan device");
  object->state = stateOfLayout(layout);
  object->hostLayout = object->state == ResourceState::Undefined ? layout : VK_IMAGE_LAYOUT_UNDEFINED;
  return okStatus();
}

Status releaseToLayout(Device& device, TextureHandle texture, VkCommandBuffer commandBuffer,
                       VkImageLayout layout) {
  auto* vk = dynamic_cast<VulkanDevice*>(&unwrapDevice(device));
  VulkanTexture* object = vk ? vk->object(texture) : nullptr;
  if (!object)
    return makeError(ErrorCode::InvalidHandle, MessageId::HandleStale,
                     "releaseToLayout: not a live texture of a Vulkan device");
  if (!commandBuffer)
    return makeError(ErrorCode::InvalidArgument, MessageId::CmdBadArgument,
                     "releaseToLayout: no command buffer");
  const VkImageLayout from = object->state == ResourceState::Undefined
                                 ? object->hostLayout
                                 : stateUse(object->state, formatInfo(object->desc.format).isDepth).layout;
  if (from != layout) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    barrier.oldLayout = from;
    barrier.newLayout = layout;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = object->image;
    barrier.subresourceRange = {aspectOf(object->desc.format), 0, object->desc.mipLevels, 0, 1};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(commandBuffer, &dependency);
  }
  return setCurrentLayout(device, texture, layout);
}

}  // namespace dermis::rhi::vulkan
