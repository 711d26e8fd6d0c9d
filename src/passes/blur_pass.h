// The grow-able Poisson-disc blur of ATI's Ruby demo (texture-space lighting, GDC 2004): each texel of the
// dilated light texture averages Poisson-disc taps over a disc whose size is read per texel from the light's
// alpha (the blur size, scaled upstream by the artist's blur-size map), with a wider disc for red than for
// green and blue. The kernel is shaders/include/dermis/blur.glsl; see there for the tap, weight and drop
// rules.
//
// Two variants give the same values (within half-float rounding): compute (imageStore into a storage texture)
// and fragment (a full-screen triangle into a render target). The renderer keeps whichever is faster on its
// device.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "core/gpu_types.h"
#include "core/shader_cache.h"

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

  // Disc radius per channel relative to red. Skin's diffuse transport length 1 / sigma_tr, sigma_tr =
  // sqrt(3 sigma_a (sigma_a + sigma_s')), from the measured Skin1 coefficients of Jensen et al., "A Practical
  // Model for Subsurface Light Transport" (SIGGRAPH 2001): 3.67, 1.37 and 0.68 mm for red, green and blue.
  static constexpr float kSkinChannelScale[3] = {1.0f, 0.37f, 0.19f};

  struct Inputs {
    rhi::TextureHandle source;  // the dilated light texture: RGBA16F, Sampled usage
    // RGBA16F, width x height, not `source`: Storage usage for Variant::Compute, RenderTarget for Fragment.
    rhi::TextureHandle target;
    uint32_t width = 0, height = 0;
    float maxRadiusTexels = 0.0f;  // red's disc radius at blur size (alpha) 1; negative counts as 0
    glm::vec3 channelScale{kSkinChannelScale[0], kSkinChannelScale[1], kSkinChannelScale[2]};  // each >= 0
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
