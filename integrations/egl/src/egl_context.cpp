// Headless context creation: for each display candidate, initialise, pick a config, create the context and
// make it current; the first candidate that gets through all steps wins.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <string>
#include <utility>

#include "dermis/integrations/egl_context.h"
#include "dermis/rhi/gl/gl_device.h"
#include "egl_display.h"

namespace dermis::egl {
namespace {

// What one successful attempt created, handed to the HeadlessContext.
struct Opened {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
  std::string description;
};

// Releases what an attempt created so far unless it is handed over: a failed attempt leaves nothing behind.
class Attempt {
 public:
  explicit Attempt(EGLDisplay display) { opened_.display = display; }
  ~Attempt() {
    if (!initialised_) return;
    if (opened_.context != EGL_NO_CONTEXT) {
      if (eglGetCurrentContext() == opened_.context)
        eglMakeCurrent(opened_.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(opened_.display, opened_.context);
    }
    if (opened_.surface != EGL_NO_SURFACE) eglDestroySurface(opened_.display, opened_.surface);
    releaseDisplay(opened_.display);
  }
  Attempt(const Attempt&) = delete;
  Attempt& operator=(const Attempt&) = delete;

  Opened& opened() { return opened_; }
  void markInitialised() { initialised_ = true; }
  Opened release() {
    initialised_ = false;
    return std::move(opened_);
  }

 private:
  Opened opened_;
  bool initialised_ = false;
};

const char* profileName(GlProfile profile) {
  return profile == GlProfile::Compatibility ? "compatibility" : "core";
}

Error failure(MessageId id, std::string message) {
  return makeError(ErrorCode::Backend, id, std::move(message));
}

// A config for OpenGL; one that can back a pbuffer is preferred, so the no-surfaceless fallback works.
Result<EGLConfig> chooseConfig(EGLDisplay display) {
  for (EGLint surfaceType : {EGLint(EGL_PBUFFER_BIT), EGLint(EGL_DONT_CARE)}) {
    const EGLint attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, surfaceType,
                                 EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, attributes, &config, 1, &count))
      return failure(MessageId::EglNoConfig, eglFailure("eglChooseConfig"));
    if (count > 0) return config;
  }
  return failure(MessageId::EglNoConfig, "eglChooseConfig found no config that renders OpenGL");
}

Result<EGLContext> createContext(EGLDisplay display, EGLConfig config, const HeadlessContextDesc& desc,
                                 const char* extensions) {
  // Robust contexts report GPU resets through glGetGraphicsResetStatus (the device turns that into
  // DeviceLost); drivers that refuse the attribute get a plain context.
  const bool robustness = hasToken(extensions, "EGL_EXT_create_context_robustness");
  std::string errors;
  for (bool robust : {robustness, false}) {
    EGLint attributes[16];
    int n = 0;
    attributes[n++] = EGL_CONTEXT_MAJOR_VERSION;
    attributes[n++] = desc.majorVersion;
    attributes[n++] = EGL_CONTEXT_MINOR_VERSION;
    attributes[n++] = desc.minorVersion;
    if (desc.majorVersion > 3 || (desc.majorVersion == 3 && desc.minorVersion >= 2)) {
      attributes[n++] = EGL_CONTEXT_OPENGL_PROFILE_MASK;
      attributes[n++] = desc.profile == GlProfile::Compatibility
                            ? EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT
                            : EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT;
    }
    if (desc.debug) {
      attributes[n++] = EGL_CONTEXT_FLAGS_KHR;
      attributes[n++] = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR;
    }
    if (robust) {
      attributes[n++] = EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY_EXT;
      attributes[n++] = EGL_LOSE_CONTEXT_ON_RESET_EXT;
    }
    attributes[n++] = EGL_NONE;
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (context != EGL_NO_CONTEXT) return context;
    errors +=
        (errors.empty() ? "" : "; ") + eglFailure(robust ? "eglCreateContext (robust)" : "eglCreateContext");
    if (!robust) break;
  }
  return failure(MessageId::EglContext, "OpenGL " + std::to_string(desc.majorVersion) + "." +
                                            std::to_string(desc.minorVersion) + " " +
                                            profileName(desc.profile) + ": " + errors);
}

// Surfaceless first (EGL_KHR_surfaceless_context); otherwise, or if that fails, a 1x1 pbuffer.
Status makeCurrentHeadless(Opened& opened, EGLConfig config, const char* extensions) {
  std::string errors;
  if (hasToken(extensions, "EGL_KHR_surfaceless_context")) {
    if (eglMakeCurrent(opened.display, EGL_NO_SURFACE, EGL_NO_SURFACE, opened.context)) return okStatus();
    errors = eglFailure("eglMakeCurrent without a surface") + "; ";
  }
  const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
  opened.surface = eglCreatePbufferSurface(opened.display, config, size);
  if (opened.surface == EGL_NO_SURFACE)
    return failure(MessageId::EglMakeCurrent, errors + eglFailure("eglCreatePbufferSurface (1x1 fallback)"));
  if (!eglMakeCurrent(opened.display, opened.surface, opened.surface, opened.context))
    return failure(MessageId::EglMakeCurrent, errors + eglFailure("eglMakeCurrent with a 1x1 pbuffer"));
  return okStatus();
}

std::string glString(unsigned name) {
  // glGetString through EGL, to describe the context without linking GL.
  using GetString = const unsigned char* (*)(unsigned);
  auto getString = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
  const unsigned char* text = getString ? getString(name) : nullptr;
  return text ? reinterpret_cast<const char*>(text) : "?";
}

Result<Opened> openOn(const DisplayCandidate& candidate, const HeadlessContextDesc& desc) {
  Attempt attempt(candidate.display);
  EGLint major = 0, minor = 0;
  if (!retainDisplay(candidate.display, major, minor))
    return failure(MessageId::EglInitialize, eglFailure("eglInitialize"));
  attempt.markInitialised();
  Opened& opened = attempt.opened();

  const char* apis = eglQueryString(candidate.display, EGL_CLIENT_APIS);
  if (!hasToken(apis, "OpenGL"))
    return failure(
        MessageId::EglNoConfig,
        std::string("the display offers no desktop OpenGL (client APIs: ") + (apis ? apis : "none") + ")");
  if (!eglBindAPI(EGL_OPENGL_API))
    return failure(MessageId::EglContext, eglFailure("eglBindAPI(EGL_OPENGL_API)"));
  const char* extensions = eglQueryString(candidate.display, EGL_EXTENSIONS);
  DERMIS_ASSIGN_OR_RETURN(EGLConfig config, chooseConfig(candidate.display));
  DERMIS_ASSIGN_OR_RETURN(opened.context, createContext(candidate.display, config, desc, extensions));
  DERMIS_TRY(makeCurrentHeadless(opened, config, extensions));

  const char* vendor = eglQueryString(candidate.display, EGL_VENDOR);
  opened.description = candidate.platform + " | EGL " + std::to_string(major) + "." + std::to_string(minor) +
                       " " + (vendor ? vendor : "?") + " | " + glString(0x1F01 /* GL_RENDERER */) + " | " +
                       glString(0x1F02 /* GL_VERSION */);
  return attempt.release();
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(const HeadlessContextDesc& desc) {
  std::string tried;
  std::string notes;
  // The failure that got furthest decides the id: the Egl* ids are numbered in step order.
  MessageId furthest = MessageId::EglNoDisplay;
  for (DisplaySource source : kDisplaySources) {
    for (const DisplayCandidate& candidate : headlessDisplays(source, notes)) {
      Result<Opened> opened = openOn(candidate, desc);
      if (opened.ok()) {
        std::unique_ptr<HeadlessContext> context(new HeadlessContext());
        context->display_ = opened->display;
        context->context_ = opened->context;
        context->surface_ = opened->surface;
        context->description_ = std::move(opened->description);
        return context;
      }
      furthest = std::max(furthest, MessageId(opened.error().id));
      tried += "\n  " + candidate.platform + ": " + opened.error().message;
    }
  }
  std::string message = "no headless EGL display could make an OpenGL " + std::to_string(desc.majorVersion) +
                        "." + std::to_string(desc.minorVersion) + " " + profileName(desc.profile) +
                        " context current";
  message += tried.empty() ? std::string(": no EGL display was found") : tried;
  if (!notes.empty()) message += "\n  (" + notes.substr(0, notes.size() - 2) + ")";
  return failure(furthest, std::move(message));
}

HeadlessContext::~HeadlessContext() {
  // The current context is tracked per client API; ours is an OpenGL one.
  eglBindAPI(EGL_OPENGL_API);
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  releaseDisplay(display_);
}

Status HeadlessContext::makeCurrent() {
  if (!eglBindAPI(EGL_OPENGL_API))
    return failure(MessageId::EglMakeCurrent, eglFailure("eglBindAPI(EGL_OPENGL_API)"));
  if (!eglMakeCurrent(display_, surface_, surface_, context_))
    return failure(MessageId::EglMakeCurrent, eglFailure("eglMakeCurrent"));
  return okStatus();
}

void* HeadlessContext::getProcAddress(const char* name) {
  return reinterpret_cast<void*>(eglGetProcAddress(name));
}

Result<HeadlessGl> createHeadlessGlDevice(const HeadlessContextDesc& desc, rhi::LogCallback log) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<HeadlessContext> context, HeadlessContext::create(desc));
  rhi::emitLog(log, rhi::LogLevel::Info, rhi::MessageId::DeviceInfo,
               "headless EGL context: " + context->description());
  rhi::gl::GlDeviceDesc deviceDesc;
  deviceDesc.getProcAddress = &HeadlessContext::getProcAddress;
  deviceDesc.log = std::move(log);
  deviceDesc.debugOutput = desc.debug;
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::Device> device, rhi::gl::createDevice(deviceDesc));
  return HeadlessGl{std::move(context), std::move(device)};
}

}  // namespace dermis::egl
