#include "egl_display.h"

#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>

namespace dermis::egl {
namespace {

const char* eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "unknown EGL error";
  }
}

std::mutex& displayMutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<EGLDisplay, int>& displayUsers() {
  static std::map<EGLDisplay, int> users;
  return users;
}

template <class Fn>
Fn eglFunction(const char* name) {
  return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

}  // namespace

bool hasToken(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const size_t end = std::min(rest.find(' '), rest.size());
    if (rest.substr(0, end) == name) return true;
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  return false;
}

std::string eglFailure(std::string_view call) {
  const EGLint error = eglGetError();
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", unsigned(error));
  return std::string(call) + " failed with " + eglErrorName(error) + " (" + code + ")";
}

std::vector<DisplayCandidate> headlessDisplays(DisplaySource source, std::string& notes) {
  std::vector<DisplayCandidate> candidates;
  if (source == DisplaySource::Default) {
    if (EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY); display != EGL_NO_DISPLAY)
      candidates.push_back({display, "EGL_DEFAULT_DISPLAY"});
    else
      notes += "EGL_DEFAULT_DISPLAY: " + eglFailure("eglGetDisplay") + "; ";
    return candidates;
  }

  // Client extensions exist only with EGL_EXT_client_extensions; a null list means no platform extension.
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  eglGetError();  // clears EGL_BAD_DISPLAY left by an EGL without client extensions
  auto getPlatformDisplay = eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  const char* platform =
      source == DisplaySource::Devices ? "EGL_EXT_platform_device" : "EGL_MESA_platform_surfaceless";
  if (!getPlatformDisplay || !hasToken(client, "EGL_EXT_platform_base") || !hasToken(client, platform)) {
    notes += std::string(platform) + " is not offered; ";
    return candidates;
  }

  if (source == DisplaySource::MesaSurfaceless) {
    if (EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        display != EGL_NO_DISPLAY)
      candidates.push_back({display, "Mesa surfaceless"});
    else
      notes += "Mesa surfaceless: " + eglFailure("eglGetPlatformDisplayEXT") + "; ";
    return candidates;
  }

  auto queryDevices = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryDeviceString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  EGLint count = 0;
  if (!queryDevices || !queryDevices(0, nullptr, &count) || count <= 0) {
    eglGetError();
    notes += "EGL_EXT_platform_device lists no device; ";
    return candidates;
  }
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  queryDevices(count, devices.data(), &count);
  devices.resize(size_t(std::max(count, 0)));
  // A GPU machine with Mesa installed also lists Mesa's software device; the GPU should win.
  auto isSoftware = [&](EGLDeviceEXT device) {
    return queryDeviceString &&
           hasToken(queryDeviceString(device, EGL_EXTENSIONS), "EGL_MESA_device_software");
  };
  std::stable_partition(devices.begin(), devices.end(), [&](EGLDeviceEXT d) { return !isSoftware(d); });
  for (size_t i = 0; i < devices.size(); ++i) {
    std::string name = "EGL device " + std::to_string(i) + " of " + std::to_string(devices.size());
    if (isSoftware(devices[i])) name += " (Mesa software)";
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (display != EGL_NO_DISPLAY)
      candidates.push_back({display, std::move(name)});
    else
      notes += name + ": " + eglFailure("eglGetPlatformDisplayEXT") + "; ";
  }
  return candidates;
}

bool retainDisplay(EGLDisplay display, EGLint& major, EGLint& minor) {
  std::lock_guard lock(displayMutex());
  // Initialising an initialised display only returns its version again.
  if (!eglInitialize(display, &major, &minor)) return false;
  ++displayUsers()[display];
  return true;
}

void releaseDisplay(EGLDisplay display) {
  std::lock_guard lock(displayMutex());
  auto it = displayUsers().find(display);
  if (it == displayUsers().end() || --it->second > 0) return;
  displayUsers().erase(it);
  eglTerminate(display);
}

}  // namespace dermis::egl
