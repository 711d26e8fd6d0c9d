// The texture-space lighting pass on OpenGL (llvmpipe) against the CPU reference, texel by texel.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "dermis/renderer.h"
#include "poison.h"
#include "texture_light_reference.h"

namespace dermis {
namespace {

constexpr float kPoison = -7.0f;  // exactly representable in half float, and no irradiance is negative

struct Fixture : ::testing::Test {
  void SetUp() override {
    auto created = test::createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
    auto made = Renderer::create(*gl.device);
    ASSERT_TRUE(made.ok()) << made.error().describe();
    renderer = std::move(made.value());
  }
  egl::HeadlessGl gl;
  std::unique_ptr<Renderer> renderer;
};

// Lights chosen so irradiance stays below 2, where RGBA16F rounding error is under 5e-4.
std::vector<Light> testLights() {
  Light key;
  key.direction = {0.4f, 0.5f, 0.8f};
  key.color = {1.0f, 0.9f, 0.8f};
  key.intensity = 0.8f;
  Light point;
  point.type = LightType::Point;
  point.position = {-0.25f, 0.05f, 0.3f};
  point.color = {0.3f, 0.5f, 1.0f};
  point.intensity = 0.04f;
  Light back;
  back.direction = {0.0f, 0.2f, -1.0f};
  back.intensity = 0.3f;
  return {key, point, back};
}

TEST_F(Fixture, DefaultHeadMatchesCpuReferenceEveryTexel) {
  // Level 0: the renderer draws the triangulated cage, which the reference shades too.
  auto mesh = triangulate(makeDefaultHeadCage());
  ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
  constexpr uint32_t kWidth = 256, kHeight = 192;  // non-square catches swapped axes
  // A rotation with translation exercises the normal matrix and the point light's distance.
  const glm::mat4 model = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.02f, -0.01f, 0.05f)), 0.4f,
                                      glm::normalize(glm::vec3(0.2f, 1.0f, 0.1f)));
  CharacterDesc desc;
  desc.name = "head";
  desc.cage = makeDefaultHeadCage();
  desc.subdivision.level = 0;
  desc.modelToWorld = model;
  desc.lightTextureWidth = kWidth;
  desc.lightTextureHeight = kHeight;
  auto id = renderer->addCharacter(desc);
  ASSERT_TRUE(id.ok()) << id.error().describe();
  const rhi::TextureHandle light = renderer->lightTexture(id.value()).value();
  test::poisonTexture(*gl.device, light, kPoison);

  const std::vector<Light> lights = testLights();
  auto list = gl.device->createCommandList();
  ASSERT_TRUE(list.ok());
  auto recorded = renderer->recordTextureLighting(*list.value(), id.value(), lights);
  ASSERT_TRUE(recorded.ok()) << recorded.error().describe();
  auto submitted = gl.device->submit(*list.value());
  ASSERT_TRUE(submitted.ok()) << submitted.error().describe();
  auto pixels = readTexture(*gl.device, light, kWidth, kHeight, rhi::Format::RGBA16F);
  ASSERT_TRUE(pixels.ok()) << pixels.error().describe();

  const auto reference = test::referenceTextureLight(mesh.value(), model, lights, kWidth, kHeight);
  size_t covered = 0, uncovered = 0, ambiguous = 0, mismatches = 0;
  double maxError = 0.0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const size_t index = size_t(y) * kWidth + x;
      const float* texel = &pixels->values[index * 4];
      const test::ReferenceTexel& expected = reference[index];
      // No texel may keep the poison: the pass clears what it does not cover.
      if (texel[3] == kPoison) ++mismatches;
      switch (expected.coverage) {
        case test::TexelCoverage::Covered: {
          ++covered;
          if (texel[3] != 1.0f) ++mismatches;
          for (int c = 0; c < 3; ++c) {
            const double error = std::abs(double(texel[c]) - expected.irradiance[c]);
            maxError = std::max(maxError, std::isfinite(texel[c]) ? error : 1e30);
          }
          break;
        }
        case test::TexelCoverage::Uncovered:
          ++uncovered;
          if (texel[0] != 0.0f || texel[1] != 0.0f || texel[2] != 0.0f || texel[3] != 0.0f) ++mismatches;
          break;
        case test::TexelCoverage::Ambiguous:
          ++ambiguous;
          break;
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << "texels with wrong coverage or left poisoned";
  EXPECT_LE(maxError, 1e-3) << "max abs irradiance error over " << covered << " covered texels";
  EXPECT_GT(covered, size_t(kWidth * kHeight) / 2);
  EXPECT_GT(uncovered, 0u);
  EXPECT_LT(ambiguous, size_t(kWidth * kHeight) / 500);
}

TEST_F(Fixture, MoreThanThreeLightsIsAnError) {
  CharacterDesc desc;
  desc.cage = makeDefaultHeadCage();
  desc.lightTextureWidth = desc.lightTextureHeight = 64;
  auto id = renderer->addCharacter(desc);
  ASSERT_TRUE(id.ok());
  std::vector<Light> lights(4);
  auto list = gl.device->createCommandList();
  auto recorded = renderer->recordTextureLighting(*list.value(), id.value(), lights);
  ASSERT_FALSE(recorded.ok());
  EXPECT_EQ(recorded.error().id, uint32_t(MessageId::RendererLights));
}

}  // namespace
}  // namespace dermis
