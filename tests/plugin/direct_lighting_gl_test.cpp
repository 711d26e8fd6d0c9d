// The final pass's direct-lighting variant (the frame plan's choice when nothing blurs) against the
// texture-space path it replaces, on OpenGL (llvmpipe): the embedded default head with the default lights
// (the key light's shadow included), once with forward scatter off and once on, rendered through
// Renderer::recordFrame both ways into a linear RGBA16F target.
//
// The two differ only where the texture-space path resamples: its light texture (1024^2 here, about four
// texels per pixel of the face) is sampled bilinearly, so N.L and the shadow edge are interpolated between
// texel centres rather than evaluated at each pixel. Tolerance per pixel and channel: |direct - texture
// space| <= 0.02 + 5% of the texture-space value for 99% of the covered pixels and 97% of those the key
// light's shadow darkens (by > 0.05 against the same frame without shadows; they must be > 2% of the view),
// everywhere <= 0.25 + 25% (shadow-edge pixels where a PCF lookup moves across the penumbra), and a mean
// absolute difference below 0.5% of the mean value. On llvmpipe the measured mean is about 0.04%.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "dermis/rhi/owned.h"
#include "poison.h"

namespace dermis {
namespace {

constexpr uint32_t kSize = 256;
constexpr float kPoison = -7.0f;

struct DirectLightingGl : ::testing::TestWithParam<float> {
  void SetUp() override {
    auto made = test::createCheckedGlDevice();
    ASSERT_TRUE(made.ok()) << made.error().describe();
    gl = std::move(made.value());
    auto renderer = Renderer::create(*gl.device);
    ASSERT_TRUE(renderer.ok()) << renderer.error().describe();
    dermis = std::move(renderer.value());
    CharacterDesc desc;
    desc.name = "head";
    desc.cage = makeDefaultHeadCage();
    desc.subdivision.level = 2;
    desc.material = makeDefaultHeadMaterial(256);
    auto id = dermis->addCharacter(desc);
    ASSERT_TRUE(id.ok()) << id.error().describe();
    rhi::Device& device = *gl.device;
    color = rhi::OwnedTexture(
        device, device
                    .createTexture({kSize, kSize, 1, rhi::Format::RGBA16F,
                                    rhi::TextureUsage::RenderTarget | rhi::TextureUsage::Sampled |
                                        rhi::TextureUsage::CopySrc,
                                    "color"})
                    .value());
    depth = rhi::OwnedTexture(
        device,
        device.createTexture({kSize, kSize, 1, rhi::Format::D32F, rhi::TextureUsage::DepthTarget, "depth"})
            .value());
    // The key light from high above, so the chin and jaw cast a shadow down the neck, seen from slightly
    // below; the default fill and rim lights stay unshadowed.
    lights = makeDefaultLights();
    ASSERT_TRUE(lights[0].castsShadows);
    lights[0].direction = {0.25f, 1.0f, 0.2f};
    camera.position = {0.1f, -0.12f, 0.5f};
    camera.view = glm::lookAt(camera.position, glm::vec3(0.0f, -0.04f, 0.0f), glm::vec3(0, 1, 0));
    camera.projection = glm::perspectiveRH_ZO(glm::radians(35.0f), 1.0f, 0.05f, 10.0f);
  }

  // The frame, linear radiance; pixels the mesh does not cover keep the poison.
  TexturePixels render(const RenderSettings& settings, FramePlan* plan) {
    test::poisonTexture(*gl.device, color.get(), kPoison);
    const FrameTarget target{color.get(), rhi::Format::RGBA16F, depth.get(), kSize, kSize,
                             false,       glm::vec4(0.0f)};
    auto planned = dermis->plan(camera, lights, settings, target);
    EXPECT_TRUE(planned.ok()) << planned.error().describe();
    if (planned.ok()) *plan = planned.value();
    // The depth is cleared by a first, empty-target pass: record a frame that clears, over the poison.
    auto list = gl.device->createCommandList();
    EXPECT_TRUE(list.ok());
    rhi::CommandList& cmd = *list.value();
    cmd.transition(depth.get(), rhi::ResourceState::DepthWrite);
    rhi::RenderPassDesc clear;
    clear.depth = {depth.get(), rhi::LoadOp::Clear, rhi::StoreOp::Store, 1.0f};
    clear.debugName = "test.clear_depth";
    cmd.beginRenderPass(clear);
    cmd.endRenderPass();
    auto recorded = dermis->recordFrame(cmd, camera, lights, settings, target);
    EXPECT_TRUE(recorded.ok()) << recorded.error().describe();
    auto submitted = gl.device->submit(cmd);
    EXPECT_TRUE(submitted.ok()) << (submitted.ok() ? "" : submitted.error().describe());
    auto pixels = readTexture(*gl.device, color.get(), kSize, kSize, rhi::Format::RGBA16F);
    EXPECT_TRUE(pixels.ok()) << pixels.error().describe();
    return pixels.ok() ? pixels.value() : TexturePixels{};
  }

