// The blur step of a character's frame, whichever kernel RenderSettings::blurKernel selects: the kernel's
// sizes from the profile, the dilation band they need, the stretch map they read (made again only when
// stale), and the pass that runs. frame.cpp calls prepare() before dilation (for the band), then
// recordStretch() (when BlurFrame::stretchNeeded) and record() where the blur goes.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "core/blur_kernel.h"
#include "core/character.h"
#include "core/shader_cache.h"
#include "passes/blur_pass.h"
#include "passes/dilation_pass.h"
#include "passes/gaussian_blur_pass.h"
#include "passes/stretch_pass.h"

namespace dermis {

struct BlurFrame {
  double finestMmPerTexel = 1.0;  // the character's finest texel in its current transform
  uint32_t bandTexels = 2;        // dilation band the kernel needs (2 with the blur off, as before)
  std::optional<SeparableKernel> separable;  // the separable kernels' steps
  bool stretchNeeded = false;                // the stretch map is stale for this frame
};

class BlurStep {
 public:
  static Result<BlurStep> create(rhi::Device& device, ShaderCache& shaders);

  // Checks the blur settings, derives the kernel and allocates what it needs: the character's stretch maps,
  // and for separable kernels the Gaussian pass and the character's scratch. Nothing is recorded.
  Result<BlurFrame> prepare(rhi::Device& device, ShaderCache& shaders, Character& c,
                            const RenderSettings& settings);

  // Rasterises the stretch map and, when the frame dilates, dilates it with frame.bandTexels by the seeds the
  // light's dilation left this frame (DilationPass::recordResolve; call after it). Leaves it in ShaderRead
  // and marks it fresh.
  void recordStretch(rhi::CommandList& list, const DilationPass& dilation, Character& c,
                     const BlurFrame& frame, bool dilate) const;

  // Records the selected kernel from `source` (the dilated light when `dilate`) into c.blurred.
  Status record(rhi::CommandList& list, rhi::Device& device, ShaderCache& shaders, Character& c,
                const RenderSettings& settings, const BlurFrame& frame, rhi::TextureHandle source,
                bool dilate);

 private:
  StretchPass stretch_;
  std::optional<GaussianBlurPass> gaussian_;  // created by the first frame with a separable kernel
  std::map<uint32_t, BlurPass> poisson_;      // per variant and tap count, created on first use
};

}  // namespace dermis
