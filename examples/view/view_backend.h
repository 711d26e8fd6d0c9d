// What dermis-view does differently per graphics API: the window and device, submitting Dermis's frame,
// showing a device texture in the window with Dear ImGui's panel over it, reading the window back, and
// presenting. Everything else (scene, camera, lights, panel, options, screenshots) is the Viewer's and
// shared.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "dermis/integrations/glfw_window.h"
#include "dermis/result.h"
#include "dermis/rhi/command_list.h"
#include "dermis/rhi/device.h"
#include "options.h"

namespace dermis::view {

// A device texture to show, fitted to the window at its own aspect ratio. A null texture shows nothing but
// the window's background.
struct ShownTexture {
  rhi::TextureHandle texture;
  rhi::Format format = rhi::Format::Undefined;
  uint32_t width = 0, height = 0;
  float scale = 1.0f;  // multiplies the (linear) value before display encoding
  // Row 0 is the picture's top: the final image on a device with DeviceInfo::originTopLeft (Vulkan). Every
  // intermediate texture, and everything on GL, has row 0 at the bottom (GL's convention, which Dermis's
  // texture-space and shadow passes keep on Vulkan too); the backends show both upright.
  bool topRowFirst = false;
};

struct FrameRequest {
  uint32_t width = 0, height = 0;                   // the window's framebuffer, in pixels
  std::function<Status(rhi::CommandList&)> record;  // Dermis's frame, into a list of the backend's device
  std::function<ShownTexture()> shown;              // asked after `record`: what the window shows
  bool readBack = false;                            // return the window's pixels as presented
};

class ViewBackend {
 public:
  virtual ~ViewBackend() = default;

  virtual glfw::Window& window() = 0;
  virtual rhi::Device& device() = 0;

  // Dear ImGui's context with its GLFW platform backend (callbacks already set on the window are chained) and
  // the API's renderer backend. Once, after the host installed its own GLFW callbacks.
  virtual Status initUi() = 0;
  // Starts a UI frame: after polling events, before any ImGui widget or input query.
  virtual void newUiFrame() = 0;

  // One frame: records and submits `record`, draws `shown` and then ImGui's draw data (ImGui::Render() has
  // been called) into the window, and presents. With readBack, returns the window's pixels as 8-bit RGBA,
  // display-encoded, bottom row first (screenshot.h's convention); otherwise an empty vector.
  virtual Result<std::vector<uint8_t>> drawFrame(const FrameRequest& request) = 0;
};

// --backend gl: a GLFW window with an OpenGL 4.5 core context and the GL device on it.
Result<std::unique_ptr<ViewBackend>> createGlBackend(const glfw::WindowDesc& window);

// --backend vulkan: a GLFW window without a context, a Vulkan instance, device and swapchain owned by the
// viewer, and Dermis's device adopted on them (integrations/vulkan). `validate` enables the Khronos
// validation layer; any message it reports makes drawFrame fail. Unsupported when built without Vulkan.
Result<std::unique_ptr<ViewBackend>> createVulkanBackend(const glfw::WindowDesc& window, bool validate);

}  // namespace dermis::view
