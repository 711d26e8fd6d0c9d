// Dear ImGui's lifetime in dermis-view: the context and Debian's GLFW platform backend (compiled into
// libimgui.a). The renderer backend (OpenGL 3 or Vulkan) belongs to the view backend, which initialises it
// after this and shuts it down before this is destroyed.
#pragma once

#include <memory>

#include "dermis/result.h"

struct GLFWwindow;

namespace dermis::view {

class UiContext {
 public:
  enum class Api { OpenGl, Vulkan };

  // Installs ImGui's GLFW callbacks on `window`; callbacks the host set before are chained, not replaced.
  static Result<std::unique_ptr<UiContext>> create(GLFWwindow* window, Api api);
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;

  // The platform half of a UI frame, after the renderer backend's NewFrame: input, then ImGui::NewFrame.
  void newFrame();

 private:
  UiContext() = default;
  bool glfwBackend_ = false;
};

}  // namespace dermis::view
