// The compute texture-space lighting pass (TextureLightComputePass) against the raster TextureLightPass it
// replaces, on any device (the GL tests run it on llvmpipe, the Vulkan tests on lavapipe): the refined
// default head lit both ways, texel by texel, for each feature combination; the gutter against the lighting
// of the extrapolated surface computed on the CPU; empty texels zero; outputs poisoned first.
//
// Tolerance: that of the GL/Vulkan parity tests (tests/vulkan/parity_test.cpp): a channel agrees when
// |compute - raster| <= 2e-3 + 1e-2 * |raster|. Every texel both passes cover must agree; texels only one of
// them covers (centres within a rounding of a chart's outline, where the map's snapped edge test and the
// rasteriser may decide differently) may be at most 0.2% of the covered ones.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "dermis/readback.h"
#include "gpu/shader_cache.h"
#include "passes/shadow_pass.h"
#include "passes/texel_surface_map.h"
#include "passes/texture_light_compute_pass.h"
#include "passes/texture_light_pass.h"

namespace dermis::test {

struct ComputeLightScene {
  const char* name;
  bool shadows = false;
  uint32_t pcfTaps = 1;
  float scatter = 0.0f;
  bool blurSizeMap = false;
};

// Every feature alone and together: plain N.L, shadows (1, 8 and 16 taps), forward scatter, blur-size map.
extern const ComputeLightScene kComputeLightScenes[5];

class ComputeLightHarness {
 public:
  static constexpr uint32_t kWidth = 256, kHeight = 192;  // non-square catches swapped axes
  static constexpr uint32_t kBand = 4;

  // Creates the passes, the head at level 1, its map and the targets on `device`, which must outlive the
  // harness. Failures are gtest failures.
  void setUp(rhi::Device& device);

  // Raster and compute agree on every texel both cover, for every scene of kComputeLightScenes.
  void expectComputeMatchesRaster();
  // Gutter texels hold the CPU's lighting of the extrapolated surface (forward scatter on).
  void expectGutterLightsTheExtrapolatedSurface();
  // With the map's own tile list (the non-empty tiles), texels of unlisted tiles keep their poison and every
  // texel of a listed tile is what lighting every tile writes.
  void expectEmptyTilesAreUntouched();
  // An unprepared variant fails the list, as the raster pass's does.
  void expectAnUnpreparedVariantFailsTheList();

 private:
  TextureLightPass::Inputs inputsFor(const ComputeLightScene& scene);
  TexturePixels run(TextureLightPass::Inputs inputs, bool compute, const GpuTexelSurfaceMap* map = nullptr);
  rhi::OwnedTexture lightTexture(rhi::TextureUsage usage, const char* name);
  rhi::OwnedTexture blurSizeMap();

  rhi::Device* device_ = nullptr;
  std::unique_ptr<ShaderCache> shaders_;
  std::optional<TextureLightPass> rasterPass_;
  std::optional<TextureLightComputePass> computePass_;
  std::optional<ShadowPass> shadowPass_;
  RenderMesh mesh_;
  GpuMesh gpuMesh_;
  TexelSurfaceMap map_;
  GpuTexelSurfaceMap gpuMap_;
  rhi::OwnedTexture rasterTarget_, computeTarget_, shadowMap_, blurSizes_;
  std::vector<Light> lights_;
};

}  // namespace dermis::test
