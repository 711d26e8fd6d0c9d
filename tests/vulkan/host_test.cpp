// A host that owns its Vulkan device (instance, device, queue, allocation callbacks, validation messenger of
// its own) adopts Dermis: Dermis records a whole Renderer::recordFrame into the host's command buffer, which
// is still recording afterwards (the host goes on recording its own copy into it and ends it), and the host's
// image ends in the layout the host asked for (the host's copy uses it in that layout, which the validation
// layer checks at submit, and the pixels read back hold both the host's clear and Dermis's skin).
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

#include "dermis/default_scene.h"
#include "dermis/integrations/vulkan_host.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"
#include "head_camera.h"
#include "vulkan_test_support.h"

namespace dermis::vulkan_test {
namespace {

constexpr uint32_t kSize = 128;

// Allocation callbacks that count allocations, to show Dermis allocates through them. Each block carries its
// size and base in a header in front of it, so reallocation can copy what the old block held.
struct CountingAllocator {
  struct Header {
    void* base;
    size_t size;
  };
  static void* allocate(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
    ++static_cast<CountingAllocator*>(user)->calls;
    const size_t offset = (sizeof(Header) + alignment - 1) / alignment * alignment;
    auto* base = static_cast<std::byte*>(std::malloc(size + offset + alignment));
    if (!base) return nullptr;
    const uintptr_t start =
        (reinterpret_cast<uintptr_t>(base) + offset + alignment - 1) / alignment * alignment;
    auto* block = reinterpret_cast<std::byte*>(start);
    const Header header{base, size};
    std::memcpy(block - sizeof(Header), &header, sizeof(Header));
    return block;
  }
  static Header headerOf(void* block) {
    Header header;
    std::memcpy(&header, static_cast<std::byte*>(block) - sizeof(Header), sizeof(Header));
    return header;
  }
  static void* reallocate(void* user, void* original, size_t size, size_t alignment,
                          VkSystemAllocationScope scope) {
    void* fresh = allocate(user, size, alignment, scope);
    if (fresh && original) std::memcpy(fresh, original, std::min(size, headerOf(original).size));
    release(user, original);
    return fresh;
  }
  static void release(void*, void* block) {
    if (block) std::free(headerOf(block).base);
  }
  VkAllocationCallbacks callbacks() {
    VkAllocationCallbacks c{};
    c.pUserData = this;
    c.pfnAllocation = &allocate;
    c.pfnReallocation = &reallocate;
    c.pfnFree = &release;
    return c;
  }
  std::atomic<uint64_t> calls{0};
};

VKAPI_ATTR VkBool32 VKAPI_CALL countMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                            VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* texts = static_cast<std::string*>(user);
  texts->append("\n  ").append(data && data->pMessage ? data->pMessage : "(no text)");
  return VK_FALSE;
}

struct TinyHost : ::testing::Test {
  void SetUp() override {
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = &countMessage;
    messengerInfo.pUserData = &messages;
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, &messengerInfo};
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = 1;
    instanceInfo.ppEnabledLayerNames = &layer;
    instanceInfo.enabledExtensionCount = 1;
    instanceInfo.ppEnabledExtensionNames = &extension;
    ASSERT_EQ(vkCreateInstance(&instanceInfo, nullptr, &instance), VK_SUCCESS);
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    ASSERT_EQ(createMessenger(instance, &messengerInfo, nullptr, &messenger), VK_SUCCESS);

    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance, &count, devices.data());
    for (VkPhysicalDevice candidate : devices) {
      VkPhysicalDeviceProperties properties;
      vkGetPhysicalDeviceProperties(candidate, &properties);
      if (std::strstr(properties.deviceName, testDeviceName())) physical = candidate;
    }
    ASSERT_TRUE(physical) << "no " << testDeviceName() << " Vulkan device";
    // lavapipe's family 0 does graphics, compute and transfer.
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = 0;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    features.features.textureCompressionBC = VK_TRUE;
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    callbacks = allocator.callbacks();
    ASSERT_EQ(vkCreateDevice(physical, &deviceInfo, &callbacks, &device), VK_SUCCESS);
    vkGetDeviceQueue(device, 0, 0, &queue);

