#include "stability_device.h"
#include "checked_gl_device.h"

#include <cstdlib>

#include "dermis/integrations/egl_context.h"
#include "dermis/rhi/gl/gl_device.h"

#if DERMIS_STABILITY_WITH_VULKAN
#include <cstring>

#include "dermis/rhi/vulkan/vulkan_device.h"
#endif

namespace dermis::stability {
namespace {

class GlStabilityDevice final : public StabilityDevice {
 public:
  explicit GlStabilityDevice(egl::HeadlessGl gl) : gl_(std::move(gl)) {}
  rhi::Device& device() override { return *gl_.device; }
  void destroyDevice() override {
    if (!gl_.device) return;
    errorsAtDestruction_ = rhi::gl::debugErrorCount(*gl_.device);
    gl_.device.reset();
    gl_.context.reset();
  }
  uint32_t driverErrorCount() const override {
    return gl_.device ? rhi::gl::debugErrorCount(*gl_.device) : errorsAtDestruction_;
  }
  std::string driverMessages() const override { return {}; }

 private:
  egl::HeadlessGl gl_;
  uint32_t errorsAtDestruction_ = 0;
};

#if DERMIS_STABILITY_WITH_VULKAN
// What the validation layer said, kept apart from the device so that it outlives it.
struct ValidationLog {
  uint32_t count = 0;
  std::string texts;
};

class VulkanStabilityDevice final : public StabilityDevice {
 public:
  VulkanStabilityDevice(std::unique_ptr<ValidationLog> log, std::unique_ptr<rhi::Device> device)
      : log_(std::move(log)), device_(std::move(device)) {}
  rhi::Device& device() override { return *device_; }
  void destroyDevice() override { device_.reset(); }
  uint32_t driverErrorCount() const override { return log_->count; }
  std::string driverMessages() const override { return log_->texts; }

 private:
  std::unique_ptr<ValidationLog> log_;  // before the device: the device reports into it until destroyed
  std::unique_ptr<rhi::Device> device_;
};

bool hasValidationLayer() {
  uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  if (vkEnumerateInstanceLayerProperties(&count, layers.data()) != VK_SUCCESS) return false;
  for (const VkLayerProperties& layer : layers)
    if (std::strcmp(layer.layerName, "VK_LAYER_KHRONOS_validation") == 0) return true;
  return false;
}

Result<std::unique_ptr<StabilityDevice>> createVulkanStabilityDevice() {
  // Without the layer the backend would run unvalidated and driverErrorCount() would prove nothing.
  if (!hasValidationLayer())
    return rhi::makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                          "VK_LAYER_KHRONOS_validation is not installed (Debian: vulkan-validationlayers)");
  auto log = std::make_unique<ValidationLog>();
  const char* name = std::getenv("DERMIS_VULKAN_DEVICE");
  rhi::vulkan::VulkanDeviceDesc desc;
  desc.validation = true;
  desc.deviceNameContains = name && *name ? name : "llvmpipe";  // as tests/vulkan: lavapipe by default
  desc.log = [log = log.get()](const rhi::LogMessage& message) {
    if (message.id != uint32_t(rhi::MessageId::DeviceValidationMessage)) {
      if (message.level >= rhi::LogLevel::Warning) rhi::logToStderr(message);
      return;
    }
    ++log->count;
    log->texts.append("\n  ").append(message.text);
  };
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::Device> device, rhi::vulkan::createDevice(desc));
  return std::unique_ptr<StabilityDevice>(new VulkanStabilityDevice(std::move(log), std::move(device)));
}
#endif

}  // namespace

const std::vector<std::string>& stabilityBackends() {
  static const std::vector<std::string> backends{"gl", "vulkan"};
  return backends;
}

Result<std::unique_ptr<StabilityDevice>> createStabilityDevice(const std::string& backend) {
  if (backend == "gl") {
    DERMIS_ASSIGN_OR_RETURN(egl::HeadlessGl gl, test::createCheckedGlDevice());
    return std::unique_ptr<StabilityDevice>(new GlStabilityDevice(std::move(gl)));
  }
  if (backend == "vulkan") {
#if DERMIS_STABILITY_WITH_VULKAN
    return createVulkanStabilityDevice();
#else
    return rhi::makeError(ErrorCode::Unsupported, rhi::MessageId::DeviceNoVulkanDevice,
                          "built without the Vulkan backend (DERMIS_WITH_VULKAN=OFF)");
#endif
  }
  return makeError(ErrorCode::InvalidArgument, MessageId::RendererSettings,
                   "stability suite: no device factory for backend '" + backend + "'");
}

bool backendUnavailable(const Error& error) {
  // rhi::vulkan::createDevice: no driver or device; none of Vulkan 1.3 (or none named like
  // DERMIS_VULKAN_DEVICE); no dynamic rendering or synchronization2.
  return error.id == uint32_t(rhi::MessageId::DeviceNoVulkanDevice) ||
         error.id == uint32_t(rhi::MessageId::DeviceVersionTooLow) ||
         error.id == uint32_t(rhi::MessageId::DeviceMissingFeature);
}

}  // namespace dermis::stability
