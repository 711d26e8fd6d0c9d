// The one place the stability suite creates a device. Every GL-dependent stability test is parameterised by
// backend name and asks this factory for its device, so the whole suite runs again over another backend by
// adding its name to stabilityBackends() and a branch to createStabilityDevice() (the Vulkan backend, once it
// lands).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dermis/result.h"
#include "dermis/rhi/device.h"

namespace dermis::stability {

// A device with whatever keeps it alive (a headless context for GL). The device is destroyed first.
class StabilityDevice {
 public:
  virtual ~StabilityDevice() = default;
  virtual rhi::Device& device() = 0;
  // API-misuse errors the driver reported so far (GL: KHR_debug error-type messages); a stability case must
  // leave it at 0, since extreme inputs must not make the plugin issue invalid calls.
  virtual uint32_t driverErrorCount() const = 0;
};

// The backends the suite runs over, by name: "gl" (OpenGL 4.5 through headless EGL; Mesa llvmpipe on CI).
const std::vector<std::string>& stabilityBackends();

// A fresh device of `backend` (one of stabilityBackends()). Errors name the backend and the failing step.
Result<std::unique_ptr<StabilityDevice>> createStabilityDevice(const std::string& backend);

}  // namespace dermis::stability
