// The OpenGL 4.5 backend of the RHI, on core- and compatibility-profile contexts. Includes no GL header:
// the backend loads its own function table through the host's getProcAddress, so hosts keep whatever GL
// loader they use.
//
// Host contract: the device wraps the GL context that is current when createDevice() is called, and every
// later call (the device's destructor included) must happen on a thread where that same context is current.
//
// State: every call leaves the context's state as the host had it. submit() queries (glGet*) each piece of
// state its commands may change before running them and restores it afterwards: enables, clip control,
// polygon mode, cull and front face, polygon offset, depth function and mask, viewport/depth range/scissor 0,
// blend and colour mask of draw buffers 0-7, program, vertex array, draw framebuffer, the uniform and
// storage buffer bindings (indexed and generic), texture/sampler units and image units the list uses, and
// the active texture unit. State no command sets but that would change what Dermis draws is saved, set to
// its default and restored as well: polygon smoothing and read colour clamping, and on compatibility
// contexts the alpha test, polygon and line stipple, point smoothing and sprites, fragment and vertex colour
// clamping and the LOD bias of the texture units the list uses (fixed-function lighting, fog, texturing and
// the like are replaced by Dermis's shaders and left alone). Transfers (writeTexture, readbacks) save and
// restore the pixel pack/unpack parameters and buffer bindings, and on compatibility contexts the pixel
// transfer scales, biases and colour map. Resource creation and destruction use direct state access only and
// bind nothing. The debug group stack is balanced. Exceptions, for the device's lifetime only: with
// GlDeviceDesc::debugOutput, GL_DEBUG_OUTPUT and GL_DEBUG_OUTPUT_SYNCHRONOUS are enabled and the debug
// callback is chained (restored by the destructor). GL error flags the host left pending when createBuffer,
// createTexture or submit starts are cleared (so that their allocation checks read only Dermis's errors) and
// logged as the host's (DeviceDebugMessage warnings); no other call leaves or clears an error flag.
// docs/integration.md measures what saving costs.
//
// The backend keeps no copy of context state between calls, so a host may change any state between Dermis
// calls without telling it. What it does remember about host objects is what importTexture() checked; see
// resetStateCache().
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
  // Wraps the device in the RHI's validation layer (rhi/validation), which refuses misuse with the message
  // ids and codes every backend shares. Off: the bare backend device, for a release host that vouches for
  // its calls and wants no checking per command; misuse is then undefined, as with GL itself.
  bool validateUsage = true;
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

// Adopts a host's GL_TEXTURE_2D texture (of the device's context, or one sharing objects with it) as a
// TextureHandle Dermis renders into, samples or copies like its own, e.g. as FrameTarget::color/depth.
// `desc` says what it is: format (internal format must match: RGBA16F is GL_RGBA16F, D32F is
// GL_DEPTH_COMPONENT32F, ...), size, mip levels (each checked against the texture) and the usage Dermis
// may put it to; the texture's base level must be 0 and its swizzle the identity. The texture stays the
// host's: destroy() (or rhi::Owned) forgets the handle and never deletes or relabels the texture. The host
// must not delete or respecify it while the handle lives, and must order its own use of the texture
// around submit() as it would any GL work (same context: GL orders it). Errors: GlImportWrongDevice,
// GlImportNotTexture, GlImportMismatch (naming the difference), and createTexture's description errors.
Result<TextureHandle> importTexture(Device& device, uint32_t glTexture, const TextureDesc& desc);

// For hosts that changed GL objects behind Dermis's back. Context state needs no reset (nothing of it is
// cached: see the contract above). What is cached: framebuffer objects around the textures render passes
// used, and each imported texture's checked description. This deletes the cached framebuffers (recreated on
// the next render pass) and checks every imported texture again; GlImportChanged names the first one the
// host deleted or respecified (destroy its handle, and import it again if it was respecified). Cheap: a few
// glGet calls per imported texture.
Status resetStateCache(Device& device);

}  // namespace dermis::rhi::gl
