// The grow-able Poisson-disc blur of ATI's Ruby demo (texture-space lighting, GDC 2004),
// BlurKernel::PoissonDisc: each texel of the dilated light texture averages Poisson-disc taps over a disc of
// a radius per channel in millimetres on the skin (poissonDiscRadiiMm: the profile's mean scattering radius),
// made into texels by the stretch map and scaled per texel by the light's alpha (the blur size, the artist's
// blur-size map). The kernel is shaders/include/dermis/blur.glsl; see there for the tap, weight and drop
// rules. Cost: one pass of `taps` x 3 channels x 2 gathers per texel; no scratch.
//
// Two variants give the same values (within half-float rounding): compute (imageStore into a storage texture)
// and fragment (a full-screen triangle into a render target). The renderer keeps whichever is faster on its
// device.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "gpu/gpu_types.h"
#include "gpu/shader_cache.h"

namespace dermis {

class BlurPass {
 public:
  enum class Variant : uint8_t { Compute, Fragment };

  struct Options {
    Variant variant = Variant::Compute;
    uint32_t taps = 16;  // one of kPoissonTapCounts (8, 16, 32, 64), the centre tap included
    bool rotate = true;  // rotate the disc per texel by a hash of the texel, trading banding for fine noise
  };

  // An unsupported tap count is a RendererSettings error.
  static Result<BlurPass> create(rhi::Device& device, ShaderCache& shaders, const Options& options);

  struct Inputs {
    rhi::TextureHandle source;  // the dilated light texture: RGBA16F, Sampled usage
    // RGBA16F, width x height, not `source`: Storage usage for Variant::Compute, RenderTarget for Fragment.
    rhi::TextureHandle target;
    uint32_t width = 0, height = 0;
    // StretchPass's map, dilated like `source` (mm per texel along u, v; alpha 0: no blur), Sampled usage.
    rhi::TextureHandle stretch;
    glm::vec3 radiusMm{0.0f};  // disc radius per channel at blur size (alpha) 1; negative or NaN counts as 0
  };

  // Reads `source` in ShaderRead; leaves `target` in ShaderRead.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

  const Options& options() const { return options_; }

 private:
  void recordCompute(rhi::CommandList& list, const Inputs& inputs, const gpu::BlurUniforms& uniforms) const;
  void recordFragment(rhi::CommandList& list, const Inputs& inputs, const gpu::BlurUniforms& uniforms) const;

  Options options_;
  gpu::BlurUniforms table_{};  // the tap table (and tap count, rotation), set at creation
  rhi::OwnedPipeline pipeline_;
  rhi::OwnedSampler sampler_;
};

}  // namespace dermis
