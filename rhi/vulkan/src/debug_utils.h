// VK_EXT_debug_utils: object names, command-buffer labels, and (for devices that create their own instance
// with validation) a messenger that forwards validation messages to the log and counts them.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>

#include "dermis/rhi/log.h"

namespace dermis::rhi::vulkan {

class DebugUtils {
 public:
  // Looks the entry points up; without them every call below is a no-op.
  void load(VkInstance instance);
  bool available() const { return setName_ != nullptr; }

  // Creates the messenger; `log` must outlive it. Messages of warning severity and above are counted.
  VkResult installMessenger(VkInstance instance, const LogCallback* log);
  void uninstallMessenger(VkInstance instance);
  // The create-info of the messenger, also chained into VkInstanceCreateInfo so instance creation itself is
  // checked.
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo(const LogCallback* log);
  uint32_t messageCount() const { return count_.load(); }

  void name(VkDevice device, VkObjectType type, uint64_t handle, const std::string& name) const;
  void beginLabel(VkCommandBuffer commandBuffer, std::string_view label) const;
  void endLabel(VkCommandBuffer commandBuffer) const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT types,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                 void* user);
  struct Sink {
    const LogCallback* log = nullptr;
    std::atomic<uint32_t>* count = nullptr;
  };

  PFN_vkSetDebugUtilsObjectNameEXT setName_ = nullptr;
  PFN_vkCmdBeginDebugUtilsLabelEXT beginLabel_ = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT endLabel_ = nullptr;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  Sink sink_;
  std::atomic<uint32_t> count_{0};
};

}  // namespace dermis::rhi::vulkan
