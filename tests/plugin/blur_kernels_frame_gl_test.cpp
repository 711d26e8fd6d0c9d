// Every blur kernel through Renderer::recordFrame on OpenGL (llvmpipe): the default head at a 256² light
// texture, its stretch map made by the renderer, the kernel sized by the six-Gaussian skin profile. On chart
// interiors (texels farther than the kernel's reach from any uncovered texel) the blur moves light without
// creating or losing it: sum out over sum in per channel within a stated bound; every texel finite.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "blur_reference.h"
#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"

namespace dermis::test {
namespace {

constexpr uint32_t kSize = 256;
// Interior margin in texels: the Poisson disc's red reach (2.3 mm for the skin fit with 16 taps) and the
// separable kernels' 3 sigma over the head's finest texels at 256², rounded up.
constexpr double kMarginTexels = 12.0;
// A gather with a per-texel kernel size (stretch and blur size vary over the head) conserves energy only
// approximately; measured within 0.05 % on this head (green and blue of the single Gaussian are sub-texel
// at 256², so exactly 1).
constexpr double kEnergyBound = 0.005;

TEST(BlurKernelsFrameGl, EveryKernelConservesEnergyOnChartInteriors) {
  auto gl = createCheckedGlDevice();
  ASSERT_TRUE(gl.ok()) << gl.error().describe();
  rhi::Device& device = *gl->device;
  auto renderer = Renderer::create(device);
  ASSERT_TRUE(renderer.ok()) << renderer.error().describe();
  CharacterDesc desc;
  desc.cage = makeDefaultHeadCage();
  desc.subdivision.level = 1;
  desc.material = makeDefaultHeadMaterial();
  desc.lightTextureWidth = desc.lightTextureHeight = kSize;
  auto id = (*renderer)->addCharacter(desc);
  ASSERT_TRUE(id.ok()) << id.error().describe();
  auto color = rhi::own(device, device.createTexture({64, 64, 1, rhi::Format::RGBA16F,
                                                      rhi::TextureUsage::RenderTarget, "color"}));
  auto depth = rhi::own(
      device, device.createTexture({64, 64, 1, rhi::Format::D32F, rhi::TextureUsage::DepthTarget, "depth"}));
  ASSERT_TRUE(color.ok() && depth.ok());
  const FrameTarget target{color->get(), rhi::Format::RGBA16F, depth->get(), 64, 64,
                           true,         glm::vec4(0, 0, 0, 1)};
  Camera camera;
  camera.position = {0.0f, 0.0f, 0.6f};
  camera.view = glm::lookAt(camera.position, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(30.0f), 1.0f, 0.05f, 5.0f);
  const std::vector<Light> lights = makeDefaultLights();

  for (BlurKernel kernel :
       {BlurKernel::PoissonDisc, BlurKernel::SeparableSumOfGaussians, BlurKernel::SeparableGaussian}) {
    RenderSettings settings;
    settings.shadows = false;  // smooth irradiance, so the interiors' rims trade equal amounts of light
    settings.specular = false;
    settings.blurKernel = kernel;
    auto list = device.createCommandList();
    ASSERT_TRUE(list.ok());
    const Status recorded = (*renderer)->recordFrame(*list.value(), camera, lights, settings, target);
    ASSERT_TRUE(recorded.ok()) << recorded.error().describe();
    ASSERT_TRUE(device.submit(*list.value()).ok());
    auto read = [&](DebugView view) {
      auto texture = (*renderer)->debugTexture(*id, view);
      EXPECT_TRUE(texture.ok());
      auto pixels = readTexture(device, texture->texture, kSize, kSize, rhi::Format::RGBA16F);
      EXPECT_TRUE(pixels.ok());
      return pixels.ok() ? std::move(*pixels) : TexturePixels{};
    };
    const TexturePixels light = read(DebugView::LightTexture);
    const TexturePixels dilated = read(DebugView::DilatedLight);
    const TexturePixels blurred = read(DebugView::BlurredLight);
    ASSERT_EQ(blurred.values.size(), size_t(kSize) * kSize * 4);
    // Distance to the nearest uncovered texel: the chart distance of the inverted coverage.
    TexturePixels uncovered = light;
    for (size_t i = 0; i < uncovered.values.size(); i += 4)
      uncovered.values[i + 3] = light.values[i + 3] > 0 ? 0.0f : 1.0f;
    const std::vector<double> toEdge = referenceChartDistance(uncovered, 4.0 * kMarginTexels);
    double in[3] = {}, out[3] = {};
    size_t interior = 0, nonFinite = 0;
    for (size_t t = 0; t < toEdge.size(); ++t) {
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(blurred.values[t * 4 + size_t(c)])) ++nonFinite;
      if (!(toEdge[t] > kMarginTexels)) continue;
      ++interior;
      for (int c = 0; c < 3; ++c) {
        in[c] += dilated.values[t * 4 + size_t(c)];
        out[c] += blurred.values[t * 4 + size_t(c)];
      }
    }
    EXPECT_EQ(nonFinite, 0u) << blurKernelName(kernel);
    EXPECT_GT(interior, size_t(kSize) * kSize / 20) << blurKernelName(kernel);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(out[c] / in[c], 1.0, kEnergyBound) << blurKernelName(kernel) << " channel " << c;
      RecordProperty(std::string(blurKernelName(kernel)) + "_energy_ratio_ppm_" + std::to_string(c),
                     int(std::lround((out[c] / in[c] - 1.0) * 1e6)));
    }
  }
}

}  // namespace
}  // namespace dermis::test
