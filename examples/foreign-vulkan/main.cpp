// dermis-foreign-vulkan: a small "foreign" Vulkan host that owns its instance, device, queue and images,
// draws its own scene (a sky and a checkerboard floor, cleared rectangles in its own render pass), lets
// Dermis record the default head's skin into the same command buffer (integrations/vulkan), then copies the
// result out itself and writes a PNG. Dermis never submits: the host ends, submits and waits for its command
// buffer.
//   dermis-foreign-vulkan [--out FILE.png] [--size N] [--validate]
#include <vulkan/vulkan.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "dermis/default_scene.h"
#include "dermis/image.h"
#include "dermis/integrations/vulkan_host.h"
#include "dermis/renderer.h"
#include "scene_loader.h"

namespace {

using namespace dermis;

Error vkError(const char* what, VkResult result) {
  return rhi::makeError(rhi::ErrorCode::Backend, rhi::MessageId::DeviceBackendError,
                        std::string(what) + " failed (VkResult " + std::to_string(int(result)) + ")");
}
#define HOST_VK(call)                                                          \
  do {                                                                         \
    const VkResult host_vk_result_ = (call);                                   \
    if (host_vk_result_ != VK_SUCCESS) return vkError(#call, host_vk_result_); \
  } while (0)

// With --validate: every validation message is printed and counted; any makes the run fail.
VKAPI_ATTR VkBool32 VKAPI_CALL printMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                            VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  ++*static_cast<uint32_t*>(user);
  std::fprintf(stderr, "dermis-foreign-vulkan: validation: %s\n",
               data && data->pMessage ? data->pMessage : "");
  return VK_FALSE;
}

// Everything the host owns, destroyed in reverse order.
struct Host {
  uint32_t validationMessages = 0;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkPhysicalDeviceFeatures features{};
  struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
  } color, depth;
  VkBuffer readback = VK_NULL_HANDLE;
  VkDeviceMemory readbackMemory = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;

