// Texture-space lighting in compute: the contract of TextureLightPass (the same features, uniforms and
// lighting code, RGBA16F with the blur size in alpha) without rasterising the mesh in UV space. One
// invocation a texel reads the static texel -> surface map (TexelSurfaceMap), interpolates its triangle's
// posed vertices and lights the point, so only arithmetic a texel is paid: no helper lanes, no quad overdraw
// on thin UV triangles.
//
// Output, every texel of a listed tile (TexelSurfaceMap::tiles) written, the other tiles not touched (the
// caller zeroes them once, so alpha 0 keeps marking empty texels): covered texels as TextureLightPass writes
// them (up to the map's coverage rule and its half-float barycentrics); gutter texels (within the map's band)
// lit at the surface extrapolated past their chart, alpha the blur size read inside their triangle, so the
// result needs no dilation; empty texels (0, 0, 0, 0).
#pragma once

#include <array>
#include <string>

#include "passes/texel_surface_map.h"
#include "passes/texture_light_pass.h"

namespace dermis {

class TextureLightComputePass {
 public:
  using Features = TextureLightPass::Features;

  // Creates the featureless variant and the samplers.
  static Result<TextureLightComputePass> create(rhi::Device& device, ShaderCache& shaders);

  struct Inputs {
    // As for TextureLightPass, except: `mesh` supplies only its posed vertices (the map's triangles replace
    // its indices); `target` needs Storage usage (RenderTarget is not needed); width x height must be the
    // map's size (the shader indexes the map by the target's size, so the caller keeps them equal).
    TextureLightPass::Inputs light;
    TexelSurfaceMapBuffers map;  // built from the mesh's UVs and indices
  };

  // "dermis.texture_light_compute+shadows+pcf8": the variant's pipeline and debug-label name.
  static std::string variantName(Features features);

  // Compiles and keeps the variant for `features` (a no-op once it exists), as TextureLightPass::prepare.
  Status prepare(rhi::Device& device, ShaderCache& shaders, Features features);
  bool isPrepared(Features features) const { return bool(pipelines_[features.index()]); }

  // Writes every texel of the map's listed tiles into `target` and leaves it in ShaderRead (the shadow and
  // blur-size maps too). An unprepared variant records a null pipeline bind, failing the list as
  // TextureLightPass does.
  void record(rhi::CommandList& list, const Inputs& inputs) const;

 private:
  std::array<rhi::OwnedPipeline, TextureLightPass::kVariantCount> pipelines_;
  rhi::OwnedSampler shadowSampler_;
  rhi::OwnedSampler blurSizeLinear_;
  rhi::OwnedSampler blurSizeNearest_;
};

}  // namespace dermis
