// GL plumbing shared by the dilation and blur tests: a headless device with a shader cache, RGBA16F textures
// made from floats, the passes run and read back, and the default head's texture-space lighting as a real
// input.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "gpu/shader_cache.h"
#include "passes/blur_pass.h"

namespace dermis::test {

// -7 is exact in half float, and no pass writes a negative value from the tests' non-negative inputs.
inline constexpr float kPoison = -7.0f;

// A smooth, anisotropic stretch map (rgba floats): [0.15, 0.6] mm per texel along u and [0.2, 0.5] along v,
// every texel covered.
std::vector<float> varyingStretch(uint32_t width, uint32_t height);

struct LightTextureGl : ::testing::Test {
  void SetUp() override;
  rhi::Device& device() { return *gl.device; }

  // An RGBA16F texture with every usage the tests need (sampled, storage, render target, copies), holding
  // `rgba` (4 floats a texel, row 0 first, rounded to half) or, when `rgba` is empty, the poison value.
  rhi::OwnedTexture createTexture(uint32_t width, uint32_t height, std::span<const float> rgba,
                                  const std::string& name);
  TexturePixels read(rhi::TextureHandle texture, uint32_t width, uint32_t height);

  // DilationPass from `source` into a new (poisoned) texture.
  rhi::OwnedTexture dilate(rhi::TextureHandle source, uint32_t width, uint32_t height, uint32_t bandTexels);
  // A stretch map of `mmPerTexel` along u and v on every texel (all covered).
  rhi::OwnedTexture constantStretch(uint32_t width, uint32_t height, float mmPerTexel);
  // BlurPass with `options` from `source` into a new (poisoned) texture: red's disc radius maxRadiusTexels
  // times channelScale per channel, in mm on a `stretch` map (null: 1 mm per texel everywhere, so mm are
  // texels).
  rhi::OwnedTexture blur(const BlurPass::Options& options, rhi::TextureHandle source, uint32_t width,
                         uint32_t height, float maxRadiusTexels, const glm::vec3& channelScale,
                         rhi::TextureHandle stretch = {});

  // The default head cage lit by a key, a point and a rim light into width x height texture space
  // (TextureLightPass), read back, with covered texels' alpha replaced by a smooth blur-size pattern in
  // [0.3, 1] as an artist's blur-size map would scale it. Uncovered texels stay (0, 0, 0, 0).
  TexturePixels headLightWithBlurSizes(uint32_t width, uint32_t height);

  egl::HeadlessGl gl;
  std::unique_ptr<ShaderCache> shaders;
};

}  // namespace dermis::test
