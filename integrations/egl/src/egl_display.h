// EGL displays for headless rendering: which ones to try, in what order, and process-wide reference counts so
// that one context's teardown never terminates a display another context still uses (EGL displays are
// per-process singletons, and eglTerminate is not reference-counted before EGL_KHR_display_reference).
#pragma once

#include <EGL/egl.h>

#include <string>
#include <string_view>
#include <vector>

namespace dermis::egl {

struct DisplayCandidate {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;  // for messages: "EGL device 0 of 2", "Mesa surfaceless", "EGL_DEFAULT_DISPLAY"
};

// The display sources, in the order they are tried; a later source is only queried when the earlier ones
// failed, since merely asking for some displays can load drivers.
enum class DisplaySource { Devices, MesaSurfaceless, Default };
inline constexpr DisplaySource kDisplaySources[] = {DisplaySource::Devices, DisplaySource::MesaSurfaceless,
                                                    DisplaySource::Default};

// The displays of one source (EGL devices: hardware before Mesa's software device). `notes` collects why a
// source gave none.
std::vector<DisplayCandidate> headlessDisplays(DisplaySource source, std::string& notes);

// eglInitialize, counted: true and the version on success.
bool retainDisplay(EGLDisplay display, EGLint& major, EGLint& minor);
// Terminates the display when the last retain is released.
void releaseDisplay(EGLDisplay display);

// Whether a space-separated extension (or client API) list holds `name` as a whole word.
bool hasToken(const char* list, std::string_view name);

// "eglInitialize failed with EGL_NOT_INITIALIZED (0x3001)", reading eglGetError().
std::string eglFailure(std::string_view call);

}  // namespace dermis::egl
