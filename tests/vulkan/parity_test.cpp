// Parity: the same frame of the default head through OpenGL (llvmpipe) and Vulkan (lavapipe, validated) via
// Renderer::recordFrame, compared per texel for the texture-space light (TextureLightPass), the blurred light
// (dilation + compute blur, and the fragment blur) and the final image.
//
// Tolerance: a channel agrees when |gl - vk| <= 2e-3 + 1e-2 * |gl| (RGBA16F stores about 3 significant
// digits; the two drivers compile the same GLSL through different front ends, glslang to SPIR-V versus Mesa's
// GLSL compiler, so arithmetic may be reordered and fused differently), and at most 0.2% of the texels may
// disagree: texels on triangle and UV-chart edges, where a differently rounded vertex moves coverage by one
// texel. The images are otherwise expected to match, and do to well within that (see the printed counts).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"
#include "head_camera.h"
#include "vulkan_test_support.h"

namespace dermis::vulkan_test {
namespace {

constexpr uint32_t kImageSize = 256;
constexpr uint32_t kLightSize = 256;
constexpr float kAbsolute = 2e-3f;
constexpr float kRelative = 1e-2f;
constexpr double kMaxDisagreeing = 0.002;

struct FrameImages {
  TexturePixels light, blurred, final;
};

Result<FrameImages> renderHead(rhi::Device& device, const RenderSettings& settings) {
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, Renderer::create(device));
  CharacterDesc desc;
  desc.name = "head";
  desc.cage = makeDefaultHeadCage();
  desc.subdivision.level = 1;
  desc.material = makeDefaultHeadMaterial(256);
  desc.lightTextureWidth = desc.lightTextureHeight = kLightSize;
  const Camera camera = headCamera(desc.cage);
  DERMIS_ASSIGN_OR_RETURN(CharacterId id, renderer->addCharacter(desc));
  using Usage = rhi::TextureUsage;
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture color,
      rhi::own(device, device.createTexture({kImageSize, kImageSize, 1, rhi::Format::RGBA16F,
                                             Usage::RenderTarget | Usage::Sampled | Usage::CopySrc,
                                             "parity.color"})));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture depth,
                          rhi::own(device, device.createTexture({kImageSize, kImageSize, 1, rhi::Format::D32F,
                                                                 Usage::DepthTarget, "parity.depth"})));
  const FrameTarget target{color.get(),
                           rhi::Format::RGBA16F,
                           depth.get(),
                           kImageSize,
                           kImageSize,
                           true,
                           glm::vec4(0.02f, 0.02f, 0.025f, 1.0f)};
  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
  DERMIS_TRY(renderer->recordFrame(*list, camera, makeDefaultLights(), settings, target));
  DERMIS_TRY(device.submit(*list));
  FrameImages images;
  auto debugView = [&](DebugView view) -> Result<TexturePixels> {
    DERMIS_ASSIGN_OR_RETURN(Renderer::DebugTexture texture, renderer->debugTexture(id, view));
    return readTexture(device, texture.texture, texture.width, texture.height, texture.format);
  };
  DERMIS_ASSIGN_OR_RETURN(images.light, debugView(DebugView::LightTexture));
  DERMIS_ASSIGN_OR_RETURN(images.blurred, debugView(DebugView::BlurredLight));
  DERMIS_ASSIGN_OR_RETURN(images.final,
                          readTexture(device, color.get(), kImageSize, kImageSize, rhi::Format::RGBA16F));
  // The final pass renders upright as each backend presents it: GL's row 0 is the bottom row.
  if (!device.info().originTopLeft) {
    TexturePixels& f = images.final;
    const size_t row = size_t(f.width) * f.channels;
    for (uint32_t y = 0; y < f.height / 2; ++y)
      std::swap_ranges(f.values.begin() + y * row, f.values.begin() + (y + 1) * row,
                       f.values.begin() + (f.height - 1 - y) * row);
  }
  return images;
}

::testing::AssertionResult agree(const char* what, const TexturePixels& gl, const TexturePixels& vk) {
  if (gl.width != vk.width || gl.height != vk.height || gl.channels != vk.channels || gl.values.empty())
    return ::testing::AssertionFailure() << what << ": sizes differ or are empty";
  size_t disagreeing = 0;
  float worst = 0.0f;
  const size_t texels = size_t(gl.width) * gl.height;
  for (size_t t = 0; t < texels; ++t) {
    bool differs = false;
    for (uint32_t c = 0; c < gl.channels; ++c) {
      const float a = gl.values[t * gl.channels + c], b = vk.values[t * gl.channels + c];
      const float difference = std::abs(a - b);
      if (!(difference <= kAbsolute + kRelative * std::abs(a))) differs = true;
      if (std::isfinite(difference))
        worst = std::max(worst, difference);
      else
        differs = true;
    }
    disagreeing += differs;
  }
  std::printf("  %s: %zu of %zu texels outside tolerance, largest channel difference %g\n", what, disagreeing,
              texels, double(worst));
  if (double(disagreeing) > kMaxDisagreeing * double(texels))
    return ::testing::AssertionFailure() << what << ": " << disagreeing << " of " << texels
                                         << " texels disagree (largest difference " << worst << ")";
  return ::testing::AssertionSuccess();
}

class GlVulkanParity : public VulkanBackend {
 protected:
  void compare(const RenderSettings& settings) {
    auto gl = test::createCheckedGlDevice();
    ASSERT_TRUE(gl.ok()) << gl.error().describe();
    auto onGl = renderHead(*gl.value().device, settings);
    ASSERT_OK(onGl);
    auto onVulkan = renderHead(dev(), settings);
    ASSERT_OK(onVulkan);
    EXPECT_TRUE(agree("texture-space light", onGl.value().light, onVulkan.value().light));
    EXPECT_TRUE(agree("blurred light", onGl.value().blurred, onVulkan.value().blurred));
    EXPECT_TRUE(agree("final image", onGl.value().final, onVulkan.value().final));
  }
};

TEST_F(GlVulkanParity, DefaultFrameAgreesPerTexel) {
  RenderSettings settings;
  settings.shadowMapSize = 512;
  compare(settings);
}

TEST_F(GlVulkanParity, FragmentBlurWithoutShadowsOrNormalMapAgreesPerTexel) {
  RenderSettings settings;
  settings.shadows = false;
  settings.normalMap = false;
  settings.forwardScatter = 0.5f;
  settings.blurImplementation = RenderSettings::BlurImplementation::Fragment;
  compare(settings);
}

}  // namespace
}  // namespace dermis::vulkan_test
