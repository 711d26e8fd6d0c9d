// Headless OpenGL through EGL, with no window system: for tests, batch rendering and servers. Includes no EGL
// or GL header.
#pragma once

#include <memory>
#include <string>

#include "dermis/foundation/result.h"
#include "dermis/integrations/egl_message_id.h"
#include "dermis/rhi/device.h"

namespace dermis::egl {

// Core: only the 4.5 core API. Compatibility: the core API plus the fixed-function state of the
// compatibility profile (what classic engines such as OpenSceneGraph run on), so tests can set that state
// around Dermis.
enum class GlProfile { Core, Compatibility };

struct HeadlessContextDesc {
  int majorVersion = 4;
  int minorVersion = 5;
  bool debug = true;  // a debug context (more driver messages), and GL debug output on the device
  GlProfile profile = GlProfile::Core;  // for 3.2 and later (earlier versions have no profiles)
};

// A GL context of desc.profile with no surface. Displays are tried in order: each EGL device
// (EGL_EXT_platform_device; the usual path on NVIDIA), Mesa's surfaceless platform, then EGL_DEFAULT_DISPLAY.
// The first that initialises, offers OpenGL and creates the context wins.
class HeadlessContext {
 public:
  // Creates the context and makes it current on the calling thread. On failure nothing is left behind, and
  // the error (EglNoDisplay, EglInitialize, EglNoConfig, EglContext, EglMakeCurrent) names the failing step
  // and EGL error of each display tried.
  static Result<std::unique_ptr<HeadlessContext>> create(const HeadlessContextDesc& desc = {});

  // Releases the context if current on this thread, destroys it, and terminates the display once no other
  // HeadlessContext of this process uses it.
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // Makes the context current on the calling thread (it may be current on one thread at a time).
  Status makeCurrent();

  // eglGetProcAddress: GL functions, core ones included; usable as rhi::gl::GetProcAddressFn.
  static void* getProcAddress(const char* name);

  // "EGL device platform (device 0) | EGL 1.5 Mesa Project | llvmpipe (...) | 4.5 (Core Profile) Mesa ...".
  const std::string& description() const { return description_; }

 private:
  HeadlessContext() = default;

  // EGL handles are pointers on every platform; kept as void* so this header needs no EGL header.
  void* display_ = nullptr;
  void* context_ = nullptr;
  void* surface_ = nullptr;  // the 1x1 pbuffer, only without EGL_KHR_surfaceless_context
  std::string description_;
};

// A headless context with a GL device on it. Members are destroyed in reverse order: the device first, while
// its context still exists.
struct HeadlessGl {
  std::unique_ptr<HeadlessContext> context;
  std::unique_ptr<rhi::Device> device;
};

// HeadlessContext::create, then rhi::gl::createDevice on it (debug output as desc.debug).
Result<HeadlessGl> createHeadlessGlDevice(const HeadlessContextDesc& desc = {}, rhi::LogCallback log = {});

}  // namespace dermis::egl