  ~Host() {
    if (device) {
      vkDeviceWaitIdle(device);
      vkDestroyFence(device, fence, nullptr);
      vkDestroyCommandPool(device, pool, nullptr);
      vkDestroyBuffer(device, readback, nullptr);
      vkFreeMemory(device, readbackMemory, nullptr);
      for (Image* image : {&color, &depth}) {
        vkDestroyImageView(device, image->view, nullptr);
        vkDestroyImage(device, image->image, nullptr);
        vkFreeMemory(device, image->memory, nullptr);
      }
      vkDestroyDevice(device, nullptr);
    }
    if (messenger) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
      destroy(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
  }

  uint32_t memoryType(uint32_t bits, VkMemoryPropertyFlags flags) const {
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(physical, &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
      if ((bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & flags) == flags) return i;
    return 0;
  }

  Status createImage(Image& out, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect,
                     uint32_t size) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {size, size, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.usage = usage;
    HOST_VK(vkCreateImage(device, &info, nullptr, &out.image));
    VkMemoryRequirements needs;
    vkGetImageMemoryRequirements(device, out.image, &needs);
    VkMemoryAllocateInfo allocation{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocation.allocationSize = needs.size;
    allocation.memoryTypeIndex = memoryType(needs.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    HOST_VK(vkAllocateMemory(device, &allocation, nullptr, &out.memory));
    HOST_VK(vkBindImageMemory(device, out.image, out.memory, 0));
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = out.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, 1};
    HOST_VK(vkCreateImageView(device, &view, nullptr, &out.view));
    return okStatus();
  }
};

Status createHost(Host& host, bool validate, uint32_t size) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "dermis-foreign-vulkan";
  app.apiVersion = VK_API_VERSION_1_3;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instanceInfo.pApplicationInfo = &app;
  instanceInfo.enabledLayerCount = validate ? 1 : 0;
  instanceInfo.ppEnabledLayerNames = &layer;
  instanceInfo.enabledExtensionCount = validate ? 1 : 0;
  instanceInfo.ppEnabledExtensionNames = &extension;
  HOST_VK(vkCreateInstance(&instanceInfo, nullptr, &host.instance));
  if (validate) {
    VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType =
        VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messenger.pfnUserCallback = &printMessage;
    messenger.pUserData = &host.validationMessages;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(host.instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create)
      return vkError("vkGetInstanceProcAddr(vkCreateDebugUtilsMessengerEXT)", VK_ERROR_EXTENSION_NOT_PRESENT);
    HOST_VK(create(host.instance, &messenger, nullptr, &host.messenger));
  }
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(host.instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(host.instance, &count, devices.data());
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(candidate, &properties);
    if (properties.apiVersion < VK_API_VERSION_1_3) continue;
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &families, props.data());
    for (uint32_t f = 0; f < families && !host.physical; ++f)
      if ((props[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (props[f].queueFlags & VK_QUEUE_COMPUTE_BIT))
        host.physical = candidate, host.family = f;
    if (host.physical) {
      std::fprintf(stderr, "dermis-foreign-vulkan: host device %s\n", properties.deviceName);
      break;
    }
  }
  if (!host.physical)
    return rhi::makeError(rhi::ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                          "no Vulkan 1.3 device with a graphics and compute queue");
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = host.family;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  // What Dermis needs enabled: dynamic rendering and synchronization2; BC5 where the device has it.
  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.dynamicRendering = VK_TRUE;
  features13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures available;
  vkGetPhysicalDeviceFeatures(host.physical, &available);
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
  features.features.textureCompressionBC = available.textureCompressionBC;
  host.features = features.features;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  HOST_VK(vkCreateDevice(host.physical, &deviceInfo, nullptr, &host.device));
  vkGetDeviceQueue(host.device, host.family, 0, &host.queue);

  // Sampled too: Dermis leaves a frame's colour target in ShaderRead (SHADER_READ_ONLY_OPTIMAL) for debug
  // views and hosts that sample it, before handing it back in the layout the host asks for.
  DERMIS_TRY(host.createImage(
      host.color, VK_FORMAT_R8G8B8A8_SRGB,
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
      VK_IMAGE_ASPECT_COLOR_BIT, size));
  DERMIS_TRY(host.createImage(host.depth, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT, size));
  VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bufferInfo.size = VkDeviceSize(size) * size * 4;
  bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  HOST_VK(vkCreateBuffer(host.device, &bufferInfo, nullptr, &host.readback));
  VkMemoryRequirements needs;
  vkGetBufferMemoryRequirements(host.device, host.readback, &needs);
  VkMemoryAllocateInfo allocation{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocation.allocationSize = needs.size;
  allocation.memoryTypeIndex = host.memoryType(
      needs.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  HOST_VK(vkAllocateMemory(host.device, &allocation, nullptr, &host.readbackMemory));
  HOST_VK(vkBindBufferMemory(host.device, host.readback, host.readbackMemory, 0));
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.queueFamilyIndex = host.family;
  HOST_VK(vkCreateCommandPool(host.device, &poolInfo, nullptr, &host.pool));
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  HOST_VK(vkCreateFence(host.device, &fenceInfo, nullptr, &host.fence));
  return okStatus();
}

void imageBarrier(VkCommandBuffer cb, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                  VkImageLayout to) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
  barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  barrier.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cb, &dependency);
}

// The host's own scene: a sky in bands and a checkerboard floor, as cleared rectangles of its render pass.
void drawHostScene(VkCommandBuffer cb, const Host& host, uint32_t size) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = host.color.view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{0.05f, 0.07f, 0.12f, 1.0f}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = host.depth.view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {size, size}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cb, &rendering);
  std::vector<VkClearRect> light, dark;
  const uint32_t band = std::max(size / 16, 1u);
  for (uint32_t y = 0; y < size * 2 / 3; y += band) {  // sky: brighter towards the horizon
    VkClearAttachment sky{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
    const float t = float(y) / float(size);
    sky.clearValue.color = {{0.1f + 0.4f * t, 0.15f + 0.45f * t, 0.3f + 0.5f * t, 1.0f}};
    const VkClearRect rect{{{0, int32_t(y)}, {size, std::min(band, size - y)}}, 0, 1};
    vkCmdClearAttachments(cb, 1, &sky, 1, &rect);
  }
  const uint32_t tile = std::max(size / 12, 1u);
  for (uint32_t y = size * 2 / 3; y < size; y += tile)
    for (uint32_t x = 0; x < size; x += tile)
      (((x / tile) + (y / tile)) % 2 ? light : dark)
          .push_back(
              {{{int32_t(x), int32_t(y)}, {std::min(tile, size - x), std::min(tile, size - y)}}, 0, 1});
  VkClearAttachment floorLight{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}}, floorDark{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
  floorLight.clearValue.color = {{0.6f, 0.6f, 0.55f, 1.0f}};
  floorDark.clearValue.color = {{0.15f, 0.15f, 0.14f, 1.0f}};
  vkCmdClearAttachments(cb, 1, &floorLight, uint32_t(light.size()), light.data());
  vkCmdClearAttachments(cb, 1, &floorDark, uint32_t(dark.size()), dark.data());
  vkCmdEndRendering(cb);
}

Camera frameHead(const ControlMesh& cage) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : cage.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 center = 0.5f * (lo + hi);
  const float distance = 0.5f * glm::length(hi - lo) / std::sin(glm::radians(15.0f)) * 1.3f;
  Camera camera;
  camera.position = center + glm::normalize(glm::vec3(-0.4f, 0.1f, 1.0f)) * distance;
  camera.view = glm::lookAt(camera.position, center, glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, distance * 0.05f, distance * 3.0f);
  return camera;
}

Status run(const std::string& out, uint32_t size, bool validate) {
  Host host;
  DERMIS_TRY(createHost(host, validate, size));

  // Dermis adopts the host's device and views its two images.
  rhi::vulkan::VulkanHostDevice adopted;
  adopted.instance = host.instance;
  adopted.physicalDevice = host.physical;
  adopted.device = host.device;
  adopted.queueFamily = host.family;
  adopted.queue = host.queue;
  adopted.enabledFeatures = host.features;
  adopted.debugUtils = validate;  // labels and object names show in the validation messages
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::Device> dermis, rhi::vulkan::adoptDevice(adopted));
  using Usage = rhi::TextureUsage;
  DERMIS_ASSIGN_OR_RETURN(rhi::TextureHandle color,
                          rhi::vulkan::importImage(
                              *dermis, {host.color.image,
                                        {size, size, 1, rhi::Format::RGBA8_SRGB,
                                         Usage::RenderTarget | Usage::Sampled | Usage::CopySrc, "host.color"},
                                        VK_IMAGE_LAYOUT_UNDEFINED}));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::TextureHandle depth,
      rhi::vulkan::importImage(*dermis, {host.depth.image,
                                         {size, size, 1, rhi::Format::D32F, Usage::DepthTarget, "host.depth"},
                                         VK_IMAGE_LAYOUT_UNDEFINED}));
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(*dermis));
  DERMIS_ASSIGN_OR_RETURN(examples::Scene scene, examples::loadScene({}));
  CharacterDesc& character = scene.character;
  character.lightTextureWidth = character.lightTextureHeight = 1024;
  {
    DERMIS_ASSIGN_OR_RETURN(const CharacterId id, renderer->addCharacter(character));
    (void)id;  // the only character: recordFrame draws every one
  }
  RenderSettings settings;
  settings.toneMap = true;  // into the host's sRGB image
  const FrameTarget target{color, rhi::Format::RGBA8_SRGB, depth, size, size, /*clear=*/false, {}};

  // The host's frame.
  VkCommandBufferAllocateInfo cbInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cbInfo.commandPool = host.pool;
  cbInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cbInfo.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  HOST_VK(vkAllocateCommandBuffers(host.device, &cbInfo, &cb));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  HOST_VK(vkBeginCommandBuffer(cb, &begin));
  imageBarrier(cb, host.color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  imageBarrier(cb, host.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  drawHostScene(cb, host, size);
  // Dermis composites the skin over the host's scene, depth-tested against the host's depth buffer.
  const vulkan_host::HostImageUse uses[] = {
      {color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL},
      {depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL}};
  const Camera camera = frameHead(character.cage);
  DERMIS_ASSIGN_OR_RETURN(const uint64_t serial,
                          vulkan_host::recordFrame(*dermis, cb, uses, [&](rhi::CommandList& list) {
                            return renderer->recordFrame(list, camera, makeDefaultLights(), settings, target);
                          }));
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {size, size, 1};
  vkCmdCopyImageToBuffer(cb, host.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, host.readback, 1,
                         &region);
  VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &toHost;
  vkCmdPipelineBarrier2(cb, &dependency);
  HOST_VK(vkEndCommandBuffer(cb));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  HOST_VK(vkQueueSubmit(host.queue, 1, &submit, host.fence));
  HOST_VK(vkWaitForFences(host.device, 1, &host.fence, VK_TRUE, UINT64_MAX));
  vulkan_host::release(*dermis, serial);

  void* mapped = nullptr;
  HOST_VK(vkMapMemory(host.device, host.readbackMemory, 0, VK_WHOLE_SIZE, 0, &mapped));
  image::Image picture;
  picture.width = picture.height = size;
  picture.channels = 4;
  picture.srgb = true;  // the image holds sRGB-encoded bytes, top row first (Vulkan's row 0 is the top)
  picture.pixels.resize(size_t(size) * size * 4);
  const auto* bytes = static_cast<const uint8_t*>(mapped);
  for (size_t i = 0; i < picture.pixels.size(); ++i) picture.pixels[i] = float(bytes[i]) / 255.0f;
  vkUnmapMemory(host.device, host.readbackMemory);
  renderer.reset();
  dermis->destroy(color);
  dermis->destroy(depth);
  dermis.reset();
  DERMIS_TRY(image::writeImage(out, picture));
  if (host.validationMessages)
    return rhi::makeError(rhi::ErrorCode::Backend, rhi::MessageId::DeviceValidationMessage,
                          std::to_string(host.validationMessages) + " validation message(s), printed above");
  return okStatus();
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "dermis-foreign-vulkan.png";
  uint32_t size = 512;
  bool validate = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg == "--size" && i + 1 < argc) {
      size = uint32_t(std::strtoul(argv[++i], nullptr, 10));
      if (size < 16 || size > 8192) {
        std::fprintf(stderr, "dermis-foreign-vulkan: --size must be in 16..8192\n");
        return 2;
      }
    } else if (arg == "--validate") {
      validate = true;
    } else {
      std::fprintf(stderr, "usage: dermis-foreign-vulkan [--out FILE.png] [--size N] [--validate]\n");
      return 2;
    }
  }
  const Status status = run(out, size, validate);
  if (!status.ok()) {
    std::fprintf(stderr, "dermis-foreign-vulkan: error: %s\n", status.error().describe().c_str());
    return 1;
  }
  std::printf("dermis-foreign-vulkan: wrote %s (%ux%u)\n", std::filesystem::absolute(out).string().c_str(),
              size, size);
  return 0;
}
