// The separable Gaussian blur kernels (BlurKernel::SeparableSumOfGaussians and SeparableGaussian) in
// compute. A SeparableKernel (model/blur_kernel.h) is a chain of steps; step k blurs step k-1's result along
// u, then v, by its sigma (in mm, per texel turned into texels by the stretch map and scaled by the blur size
// in the light's alpha), and adds weight_k x its result to the output, which starts as the identity weight x
// the light. The kernel is shaders/include/dermis/gaussian_blur.glsl (tap, weight, drop and sub-texel rules).
//
// Cost: 2 dispatches per step (each 1D pass needs the previous one's result over its whole reach); 6 steps at
// most for d'Eon's fit (5 at usual resolutions, where its narrowest Gaussian is sub-texel). Each pass loads
// its work group's rows plus a margin into shared memory (3 texture reads a texel) and reads (taps) x 2
// texels from there per distinct sigma (one set for all channels in the sum of Gaussians);
// docs/performance.md has the cost model. Scratch: three RGBA32F textures of the light's size (Scratch),
// allocated only for characters that use these kernels.
#pragma once

#include <cstdint>
#include <string>

#include "gpu/shader_cache.h"
#include "model/blur_kernel.h"

namespace dermis {

class GaussianBlurPass {
 public:
  static constexpr rhi::Format kScratchFormat = rhi::Format::RGBA32F;
  static constexpr rhi::TextureUsage kScratchUsage = rhi::TextureUsage::Storage | rhi::TextureUsage::Sampled;

  static Result<GaussianBlurPass> create(rhi::Device& device, ShaderCache& shaders);

  // Full-precision intermediates: the horizontal result, the previous step's result and the weighted sum.
  struct ScratchTextures {
    rhi::TextureHandle horizontal, step, sum;
  };
  struct Scratch {
    rhi::OwnedTexture horizontal, step, sum;
    ScratchTextures textures() const { return {horizontal.get(), step.get(), sum.get()}; }
  };
  static Result<Scratch> createScratch(rhi::Device& device, uint32_t width, uint32_t height,
                                       const std::string& name);

  struct Inputs {
    rhi::TextureHandle source;   // the dilated light texture: RGBA16F, Sampled usage
    rhi::TextureHandle stretch;  // StretchPass's map (dilated like `source`), Sampled usage
    rhi::TextureHandle target;   // RGBA16F, Storage usage, not `source`
    ScratchTextures scratch;     // width x height, as createScratch makes them
    uint32_t width = 0, height = 0;
    uint32_t taps = 7;  // per 1D pass: odd, kMinGaussianTaps..kMaxGaussianTaps
    const SeparableKernel* kernel = nullptr;
  };

  // Reads `source` and `stretch` in ShaderRead; leaves `target` and the scratch in ShaderRead.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

 private:
  rhi::OwnedPipeline pass_;  // writes the result (and initialises or adds to the sum)
  rhi::OwnedPipeline last_;  // writes sum + weight x result into the target
  rhi::OwnedSampler sampler_;
};

}  // namespace dermis
