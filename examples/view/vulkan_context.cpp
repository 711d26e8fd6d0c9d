#include "vulkan_context.h"

#include <cstdio>
#include <cstring>
#include <vector>

#include "dermis/integrations/glfw_vulkan.h"

namespace dermis::view {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL countMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                            VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  ++*static_cast<uint32_t*>(user);
  std::fprintf(stderr, "dermis-view: validation: %s\n", data && data->pMessage ? data->pMessage : "");
  return VK_FALSE;
}

bool hasLayer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const VkLayerProperties& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
  for (const VkExtensionProperties& extension : extensions)
    if (std::strcmp(extension.extensionName, name) == 0) return true;
  return false;
}

}  // namespace

Error vulkanError(const std::string& what, VkResult result) {
  return makeError(result == VK_ERROR_OUT_OF_HOST_MEMORY || result == VK_ERROR_OUT_OF_DEVICE_MEMORY
                       ? ErrorCode::OutOfMemory
                       : ErrorCode::Backend,
                   rhi::MessageId::DeviceBackendError,
                   "dermis-view: " + what + " failed (VkResult " + std::to_string(int(result)) + ")");
}

Result<std::unique_ptr<VulkanContext>> VulkanContext::create(const glfw::Window& window, bool validate) {
  DERMIS_ASSIGN_OR_RETURN(std::vector<std::string> surfaceExtensions,
                          glfw::requiredVulkanInstanceExtensions());
  uint32_t loaderVersion = VK_API_VERSION_1_0;
  vkEnumerateInstanceVersion(&loaderVersion);
  if (loaderVersion < VK_API_VERSION_1_3)
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceVersionTooLow,
                     "the Vulkan loader offers " + std::to_string(VK_API_VERSION_MAJOR(loaderVersion)) + "." +
                         std::to_string(VK_API_VERSION_MINOR(loaderVersion)) + "; dermis-view needs 1.3");
  if (validate && !hasLayer(kValidationLayer))
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceMissingFeature,
                     std::string("--validate: ") + kValidationLayer +
                         " is not installed (Debian: vulkan-validationlayers)");

  // Owned from here: the destructor takes down whatever was created.
  std::unique_ptr<VulkanContext> context(new VulkanContext());
  std::vector<const char*> extensions;
  for (const std::string& name : surfaceExtensions) extensions.push_back(name.c_str());
  if (validate) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "dermis-view";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instanceInfo.pApplicationInfo = &app;
  instanceInfo.enabledExtensionCount = uint32_t(extensions.size());
  instanceInfo.ppEnabledExtensionNames = extensions.data();
  if (validate) {
    instanceInfo.enabledLayerCount = 1;
    instanceInfo.ppEnabledLayerNames = &kValidationLayer;
  }
  const VkResult created = vkCreateInstance(&instanceInfo, nullptr, &context->instance);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER || created == VK_ERROR_EXTENSION_NOT_PRESENT) {
    std::string names;
    for (const char* name : extensions) names += std::string(names.empty() ? "" : ", ") + name;
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                     "no Vulkan 1.3 driver with the instance extensions " + names +
                         " (vkCreateInstance: VkResult " + std::to_string(int(created)) + ")");
  }
  VIEW_VK(created);
  if (validate) {
    VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger.pfnUserCallback = &countMessage;
    messenger.pUserData = context->validationMessages_.get();
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(context->instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!createMessenger)
      return vulkanError("vkGetInstanceProcAddr(vkCreateDebugUtilsMessengerEXT)",
                         VK_ERROR_EXTENSION_NOT_PRESENT);
    VIEW_VK(createMessenger(context->instance, &messenger, nullptr, &context->messenger_));
    context->debugUtils = true;
  }
  DERMIS_ASSIGN_OR_RETURN(context->surface, glfw::createVulkanSurface(window, context->instance));

  // The first Vulkan 1.3 device with a queue family that does graphics and compute and presents to the
  // window: Dermis records graphics and compute work into the command buffers the viewer presents from.
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(context->instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(context->instance, &count, devices.data());
  std::string rejected;
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(candidate, &properties);
    const std::string name = properties.deviceName;
    if (properties.apiVersion < VK_API_VERSION_1_3) {
      rejected += "; " + name + ": Vulkan below 1.3";
      continue;
    }
    if (!hasDeviceExtension(candidate, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
      rejected += "; " + name + ": no VK_KHR_swapchain";
      continue;
    }
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &families, props.data());
    for (uint32_t f = 0; f < families && !context->physicalDevice; ++f) {
      VkBool32 presents = VK_FALSE;
      vkGetPhysicalDeviceSurfaceSupportKHR(candidate, f, context->surface, &presents);
      if ((props[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (props[f].queueFlags & VK_QUEUE_COMPUTE_BIT) &&
          presents) {
        context->physicalDevice = candidate;
        context->queueFamily = f;
        context->deviceName = name;
      }
    }
    if (context->physicalDevice) break;
    rejected += "; " + name + ": no graphics+compute queue that presents to the window";
  }
  if (!context->physicalDevice)
    return makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                     devices.empty() ? std::string("no Vulkan device (is a driver such as Mesa's lavapipe, "
                                                   "mesa-vulkan-drivers, installed?)")
                                     : "no Vulkan device can present to the window" + rejected);

  VkPhysicalDeviceVulkan13Features available13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 available{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &available13};
  vkGetPhysicalDeviceFeatures2(context->physicalDevice, &available);
  if (!available13.dynamicRendering || !available13.synchronization2)
    return makeError(
        ErrorCode::Unsupported, rhi::MessageId::DeviceMissingFeature,
        context->deviceName + " lacks dynamic rendering or synchronization2, which Dermis needs");
  // What Dermis needs (dynamic rendering, synchronization2) and uses when present (BC5, anisotropy).
  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.dynamicRendering = VK_TRUE;
  features13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
  features.features.textureCompressionBC = available.features.textureCompressionBC;
  features.features.samplerAnisotropy = available.features.samplerAnisotropy;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = context->queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  const char* swapchain = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = 1;
  deviceInfo.ppEnabledExtensionNames = &swapchain;
  VIEW_VK(vkCreateDevice(context->physicalDevice, &deviceInfo, nullptr, &context->device));
  vkGetDeviceQueue(context->device, context->queueFamily, 0, &context->queue);
  context->enabledFeatures = features.features;
  return context;
}

VulkanContext::~VulkanContext() {
  if (device) {
    vkDeviceWaitIdle(device);
    vkDestroyDevice(device, nullptr);
  }
  if (surface) vkDestroySurfaceKHR(instance, surface, nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance, messenger_, nullptr);
  }
  if (instance) vkDestroyInstance(instance, nullptr);
}

}  // namespace dermis::view
