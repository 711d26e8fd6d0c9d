#include "debug_output.h"

#include <mutex>
#include <string>
#include <unordered_set>

namespace dermis::rhi::gl {
namespace {

const char* sourceName(GLenum source) {
  switch (source) {
    case GL_DEBUG_SOURCE_API:
      return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
      return "window system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER:
      return "shader compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY:
      return "third party";
    case GL_DEBUG_SOURCE_APPLICATION:
      return "application";
    default:
      return "other";
  }
}

const char* typeName(GLenum type) {
  switch (type) {
    case GL_DEBUG_TYPE_ERROR:
      return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
      return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
      return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY:
      return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
      return "performance";
    case GL_DEBUG_TYPE_MARKER:
      return "marker";
    default:
      return "other";
  }
}

const char* severityName(GLenum severity) {
  switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH:
      return "high";
    case GL_DEBUG_SEVERITY_MEDIUM:
      return "medium";
    case GL_DEBUG_SEVERITY_LOW:
      return "low";
    default:
      return "notification";
  }
}

LogLevel severityLevel(GLenum severity) {
  switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH:
    case GL_DEBUG_SEVERITY_MEDIUM:
      return LogLevel::Warning;
    case GL_DEBUG_SEVERITY_LOW:
      return LogLevel::Info;
    default:
      return LogLevel::Debug;
  }
}

// Installed callbacks of live devices. Several devices on one context chain their callbacks, and when they
// are not destroyed in reverse order a chain (or the context) can still name a destroyed one: such calls are
// dropped.
std::mutex& liveMutex() {
  static std::mutex mutex;
  return mutex;
}

std::unordered_set<const void*>& live() {
  static std::unordered_set<const void*> objects;
  return objects;
}

bool isLive(const void* object) {
  std::lock_guard lock(liveMutex());
  return live().count(object) != 0;
}

}  // namespace

void DebugOutput::install(const GladGLContext& gl, const LogCallback* log) {
  log_ = log;
  void* hostCallback = nullptr;
  void* hostUser = nullptr;
  gl.GetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &hostCallback);
  gl.GetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &hostUser);
  hostCallback_ = reinterpret_cast<GLDEBUGPROC>(hostCallback);
  hostUser_ = hostUser;
  hostEnabled_ = gl.IsEnabled(GL_DEBUG_OUTPUT);
  hostSynchronous_ = gl.IsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  gl.Enable(GL_DEBUG_OUTPUT);
  gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  {
    std::lock_guard lock(liveMutex());
    live().insert(this);
  }
  gl.DebugMessageCallback(&DebugOutput::callback, this);
  installed_ = true;
}

void DebugOutput::uninstall(const GladGLContext& gl) {
  if (!installed_) return;
  {
    std::lock_guard lock(liveMutex());
    live().erase(this);
  }
  installed_ = false;
  // Someone installed a callback over ours (maybe another device chaining to us): leave theirs in place.
  void* current = nullptr;
  void* currentUser = nullptr;
  gl.GetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &current);
  gl.GetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &currentUser);
  if (reinterpret_cast<GLDEBUGPROC>(current) != &DebugOutput::callback || currentUser != this) return;
  gl.DebugMessageCallback(hostCallback_, hostUser_);
  if (!hostSynchronous_) gl.Disable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  if (!hostEnabled_) gl.Disable(GL_DEBUG_OUTPUT);
}

void GLAD_API_PTR DebugOutput::callback(GLenum source, GLenum type, GLuint id, GLenum severity,
                                        GLsizei length, const GLchar* message, const void* user) {
  if (!isLive(user)) return;
  // GL passes the pointer back as const; the object itself is not const.
  auto* self = const_cast<DebugOutput*>(static_cast<const DebugOutput*>(user));
  self->forward(source, type, id, severity, length, message);
  if (self->hostCallback_) self->hostCallback_(source, type, id, severity, length, message, self->hostUser_);
}

void DebugOutput::forward(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                          const GLchar* message) {
  // Our own debug groups echo back as push/pop messages; they carry nothing new.
  if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
  // Compiler errors arrive here as GL_DEBUG_TYPE_ERROR too, but the backend returns them as
  // ShaderCompileFailed with file names resolved; they are neither counted nor logged as errors.
  const bool apiError = type == GL_DEBUG_TYPE_ERROR && source != GL_DEBUG_SOURCE_SHADER_COMPILER;
  if (apiError) ++errors_;
  const LogLevel level = apiError                                    ? LogLevel::Error
                         : source == GL_DEBUG_SOURCE_SHADER_COMPILER ? LogLevel::Debug
                                                                     : severityLevel(severity);
  std::string text = "GL ";
  text.append(sourceName(source)).append(" ").append(typeName(type)).append(" ").append(std::to_string(id));
  text.append(" (").append(severityName(severity)).append("): ");
  text.append(message, length >= 0 ? size_t(length) : std::char_traits<char>::length(message));
  emitLog(*log_, level, MessageId::DeviceDebugMessage, text);
}

}  // namespace dermis::rhi::gl
