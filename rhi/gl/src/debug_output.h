// The GL debug-message callback of a device: driver messages go to the device's log as DeviceDebugMessage,
// and API errors are counted so tests can require a backend that never misuses GL.
#pragma once

#include <glad/gl.h>

#include <cstdint>

#include "dermis/rhi/log.h"

namespace dermis::rhi::gl {

class DebugOutput {
 public:
  DebugOutput() = default;
  DebugOutput(const DebugOutput&) = delete;
  DebugOutput& operator=(const DebugOutput&) = delete;

  // Enables synchronous debug output (messages arrive on the thread and inside the call that caused them) and
  // installs the callback. The host's callback and enables are remembered: its callback still receives every
  // message, and uninstall() puts everything back. `log` must outlive the installation.
  void install(const GladGLContext& gl, const LogCallback* log);
  void uninstall(const GladGLContext& gl);

  uint32_t errorCount() const { return errors_; }

 private:
  static void GLAD_API_PTR callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                    const GLchar* message, const void* user);
  void forward(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length, const GLchar* message);

  const LogCallback* log_ = nullptr;
  GLDEBUGPROC hostCallback_ = nullptr;
  const void* hostUser_ = nullptr;
  bool installed_ = false;
  bool hostEnabled_ = false;
  bool hostSynchronous_ = false;
  uint32_t errors_ = 0;
};

}  // namespace dermis::rhi::gl