  egl::HeadlessGl gl;
  std::unique_ptr<Renderer> dermis;
  rhi::OwnedTexture color, depth;
  Camera camera;
  std::vector<Light> lights;
};

TEST_P(DirectLightingGl, MatchesTheTextureSpacePathWithoutBlur) {
  RenderSettings settings;
  settings.blur = false;
  settings.forwardScatter = GetParam();
  settings.directLightingWithoutBlur = false;  // the texture-space path: light texture, dilation, final
  FramePlan textureSpacePlan, directPlan;
  const TexturePixels textureSpace = render(settings, &textureSpacePlan);
  settings.directLightingWithoutBlur = true;
  const TexturePixels direct = render(settings, &directPlan);
  // The key light's shadow: the same direct frame without it, to find the pixels it darkens.
  settings.shadows = false;
  FramePlan unshadowedPlan;
  const TexturePixels unshadowed = render(settings, &unshadowedPlan);
  ASSERT_EQ(unshadowed.values.size(), textureSpace.values.size());
  ASSERT_EQ(textureSpacePlan.characters.size(), 1u);
  ASSERT_EQ(directPlan.characters.size(), 1u);
  ASSERT_FALSE(textureSpacePlan.characters[0].final.directLighting);
  ASSERT_TRUE(textureSpacePlan.characters[0].runs(PlannedPass::TextureLight));
  ASSERT_TRUE(directPlan.characters[0].final.directLighting);
  ASSERT_TRUE(directPlan.characters[0].final.shadows);
  ASSERT_EQ(directPlan.characters[0].final.forwardScatter, GetParam() > 0.0f);
  ASSERT_EQ(textureSpace.values.size(), size_t(kSize) * kSize * 4);
  ASSERT_EQ(direct.values.size(), textureSpace.values.size());

  size_t covered = 0, withinTight = 0, shadowed = 0, shadowedWithinTight = 0;
  double sumDifference = 0.0, sumValue = 0.0, worst = 0.0;
  for (size_t p = 0; p < size_t(kSize) * kSize; ++p) {
    const float* a = &textureSpace.values[4 * p];
    const float* b = &direct.values[4 * p];
    // The same rasterisation covers the same pixels: each path writes alpha 1 exactly where the other does.
    ASSERT_EQ(a[3] == kPoison, b[3] == kPoison) << "pixel " << p;
    if (a[3] == kPoison) continue;
    ASSERT_EQ(a[3], 1.0f);
    ASSERT_EQ(b[3], 1.0f);
    ++covered;
    bool tight = true;
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(std::isfinite(b[c]) && b[c] >= 0.0f) << "pixel " << p;
      const double difference = std::abs(double(b[c]) - a[c]);
      sumDifference += difference;
      sumValue += a[c];
      tight = tight && difference <= 0.02 + 0.05 * a[c];
      EXPECT_LE(difference, 0.25 + 0.25 * a[c]) << "pixel " << p << " channel " << c;
      worst = std::max(worst, difference);
    }
    withinTight += tight;
    if (unshadowed.values[4 * p] - b[0] > 0.05f) {
      ++shadowed;
      shadowedWithinTight += tight;
    }
  }
  ASSERT_GT(covered, size_t(kSize) * kSize / 8) << "the head should fill a good part of the frame";
  EXPECT_GT(shadowed, covered / 50) << "the key light's shadow should darken part of the view";
  EXPECT_GE(double(withinTight), 0.99 * double(covered));
  EXPECT_GE(double(shadowedWithinTight), 0.97 * double(shadowed));
  EXPECT_LT(sumDifference / sumValue, 0.005);
  std::printf(
      "covered %zu px (%zu shadowed), %.2f%% within 0.02 + 5%% (%.2f%% of the shadowed), mean "
      "|difference| %.4f%% of the mean, worst %.4f\n",
      covered, shadowed, 100.0 * double(withinTight) / double(covered),
      100.0 * double(shadowedWithinTight) / double(std::max<size_t>(shadowed, 1)),
      100.0 * sumDifference / sumValue, worst);
}

INSTANTIATE_TEST_SUITE_P(ForwardScatter, DirectLightingGl, ::testing::Values(0.0f, 0.6f));

}  // namespace
}  // namespace dermis
