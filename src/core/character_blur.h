// The blur step of a character's frame, whichever kernel RenderSettings::blurKernel selects: the kernel's
// sizes from the profile, the dilation band they need, the stretch map they read (made again only when
// stale), and the pass that runs. The frame plan derives the BlurFrame (planBlur); frame.cpp allocates the
// stretch and scratch textures with the light texture's, calls prepare(), then recordStretch() (when
// BlurFrame::stretchNeeded) after the dilation and record() where the blur goes.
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

// The blur of character `c` at a light texture of lightWidth texels across (the character's finest texel
// grows as the coverage-sized texture shrinks): checks the blur settings and derives the kernel and band.
// `resized`: the stretch map is (re)made at the new size this frame.
Result<BlurFrame> planBlur(const Character& c, const RenderSettings& settings, uint32_t lightWidth,
                           bool resized);

class BlurStep {
 public:
  static Result<BlurStep> create(rhi::Device& device, ShaderCache& shaders);

  // Creates the pass the kernel needs (the separable kernels' Gaussian pass on first use). Nothing is
  // recorded.
  Status prepare(rhi::Device& device, ShaderCache& shaders, const RenderSettings& settings);

  // Rasterises the stretch map and, when the frame dilates, dilates it with frame.bandTexels by the seeds the
  // light's dilation left this frame (DilationPass::recordResolve; call after it). Leaves it in ShaderRead;
  // the caller marks it fresh (Character::stretchStale, stretchBand) once the whole frame recorded.
  void recordStretch(rhi::CommandList& list, const DilationPass& dilation, const Character& c,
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
