// A named snapshot of the GL context state a host can set, for checking that Dermis (or anything else)
// leaves a context as it found it. Includes no GL header. Reading it is slow (thousands of glGet calls,
// every texture unit visited): for tests and for debugging a host integration, not for every frame.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dermis/foundation/result.h"
#include "dermis/integrations/gl_host_message_id.h"
#include "dermis/rhi/gl/gl_device.h"

namespace dermis::gl {

// One piece of state: "GL_BLEND_SRC_RGB[2]" (indexed by draw buffer 2), "unit 3 GL_TEXTURE_BINDING_2D", ...
// Values hold integers, enums, booleans (0/1) and floats exactly.
struct GlStateEntry {
  std::string name;
  std::vector<double> values;
  friend bool operator==(const GlStateEntry&, const GlStateEntry&) = default;
};

using GlStateSnapshot = std::vector<GlStateEntry>;

// Reads the state of the context current on the calling thread through its own function table.
class GlStateReader {
 public:
  // Loads the functions through `getProcAddress` (a context must be current). GlHostLoader on failure.
  static Result<GlStateReader> create(rhi::gl::GetProcAddressFn getProcAddress);
  ~GlStateReader();
  GlStateReader(GlStateReader&&) noexcept;
  GlStateReader& operator=(GlStateReader&&) noexcept;

  // Every binding point (buffers generic and indexed, program, pipeline, vertex array and its element and
  // vertex buffers, each texture unit's targets and sampler, image units, framebuffers and their draw/read
  // buffers, renderbuffer, transform feedback), every enable (per draw buffer and per viewport where
  // indexed), blend, depth, stencil (both faces), rasterisation, multisample, viewports, scissors, masks,
  // clear values, pixel store, read colour clamping, clip control, hints and the debug group depth. On a
  // compatibility-profile context also its own state: alpha test, stipples, point smoothing and sprites,
  // lighting, fog, colour material and sum, colour clamping, shade model, matrix mode, current colour, pixel
  // transfer, and each texture unit's LOD bias, fixed-function enables and environment mode. Raises no GL
  // error on a core or compatibility 4.5 context. Restores the active texture unit it changes while reading.
  GlStateSnapshot read() const;

 private:
  struct Impl;
  explicit GlStateReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// "GL_DEPTH_FUNC: 515 -> 513" for every entry whose values differ, or that only one snapshot has.
std::vector<std::string> differences(const GlStateSnapshot& before, const GlStateSnapshot& after);

}  // namespace dermis::gl
