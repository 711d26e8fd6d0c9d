#include "debug_utils.h"

#include <string>

namespace dermis::rhi::vulkan {

void DebugUtils::load(VkInstance instance) {
  setName_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
  beginLabel_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdBeginDebugUtilsLabelEXT"));
  endLabel_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdEndDebugUtilsLabelEXT"));
  if (!setName_ || !beginLabel_ || !endLabel_) setName_ = nullptr, beginLabel_ = nullptr, endLabel_ = nullptr;
}

VkDebugUtilsMessengerCreateInfoEXT DebugUtils::messengerInfo(const LogCallback* log) {
  sink_ = {log, &count_};
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = &DebugUtils::callback;
  info.pUserData = &sink_;
  return info;
}

VkResult DebugUtils::installMessenger(VkInstance instance, const LogCallback* log) {
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) return VK_ERROR_EXTENSION_NOT_PRESENT;
  const VkDebugUtilsMessengerCreateInfoEXT info = messengerInfo(log);
  return create(instance, &info, nullptr, &messenger_);
}

void DebugUtils::uninstallMessenger(VkInstance instance) {
  if (!messenger_) return;
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance, messenger_, nullptr);
  messenger_ = VK_NULL_HANDLE;
}

VKAPI_ATTR VkBool32 VKAPI_CALL DebugUtils::callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                    void* user) {
  const Sink& sink = *static_cast<const Sink*>(user);
  const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  ++*sink.count;
  const std::string text = std::string("Vulkan validation: ") +
                           (data && data->pMessageIdName ? data->pMessageIdName : "") + ": " +
                           (data && data->pMessage ? data->pMessage : "");
  emitLog(sink.log ? *sink.log : LogCallback{}, error ? LogLevel::Error : LogLevel::Warning,
          MessageId::DeviceValidationMessage, text);
  return VK_FALSE;  // never abort the call
}

void DebugUtils::name(VkDevice device, VkObjectType type, uint64_t handle, const std::string& name) const {
  if (!setName_ || name.empty() || !handle) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  setName_(device, &info);
}

void DebugUtils::beginLabel(VkCommandBuffer commandBuffer, std::string_view label) const {
  if (!beginLabel_) return;
  const std::string text(label);
  VkDebugUtilsLabelEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  info.pLabelName = text.c_str();
  beginLabel_(commandBuffer, &info);
}

void DebugUtils::endLabel(VkCommandBuffer commandBuffer) const {
  if (endLabel_) endLabel_(commandBuffer);
}

}  // namespace dermis::rhi::vulkan
