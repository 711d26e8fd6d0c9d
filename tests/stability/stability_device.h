// The one place the stability suite creates a device. Every GPU stability test is parameterised by backend
// name and asks this factory for its device, so the whole suite runs over every backend of
// stabilityBackends(): adding one is adding its name there and a branch to createStabilityDevice().
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dermis/result.h"
#include "dermis/rhi/device.h"

namespace dermis::stability {

// A device with whatever keeps it alive (a headless context for GL) and the count of what its driver
// reported.
class StabilityDevice {
 public:
  virtual ~StabilityDevice() = default;
  virtual rhi::Device& device() = 0;
  // Destroys the device (and its context). The counts stay readable afterwards, so what the driver reports
  // on destruction (Vulkan: objects left alive) counts too.
  virtual void destroyDevice() = 0;
  // API-misuse messages the driver reported so far (GL: KHR_debug error-type messages; Vulkan: every
  // VK_LAYER_KHRONOS_validation warning and error); a stability case must leave it at 0, since extreme inputs
  // must not make the plugin issue invalid calls.
  virtual uint32_t driverErrorCount() const = 0;
  // Their texts, one a line (GL: empty, since createCheckedGlDevice already fails the test at the GL call
  // that caused the error, with the driver's text).
  virtual std::string driverMessages() const = 0;
};

// The backends the suite runs over, by name: "gl" (OpenGL 4.5 through headless EGL; Mesa llvmpipe on CI) and
// "vulkan" (Vulkan 1.3 with the validation layer; lavapipe unless DERMIS_VULKAN_DEVICE names another device).
const std::vector<std::string>& stabilityBackends();

// A fresh device of `backend` (one of stabilityBackends()). Errors name the backend and the failing step.
Result<std::unique_ptr<StabilityDevice>> createStabilityDevice(const std::string& backend);

// True for the errors of createStabilityDevice that mean this machine or build lacks the backend (no Vulkan
// driver, no suitable device, no validation layer, a build without the Vulkan backend): its cases skip with
// the error's text rather than fail.
bool backendUnavailable(const Error& error);

}  // namespace dermis::stability
