// Dilation of the light texture past its UV charts: every texel outside the charts near enough to one takes
// the rgba (irradiance and blur size) of its nearest chart texel, so the blur and the final pass's bilinear
// taps never pull in the black around the charts at seams.
//
// Nearest texels come from jump flooding (Rong and Tan, I3D 2006) in compute: seeds (uint texel references:
// coordinates packed as x | y << 16, which decode without a division) ping-pong between two storage buffers
// through rounds of step P, P/2, ..., 1, with P the power of two >= the band. That is log2(band) + 1 rounds
// of nine reads each, instead of the band-many rounds of a one-texel-per-round grow, and their cost does not
// depend on how much of the texture is chart. Known error: a texel occasionally keeps a slightly farther seed
// than its exact nearest chart texel, when the nearer one's seed was displaced on the way by a third seed
// closer to an intermediate texel. The tests hold it to one texel (every filled texel copies a chart texel at
// most a texel farther than its exact nearest one); the largest seen is 0.15 texel.
//
// Fill radius: texels are filled when their seed lies within band + 1 texels, which takes in every texel of
// the band (its seed is at most a texel farther than its nearest chart texel) and a few just past it. Farther
// texels come out as (0, 0, 0, 0), still uncovered, although the rounds reach 2P - 1 texels: out there jump
// flooding's error grows (up to 4 texels, 35 to 50 texels out, in the tests), and the band is all the blur
// needs.
#pragma once

#include <cstdint>
#include <string>

#include "gpu/shader_cache.h"

namespace dermis {

class DilationPass {
 public:
  static Result<DilationPass> create(rhi::Device& device, ShaderCache& shaders);

  // The pass's scratch: two buffers of one uint32 seed per texel (Storage usage), for one texture size. Sides
  // of 65535 texels or more are a RendererSettings error: seeds pack coordinates in 16 bits each.
  struct SeedBuffers {
    rhi::OwnedBuffer ping;
    rhi::OwnedBuffer pong;
  };
  static Result<SeedBuffers> createSeedBuffers(rhi::Device& device, uint32_t width, uint32_t height,
                                               const std::string& name);
  // createSeedBuffers' check of the size and each buffer's bytes, for buffers allocated elsewhere (the
  // frame's resource fitter).
  static Status checkSeedSize(uint32_t width, uint32_t height, const std::string& name);
  static uint64_t seedBytes(uint32_t width, uint32_t height) {
    return uint64_t(width) * height * sizeof(uint32_t);
  }

  struct Inputs {
    rhi::TextureHandle source;  // the light texture: RGBA16F, Sampled usage; alpha > 0 marks chart texels
    rhi::TextureHandle
        target;  // RGBA16F, width x height, Storage usage (and Sampled for the blur); not `source`
    rhi::BufferHandle seedsPing, seedsPong;  // from createSeedBuffers(width, height)
    uint32_t width = 0, height = 0;
    uint32_t bandTexels =
        0;  // texels past the charts that must be filled; the renderer passes ceil(max radius) + 2
  };

  // The jump-flooding steps for a band: P = the power of two >= min(band, the texture's larger side), halving
  // to 1; none for a band of 0 (only chart texels are kept, the rest cleared).
  static uint32_t firstStep(uint32_t bandTexels, uint32_t width, uint32_t height);

  // How far past the charts texels are filled, in texels: band + 1 (0 for a band of 0).
  static uint32_t fillRadius(uint32_t bandTexels, uint32_t width, uint32_t height);

  // Leaves `target` and both seed buffers in ShaderRead; reads `source` in ShaderRead.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

  // Only the last step, with the seeds a record() of the same size and band left in the seed buffers: fills
  // `target` from `source` by those nearest chart texels. For a texture with the same coverage as the one
  // record() dilated (the stretch map and the light texture rasterise the same triangles), at the cost of one
  // dispatch instead of the seed pass and every jump round.
  void recordResolve(rhi::CommandList& list, const Inputs& inputs) const;

 private:
  void recordResolveFrom(rhi::CommandList& list, const Inputs& inputs, rhi::BufferHandle seeds) const;

  rhi::OwnedPipeline seed_;
  rhi::OwnedPipeline jump_;
  rhi::OwnedPipeline resolve_;
  rhi::OwnedSampler sampler_;
};

}  // namespace dermis
