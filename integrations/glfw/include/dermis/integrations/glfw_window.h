// A GLFW window with an OpenGL 4.5 core context, and a GL device on that context; or a window without a
// context for a Vulkan host (glfw_vulkan.h makes its surface). Includes no GLFW, GL or Vulkan header. GLFW
// must be driven from the main thread, so every function here is for the main thread only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "dermis/foundation/result.h"
#include "dermis/integrations/glfw_message_id.h"
#include "dermis/rhi/device.h"

struct GLFWwindow;

namespace dermis::glfw {

// What the window's pixels come from: an OpenGL 4.5 core context, or none (GLFW_NO_API), for hosts that
// present through a Vulkan swapchain on the window's surface.
enum class WindowApi : uint8_t { OpenGl, None };

struct WindowDesc {
  std::string title = "Dermis";
  WindowApi api = WindowApi::OpenGl;
  uint32_t width = 1280;  // in screen coordinates; the framebuffer may be larger on high-DPI displays
  uint32_t height = 720;
  bool visible = true;
  bool debug = true;  // a debug context (more driver messages), and GL debug output on the device; GL only
  bool vsync =
      true;  // swap interval 1; off for benchmarks and batch runs; GL only (Vulkan: the present mode)
};

class Window {
 public:
  // Initialises GLFW on first use, creates the window and (WindowApi::OpenGl) makes its context current on
  // the calling thread. Errors: GlfwInit (no display, no usable platform) or GlfwWindow (no OpenGL 4.5 core
  // context, no window), each with GLFW's own description. Nothing is left behind on failure.
  static Result<std::unique_ptr<Window>> create(const WindowDesc& desc = {});

  // Destroys the window, and terminates GLFW once no other Window of this process exists.
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // For the host's event loop, input and buffer swaps.
  GLFWwindow* handle() const { return window_; }

  // GL windows only; a window without a context has nothing to make current.
  void makeCurrent();

  // glfwGetProcAddress, usable as rhi::gl::GetProcAddressFn (a context must be current).
  static void* getProcAddress(const char* name);

 private:
  explicit Window(GLFWwindow* window) : window_(window) {}
  GLFWwindow* window_ = nullptr;
};

// A window with a GL device on its context. Members are destroyed in reverse order: the device first, while
// its context still exists.
struct WindowGl {
  std::unique_ptr<Window> window;
  std::unique_ptr<rhi::Device> device;
};

// Window::create, then rhi::gl::createDevice on its context (debug output as desc.debug).
Result<WindowGl> createWindowGlDevice(const WindowDesc& desc = {}, rhi::LogCallback log = {});

}  // namespace dermis::glfw
