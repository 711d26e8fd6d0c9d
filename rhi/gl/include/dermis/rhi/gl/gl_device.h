// The OpenGL 4.5 core backend of the RHI. Includes no GL header: the backend loads its own function table
// through the host's getProcAddress, so hosts keep whatever GL loader they use.
//
// Host contract: the device wraps the GL context that is current when createDevice() is called, and every
// later call (the device's destructor included) must happen on a thread where that same context is current.
// submit() sets the GL state it needs itself. It restores what hosts most often rely on: clip control (the
// device renders with GL_LOWER_LEFT / GL_ZERO_TO_ONE), GL_FRAMEBUFFER_SRGB, the draw framebuffer binding, the
// pixel pack/unpack state and the debug group stack. Everything else (program, vertex array, texture,
// sampler, image and buffer bindings, viewport, scissor, depth/blend/cull enables) is left as the last
// command set it, so a host sharing the context re-binds its own state after submit().
#pragma once

#include <cstdint>
#include <memory>

#include "dermis/rhi/device.h"

namespace dermis::rhi::gl {

// eglGetProcAddress, glfwGetProcAddress, wglGetProcAddress wrapped to return core functions too, ...
using GetProcAddressFn = void* (*)(const char* name);

struct GlDeviceDesc {
  GetProcAddressFn getProcAddress = nullptr;
  LogCallback log;  // empty: warnings and errors go to stderr
  // Installs a GL debug-message callback (GL_DEBUG_OUTPUT_SYNCHRONOUS) that forwards driver messages to the
  // log as DeviceDebugMessage; the host's own callback, if any, is still called and is restored on
  // destruction.
  bool debugOutput = true;
};

// Wraps the GL context current on the calling thread (the host's or ours). Fails with DeviceVersionTooLow
// (naming the version found) below OpenGL 4.5, DeviceLoaderFailed if no context is current or functions the
// backend needs are missing.
Result<std::unique_ptr<Device>> createDevice(const GlDeviceDesc& desc);

// How many GL_DEBUG_TYPE_ERROR messages the driver has sent this device's debug callback: API misuse, which
// a correct backend never causes (shader compiler messages are not counted: they come back as
// ShaderCompileFailed). 0 for devices of other backends, or with debugOutput off.
uint32_t debugErrorCount(const Device& device);

// The GL texture name behind `texture`, for hosts that draw or blit a device's texture themselves (a
// viewer presenting the final image). 0 for devices of other backends and for null or stale handles. The
// texture stays the device's: hosts may sample it with their own sampler object but must not delete it or
// change its parameters, and should use it only while it is in ShaderRead.
uint32_t nativeTexture(const Device& device, TextureHandle texture);

}  // namespace dermis::rhi::gl
