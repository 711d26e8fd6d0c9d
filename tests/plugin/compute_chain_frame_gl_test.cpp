// The compute texture-space chain (TextureLightComputePass over the map's tiles, its gutter extrapolated, no
// dilation, the stretch map from the map) against the raster chain (UV-space raster, jump-flood dilation,
// rasterised stretch map) through Renderer::recordFrame on OpenGL (llvmpipe): the default head with shadows
// and blur, every kernel, the final image compared pixel by pixel.
//
// Tolerance: that of the GL/Vulkan parity tests (tests/vulkan/parity_test.cpp): a channel agrees when
// |compute - raster| <= 2e-3 + 1e-2 * |raster|.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"

namespace dermis::test {
namespace {

constexpr uint32_t kLight = 512, kTarget = 192;
constexpr float kAbsolute = 2e-3f, kRelative = 1e-2f;

struct Frame {
  TexturePixels pixels;
  std::string plan;
};

Frame render(rhi::Device& device, BlurKernel kernel, RenderSettings::TextureLightImplementation light) {
  auto renderer = Renderer::create(device);
  EXPECT_TRUE(renderer.ok()) << renderer.error().describe();
  if (!renderer.ok()) return {};
  CharacterDesc desc;
  desc.cage = makeDefaultHeadCage();
  desc.subdivision.level = 1;
  desc.material = makeDefaultHeadMaterial();
  desc.lightTextureWidth = desc.lightTextureHeight = kLight;
  EXPECT_TRUE((*renderer)->addCharacter(desc).ok());
  auto color = rhi::own(
      device, device.createTexture({kTarget, kTarget, 1, rhi::Format::RGBA16F,
                                    rhi::TextureUsage::RenderTarget | rhi::TextureUsage::CopySrc, "color"}));
  auto depth = rhi::own(device, device.createTexture({kTarget, kTarget, 1, rhi::Format::D32F,
                                                      rhi::TextureUsage::DepthTarget, "depth"}));
  EXPECT_TRUE(color.ok() && depth.ok());
  if (!color.ok() || !depth.ok()) return {};
  const FrameTarget target{color->get(), rhi::Format::RGBA16F, depth->get(), kTarget, kTarget,
                           true,         glm::vec4(0, 0, 0, 1)};
  Camera camera;
  camera.position = {0.15f, 0.05f, 0.55f};
  camera.view = glm::lookAt(camera.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, 0.05f, 5.0f);
  const std::vector<Light> lights = makeDefaultLights();
  RenderSettings settings;
  settings.blurKernel = kernel;
  settings.textureLightImplementation = light;
  Frame frame;
  auto plan = (*renderer)->plan(camera, lights, settings, target);
  EXPECT_TRUE(plan.ok());
  if (plan.ok()) frame.plan = describe(plan.value());
  auto list = device.createCommandList();
  EXPECT_TRUE(list.ok());
  const Status recorded = (*renderer)->recordFrame(*list.value(), camera, lights, settings, target);
  EXPECT_TRUE(recorded.ok()) << recorded.error().describe();
  EXPECT_TRUE(device.submit(*list.value()).ok());
  auto pixels = readTexture(device, color->get(), kTarget, kTarget, rhi::Format::RGBA16F);
  EXPECT_TRUE(pixels.ok());
  if (pixels.ok()) frame.pixels = std::move(*pixels);
  return frame;
}

TEST(ComputeChainFrameGl, MatchesTheRasterChainWithinTheParityToleranceForEveryKernel) {
  auto gl = createCheckedGlDevice();
  ASSERT_TRUE(gl.ok()) << gl.error().describe();
  using Implementation = RenderSettings::TextureLightImplementation;
  for (BlurKernel kernel :
       {BlurKernel::PoissonDisc, BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian}) {
    SCOPED_TRACE(blurKernelName(kernel));
    const Frame raster = render(*gl->device, kernel, Implementation::Raster);
    const Frame compute = render(*gl->device, kernel, Implementation::Compute);
    ASSERT_EQ(raster.pixels.values.size(), size_t(kTarget) * kTarget * 4);
    ASSERT_EQ(compute.pixels.values.size(), raster.pixels.values.size());
    ASSERT_NE(raster.plan.find("+ dilation"), std::string::npos) << raster.plan;
    ASSERT_NE(compute.plan.find("texture_light.compute"), std::string::npos) << compute.plan;
    size_t lit = 0, disagreeing = 0;
    float worst = 0.0f;
    for (size_t p = 0; p < raster.pixels.values.size(); p += 4) {
      const float *r = &raster.pixels.values[p], *c = &compute.pixels.values[p];
      lit += r[0] + r[1] + r[2] > 0.0f;
      bool differs = false;
      for (int k = 0; k < 4; ++k) {
        const float difference = std::abs(c[k] - r[k]);
        worst = std::max(worst, difference);
        differs |= !(difference <= kAbsolute + kRelative * std::abs(r[k]));
      }
      disagreeing += differs;
    }
    std::printf("  %s: %zu lit pixels, %zu outside tolerance, largest channel difference %g\n",
                blurKernelName(kernel), lit, disagreeing, double(worst));
    EXPECT_GT(lit, size_t(kTarget) * kTarget / 8);
    EXPECT_EQ(disagreeing, 0u) << "largest channel difference " << worst;
  }
}

}  // namespace
}  // namespace dermis::test
