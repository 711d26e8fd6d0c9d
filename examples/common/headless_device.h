// The device a headless example host runs on, picked by `--backend gl|vulkan`: a headless EGL context with
// the GL device, or a Vulkan device with its own instance. dermis-render and dermis-bench share it so that
// both backends are rendered and timed the same way.
#pragma once

#include <memory>
#include <string_view>

#include "dermis/integrations/egl_context.h"
#include "dermis/result.h"
#include "dermis/rhi/device.h"

namespace dermis::cli {

enum class Backend { Gl, Vulkan };

// "gl" or "vulkan"; anything else is an option error naming the value.
Result<Backend> parseBackend(std::string_view name);

class HeadlessDevice {
 public:
  rhi::Device& device() { return vulkan_ ? *vulkan_ : *gl_.device; }

 private:
  friend Result<HeadlessDevice> createHeadlessDevice(Backend backend);
  egl::HeadlessGl gl_;                   // owns the GL context and device (GL backend)
  std::unique_ptr<rhi::Device> vulkan_;  // Vulkan backend
};

// A device of `backend`; a build without the Vulkan backend answers rhi.device.no_vulkan_device.
Result<HeadlessDevice> createHeadlessDevice(Backend backend);

}  // namespace dermis::cli
