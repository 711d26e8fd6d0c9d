// Dear ImGui's lifetime in dermis-view: the context with Debian's GLFW and OpenGL 3 backends (both compiled
// into libimgui.a), on the window's current GL context.
#pragma once

#include <memory>

#include "dermis/result.h"

struct GLFWwindow;

namespace dermis::view {

class UiContext {
 public:
  // Installs ImGui's GLFW callbacks on `window`; callbacks the host set before are chained, not replaced.
  static Result<std::unique_ptr<UiContext>> create(GLFWwindow* window);
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;

  // Starts a UI frame: after polling events, before any ImGui widget or input query.
  void newFrame();
  // Draws the frame's widgets over whatever the back buffer holds.
  void render();

 private:
  UiContext() = default;
  bool glfwBackend_ = false;
  bool openGlBackend_ = false;
};

}  // namespace dermis::view
