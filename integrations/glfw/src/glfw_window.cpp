// GLFW initialisation, window and context creation, and the device on top.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <string>
#include <utility>

#include "dermis/integrations/glfw_window.h"
#include "dermis/rhi/gl/gl_device.h"

namespace dermis::glfw {
namespace {

// Windows alive in this process: GLFW is terminated when the last one goes, so a host that closes its only
// window leaves no X connection or thread behind. GLFW is main-thread only, hence no locking.
int liveWindows = 0;

// GLFW keeps the last error per thread; glfwGetError() reads and clears it.
std::string lastGlfwError() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "no GLFW error reported";
  char codeText[32];
  std::snprintf(codeText, sizeof codeText, " (GLFW error 0x%08X)", unsigned(code));
  return (description ? description : "unknown error") + std::string(codeText);
}

Error failure(MessageId id, std::string message) {
  return makeError(ErrorCode::Backend, id, std::move(message));
}

}  // namespace

Result<std::unique_ptr<Window>> Window::create(const WindowDesc& desc) {
  if (desc.width == 0 || desc.height == 0)
    return makeError(ErrorCode::InvalidArgument, MessageId::GlfwWindow,
                     "window size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                         " must be at least 1x1");
  if (liveWindows == 0 && !glfwInit()) return failure(MessageId::GlfwInit, "glfwInit: " + lastGlfwError());

  const bool openGl = desc.api == WindowApi::OpenGl;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, desc.visible ? GLFW_TRUE : GLFW_FALSE);
  if (openGl) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, desc.debug ? GLFW_TRUE : GLFW_FALSE);
    // The device needs no depth or stencil in the window: it renders into its own targets, and hosts present.
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
  } else {
    // No context: a Vulkan swapchain owns the window's pixels.
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  }
  GLFWwindow* window =
      glfwCreateWindow(int(desc.width), int(desc.height), desc.title.c_str(), nullptr, nullptr);
  if (!window) {
    Error error = failure(
        MessageId::GlfwWindow,
        "glfwCreateWindow " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
            (openGl ? " with an OpenGL 4.5 core context: " : " without a client API: ") + lastGlfwError());
    if (liveWindows == 0) glfwTerminate();
    return error;
  }
  ++liveWindows;
  if (openGl) {
    glfwMakeContextCurrent(window);
    glfwSwapInterval(desc.vsync ? 1 : 0);
  }
  return std::unique_ptr<Window>(new Window(window));
}

Window::~Window() {
  glfwDestroyWindow(window_);
  if (--liveWindows == 0) glfwTerminate();
}

void Window::makeCurrent() {
  glfwMakeContextCurrent(window_);
}

void* Window::getProcAddress(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

Result<WindowGl> createWindowGlDevice(const WindowDesc& desc, rhi::LogCallback log) {
  if (desc.api != WindowApi::OpenGl)
    return makeError(ErrorCode::InvalidArgument, MessageId::GlfwWindow,
                     "createWindowGlDevice: a GL device needs a window with WindowApi::OpenGl");
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Window> window, Window::create(desc));
  rhi::gl::GlDeviceDesc deviceDesc;
  deviceDesc.getProcAddress = &Window::getProcAddress;
  deviceDesc.log = std::move(log);
  deviceDesc.debugOutput = desc.debug;
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::Device> device, rhi::gl::createDevice(deviceDesc));
  return WindowGl{std::move(window), std::move(device)};
}

}  // namespace dermis::glfw