    rhi::vulkan::VulkanHostDevice host;
    host.instance = instance;
    host.physicalDevice = physical;
    host.device = device;
    host.queueFamily = 0;
    host.queue = queue;
    host.allocator = &callbacks;
    host.debugUtils = true;
    host.enabledFeatures = features.features;
    auto adopted = rhi::vulkan::adoptDevice(host);
    ASSERT_OK(adopted);
    dermis = std::move(adopted.value());
  }

  void TearDown() override {
    dermis.reset();
    if (device) vkDestroyDevice(device, &callbacks);
    if (messenger) {
      auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
      destroyMessenger(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
    EXPECT_TRUE(messages.empty()) << "Vulkan validation reported:" << messages;
  }

  uint32_t memoryType(uint32_t bits, VkMemoryPropertyFlags flags) {
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(physical, &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
      if ((bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & flags) == flags) return i;
    return 0;
  }

  std::string messages;
  CountingAllocator allocator;
  VkAllocationCallbacks callbacks{};
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::unique_ptr<rhi::Device> dermis;
};

TEST_F(TinyHost, DermisRecordsIntoTheHostsCommandBufferAndReturnsItsImageInTheAskedLayout) {
  // The host's image and readback buffer.
  VkImageCreateInfo imageInfo{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  imageInfo.imageType = VK_IMAGE_TYPE_2D;
  imageInfo.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  imageInfo.extent = {kSize, kSize, 1};
  imageInfo.mipLevels = 1;
  imageInfo.arrayLayers = 1;
  imageInfo.samples = VK_SAMPLE_COUNT_1_BIT;
  imageInfo.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                    VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  VkImage image = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateImage(device, &imageInfo, &callbacks, &image), VK_SUCCESS);
  VkMemoryRequirements imageNeeds;
  vkGetImageMemoryRequirements(device, image, &imageNeeds);
  VkMemoryAllocateInfo allocation{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocation.allocationSize = imageNeeds.size;
  allocation.memoryTypeIndex = memoryType(imageNeeds.memoryTypeBits, 0);
  VkDeviceMemory imageMemory = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateMemory(device, &allocation, &callbacks, &imageMemory), VK_SUCCESS);
  vkBindImageMemory(device, image, imageMemory, 0);
  // The host's depth buffer, which it clears and Dermis depth-tests against (FrameTarget::clear is false).
  VkImageCreateInfo depthInfo = imageInfo;
  depthInfo.format = VK_FORMAT_D32_SFLOAT;
  depthInfo.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  VkImage depthImage = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateImage(device, &depthInfo, &callbacks, &depthImage), VK_SUCCESS);
  VkMemoryRequirements depthNeeds;
  vkGetImageMemoryRequirements(device, depthImage, &depthNeeds);
  allocation.allocationSize = depthNeeds.size;
  allocation.memoryTypeIndex = memoryType(depthNeeds.memoryTypeBits, 0);
  VkDeviceMemory depthMemory = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateMemory(device, &allocation, &callbacks, &depthMemory), VK_SUCCESS);
  vkBindImageMemory(device, depthImage, depthMemory, 0);
  const VkDeviceSize bytes = VkDeviceSize(kSize) * kSize * 8;
  VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bufferInfo.size = bytes;
  bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  VkBuffer readback = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateBuffer(device, &bufferInfo, &callbacks, &readback), VK_SUCCESS);
  VkMemoryRequirements bufferNeeds;
  vkGetBufferMemoryRequirements(device, readback, &bufferNeeds);
  allocation.allocationSize = bufferNeeds.size;
  allocation.memoryTypeIndex = memoryType(
      bufferNeeds.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  VkDeviceMemory bufferMemory = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateMemory(device, &allocation, &callbacks, &bufferMemory), VK_SUCCESS);
  vkBindBufferMemory(device, readback, bufferMemory, 0);

  // Dermis: a renderer on the adopted device, the host image imported as the frame's colour target.
  const uint64_t callsBefore = allocator.calls.load();
  rhi::TextureDesc imported{kSize,
                            kSize,
                            1,
                            rhi::Format::RGBA16F,
                            rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled |
                                rhi::TextureUsage::CopySrc | rhi::TextureUsage::CopyDst,
                            "host.color"};
  auto color = rhi::vulkan::importImage(*dermis, {image, imported, VK_IMAGE_LAYOUT_UNDEFINED});
  ASSERT_OK(color);
  auto depth = rhi::vulkan::importImage(
      *dermis, {depthImage,
                {kSize, kSize, 1, rhi::Format::D32F,
                 rhi::TextureUsage::DepthTarget | rhi::TextureUsage::CopyDst, "host.depth"},
                VK_IMAGE_LAYOUT_UNDEFINED});
  ASSERT_OK(depth);
  auto renderer = Renderer::create(*dermis);
  ASSERT_OK(renderer);
  CharacterDesc desc;
  desc.cage = makeDefaultHeadCage();
  desc.material = makeDefaultHeadMaterial(64);
  desc.lightTextureWidth = desc.lightTextureHeight = 128;
  ASSERT_OK(renderer.value()->addCharacter(desc));
  EXPECT_GT(allocator.calls.load(), callsBefore) << "Dermis did not allocate through the host's callbacks";
  const Camera camera = headCamera(desc.cage);
  RenderSettings settings;
  settings.shadowMapSize = 256;
  const FrameTarget target{color.value(), rhi::Format::RGBA16F, depth.value(), kSize, kSize, false, {}};

  // The host's frame: its own clear, Dermis's commands, its own copy of the result.
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.queueFamilyIndex = 0;
  VkCommandPool pool = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateCommandPool(device, &poolInfo, &callbacks, &pool), VK_SUCCESS);
  VkCommandBufferAllocateInfo cbInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cbInfo.commandPool = pool;
  cbInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cbInfo.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateCommandBuffers(device, &cbInfo, &cb), VK_SUCCESS);
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  ASSERT_EQ(vkBeginCommandBuffer(cb, &begin), VK_SUCCESS);
  VkImageMemoryBarrier2 toClear{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  toClear.dstStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
  toClear.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toClear.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  toClear.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  toClear.srcQueueFamilyIndex = toClear.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toClear.image = image;
  toClear.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  VkImageMemoryBarrier2 depthToClear = toClear;
  depthToClear.image = depthImage;
  depthToClear.subresourceRange.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
  const VkImageMemoryBarrier2 toClearBoth[] = {toClear, depthToClear};
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 2;
  dependency.pImageMemoryBarriers = toClearBoth;
  vkCmdPipelineBarrier2(cb, &dependency);
  const VkClearColorValue hostClear{{0.25f, 0.5f, 0.75f, 1.0f}};
  vkCmdClearColorImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &hostClear, 1,
                       &toClear.subresourceRange);
  const VkClearDepthStencilValue far{1.0f, 0};
  vkCmdClearDepthStencilImage(cb, depthImage, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1,
                              &depthToClear.subresourceRange);

  const vulkan_host::HostImageUse uses[] = {
      {color.value(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL},
      {depth.value(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL}};
  auto serial = vulkan_host::recordFrame(*dermis, cb, uses, [&](rhi::CommandList& list) {
    return renderer.value()->recordFrame(list, camera, makeDefaultLights(), settings, target);
  });
  ASSERT_OK(serial);
  auto layout = rhi::vulkan::currentLayout(*dermis, color.value());
  ASSERT_OK(layout);
  EXPECT_EQ(layout.value(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  auto depthLayout = rhi::vulkan::currentLayout(*dermis, depth.value());
  ASSERT_OK(depthLayout);
  EXPECT_EQ(depthLayout.value(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);

  // Still recording: the host's own command goes in after Dermis's, and the host ends the buffer.
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {kSize, kSize, 1};
  vkCmdCopyImageToBuffer(cb, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
  VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.buffer = readback;
  toHost.size = VK_WHOLE_SIZE;
  VkDependencyInfo hostDependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  hostDependency.bufferMemoryBarrierCount = 1;
  hostDependency.pBufferMemoryBarriers = &toHost;
  vkCmdPipelineBarrier2(cb, &hostDependency);
  ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateFence(device, &fenceInfo, &callbacks, &fence), VK_SUCCESS);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  ASSERT_EQ(vkQueueSubmit(queue, 1, &submit, fence), VK_SUCCESS);
  ASSERT_EQ(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX), VK_SUCCESS);
  vulkan_host::release(*dermis, serial.value());

  void* mapped = nullptr;
  ASSERT_EQ(vkMapMemory(device, bufferMemory, 0, bytes, 0, &mapped), VK_SUCCESS);
  std::vector<uint16_t> halves(size_t(kSize) * kSize * 4);
  std::memcpy(halves.data(), mapped, bytes);
  vkUnmapMemory(device, bufferMemory);
  // The host's clear survives where the head is not (FrameTarget::clear is false); the head covers the
  // middle.
  const uint16_t bgR = 0x3400, bgG = 0x3800, bgB = 0x3A00;  // 0.25, 0.5, 0.75 in half
  auto at = [&](uint32_t x, uint32_t y, int c) { return halves[(size_t(y) * kSize + x) * 4 + size_t(c)]; };
  EXPECT_EQ(at(0, 0, 0), bgR);
  EXPECT_EQ(at(0, 0, 1), bgG);
  EXPECT_EQ(at(0, 0, 2), bgB);
  size_t background = 0, skin = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const bool isBackground = at(x, y, 0) == bgR && at(x, y, 1) == bgG && at(x, y, 2) == bgB;
      background += isBackground;
      skin += !isBackground;
    }
  EXPECT_GT(background, size_t(kSize) * kSize / 10) << "the host's clear was overwritten";
  EXPECT_GT(skin, size_t(kSize) * kSize / 10) << "Dermis drew nothing into the host's image";
  EXPECT_FALSE(at(kSize / 2, kSize / 2, 0) == bgR && at(kSize / 2, kSize / 2, 1) == bgG);

  vkDestroyFence(device, fence, &callbacks);
  vkDestroyCommandPool(device, pool, &callbacks);
  renderer.value().reset();
  dermis->destroy(depth.value());
  dermis->destroy(color.value());
  ASSERT_OK(dermis->waitIdle());
  vkDestroyBuffer(device, readback, &callbacks);
  vkFreeMemory(device, bufferMemory, &callbacks);
  vkDestroyImage(device, image, &callbacks);
  vkFreeMemory(device, imageMemory, &callbacks);
  vkDestroyImage(device, depthImage, &callbacks);
  vkFreeMemory(device, depthMemory, &callbacks);
}

}  // namespace
}  // namespace dermis::vulkan_test
