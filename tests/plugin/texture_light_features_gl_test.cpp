// The texture-space lighting pass's optional features on OpenGL (llvmpipe), texel by texel against the CPU
// reference: forward scatter (camera-dependent), the blur size in alpha, finiteness on degenerate input, and
// the per-combination pipeline variants.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"
#include "model/shadow_fit.h"
#include "passes/shadow_pass.h"
#include "passes/texture_light_pass.h"
#include "poison.h"
#include "texture_light_reference.h"

namespace dermis {
namespace {

constexpr float kPoison = -7.0f;  // exact in half float; no irradiance or blur size is negative
constexpr uint32_t kWidth = 256, kHeight = 192;  // non-square catches swapped axes

std::vector<Light> sceneLights() {
  Light key;
  key.direction = {0.4f, 0.5f, 0.8f};
  key.color = {1.0f, 0.9f, 0.8f};
  key.intensity = 0.8f;
  Light point;
  point.type = LightType::Point;
  point.position = {-0.25f, 0.05f, 0.3f};
  point.color = {0.3f, 0.5f, 1.0f};
  point.intensity = 0.04f;
  // Behind the head, so forward scatter shows at the silhouette seen from the front.
  Light back;
  back.direction = {0.1f, 0.2f, -1.0f};
  back.color = {1.0f, 0.6f, 0.5f};
  back.intensity = 0.6f;
  return {key, point, back};
}

glm::mat4 sceneModel() {
  return glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.02f, -0.01f, 0.05f)), 0.4f,
                     glm::normalize(glm::vec3(0.2f, 1.0f, 0.1f)));
}

RenderMesh headMesh() {
  auto mesh = triangulate(makeDefaultHeadCage());
  EXPECT_TRUE(mesh.ok()) << mesh.error().describe();
  return mesh.ok() ? mesh.value() : RenderMesh{};
}

struct FeaturesGl : ::testing::Test {
  void SetUp() override {
    auto created = test::createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
    shaders = std::make_unique<ShaderCache>(*gl.device);
    auto light = TextureLightPass::create(*gl.device, *shaders);
    ASSERT_TRUE(light.ok()) << light.error().describe();
    lightPass.emplace(std::move(light.value()));
    auto target = rhi::own(
        device(), device().createTexture({kWidth, kHeight, 1, TextureLightPass::kLightFormat,
                                          rhi::TextureUsage::Sampled | rhi::TextureUsage::RenderTarget |
                                              rhi::TextureUsage::CopySrc,
                                          "test.light"}));
    ASSERT_TRUE(target.ok()) << target.error().describe();
    lightTarget = std::move(target.value());
  }

  rhi::Device& device() { return *gl.device; }

  // A single-channel R32F map, row 0 first.
  rhi::OwnedTexture createMap(uint32_t width, uint32_t height, const std::vector<float>& values) {
    auto texture = rhi::own(
        device(),
        device().createTexture({width, height, 1, rhi::Format::R32F,
                                rhi::TextureUsage::Sampled | rhi::TextureUsage::CopyDst, "test.blur_size"}));
    EXPECT_TRUE(texture.ok()) << texture.error().describe();
    if (!texture.ok()) return {};
    auto written = device().writeTexture(texture->get(), 0, std::as_bytes(std::span(values)));
    EXPECT_TRUE(written.ok()) << written.error().describe();
    return std::move(texture.value());
  }

  // Runs the shadow pass first when inputs.shadow.map is set (ShadowPass with `model`), then the light pass
  // into the (poisoned) light target, and reads it back.
  TexturePixels run(TextureLightPass::Inputs inputs, const GpuMesh& mesh,
                    const ShadowPass* shadowPass = nullptr) {
    test::poisonTexture(device(), lightTarget.get(), kPoison);
    inputs.mesh = &mesh;
    inputs.target = lightTarget.get();
    inputs.width = kWidth;
    inputs.height = kHeight;
    auto prepared = lightPass->prepare(device(), *shaders, TextureLightPass::featuresOf(inputs));
    EXPECT_TRUE(prepared.ok()) << prepared.error().describe();
    auto list = device().createCommandList();
    EXPECT_TRUE(list.ok());
    if (!list.ok()) return {};
    if (shadowPass)
      shadowPass->record(*list.value(),
                         {&mesh, inputs.modelToWorld, inputs.shadow.projection.viewProjection(),
                          inputs.shadow.map, inputs.shadow.size});
    lightPass->record(*list.value(), inputs);
    auto submitted = device().submit(*list.value());
    EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
    auto pixels = readTexture(device(), lightTarget.get(), kWidth, kHeight, TextureLightPass::kLightFormat);
    EXPECT_TRUE(pixels.ok()) << pixels.error().describe();
    return pixels.ok() ? std::move(pixels.value()) : TexturePixels{};
  }

  egl::HeadlessGl gl;
  std::unique_ptr<ShaderCache> shaders;
  std::optional<TextureLightPass> lightPass;
  rhi::OwnedTexture lightTarget;
};

TEST_F(FeaturesGl, ForwardScatterMatchesCpuReferenceWithTheCameraMoved) {
  const RenderMesh mesh = headMesh();
  auto gpuMesh = GpuMesh::upload(device(), mesh, "head");
  ASSERT_TRUE(gpuMesh.ok()) << gpuMesh.error().describe();
  const std::vector<Light> lights = sceneLights();
  const auto surfaces = test::referenceSurfaces(mesh, sceneModel(), kWidth, kHeight);

  std::vector<TexturePixels> renders;
  for (const glm::vec3& camera : {glm::vec3(0.0f, 0.1f, 0.6f), glm::vec3(0.5f, 0.05f, -0.4f)}) {
    TextureLightPass::Inputs inputs;
    inputs.modelToWorld = sceneModel();
    inputs.lights = lights;
    inputs.cameraPosition = camera;
    inputs.scatterStrength = 0.6f;
    ASSERT_TRUE(TextureLightPass::featuresOf(inputs).forwardScatter);
    TexturePixels pixels = run(inputs, gpuMesh.value());
    ASSERT_EQ(pixels.values.size(), size_t(kWidth) * kHeight * 4);

    test::ReferenceFeatures features;
    features.cameraPosition = glm::dvec3(camera);
    features.scatterStrength = inputs.scatterStrength;
    features.scatterF0 = inputs.scatterF0;
    size_t covered = 0, mismatches = 0;
    double maxError = 0.0, maxScatter = 0.0;
    for (size_t i = 0; i < surfaces.size(); ++i) {
      const float* texel = &pixels.values[i * 4];
      if (texel[3] == kPoison) ++mismatches;
      if (surfaces[i].coverage == test::TexelCoverage::Uncovered && texel[3] != 0.0f) ++mismatches;
      if (surfaces[i].coverage != test::TexelCoverage::Covered) continue;
      ++covered;
      if (texel[3] != 1.0f) ++mismatches;
      const glm::dvec3 expected =
          test::referenceIrradiance(lights, surfaces[i].position, surfaces[i].normal, features);
      const glm::dvec3 diffuse = test::referenceIrradiance(lights, surfaces[i].position, surfaces[i].normal);
      maxScatter = std::max(maxScatter, expected.x - diffuse.x);
      for (int c = 0; c < 3; ++c)
        maxError =
            std::max(maxError, std::isfinite(texel[c]) ? std::abs(double(texel[c]) - expected[c]) : 1e30);
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_LE(maxError, 1e-3) << "over " << covered << " covered texels";
    EXPECT_GT(maxScatter, 0.1) << "the scene should show the scatter term";
    renders.push_back(std::move(pixels));
  }
  // The light texture depends on the camera.
  double maxDifference = 0.0;
  for (size_t i = 0; i < renders[0].values.size(); ++i)
    maxDifference = std::max(maxDifference, double(std::abs(renders[0].values[i] - renders[1].values[i])));
  EXPECT_GT(maxDifference, 0.1);
}

TEST_F(FeaturesGl, BlurSizeAlphaIsTheMapTimesTheScaleClamped) {
  const RenderMesh mesh = headMesh();
  auto gpuMesh = GpuMesh::upload(device(), mesh, "head");
  ASSERT_TRUE(gpuMesh.ok()) << gpuMesh.error().describe();
  // A 64 x 48 map: every target texel centre falls inside one map texel (4 x 4 target texels each), so
  // nearest filtering has one answer. Values from 0 up, a band of them below the clamp once scaled.
  constexpr uint32_t kMapWidth = 64, kMapHeight = 48;
  constexpr float kScale = 2.5f;
  std::vector<float> map(size_t(kMapWidth) * kMapHeight);
  for (uint32_t y = 0; y < kMapHeight; ++y)
    for (uint32_t x = 0; x < kMapWidth; ++x)
      map[size_t(y) * kMapWidth + x] = (x % 8 == 0)   ? 0.0f
                                       : (x % 8 == 1) ? 1e-4f
                                                      : float((x * 7 + y * 13) % 97) / 100.0f;
  rhi::OwnedTexture blurSizeMap = createMap(kMapWidth, kMapHeight, map);
  const std::vector<Light> lights = sceneLights();

  TextureLightPass::Inputs inputs;
  inputs.modelToWorld = sceneModel();
  inputs.lights = lights;
  inputs.blurSizeMap = blurSizeMap.get();
  inputs.blurSizeScale = kScale;
  inputs.blurSizeFilter = rhi::Filter::Nearest;
  const TexturePixels pixels = run(inputs, gpuMesh.value());
  ASSERT_EQ(pixels.values.size(), size_t(kWidth) * kHeight * 4);

  const auto reference = test::referenceTextureLight(mesh, sceneModel(), lights, kWidth, kHeight);
  size_t covered = 0, clamped = 0, mismatches = 0;
  double maxAlphaError = 0.0, maxError = 0.0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const size_t i = size_t(y) * kWidth + x;
      const float* texel = &pixels.values[i * 4];
      if (texel[3] == kPoison) ++mismatches;
      if (reference[i].coverage == test::TexelCoverage::Uncovered && texel[3] != 0.0f) ++mismatches;
      if (reference[i].coverage != test::TexelCoverage::Covered) continue;
      ++covered;
      const uint32_t mx = uint32_t((x + 0.5) / kWidth * kMapWidth),
                     my = uint32_t((y + 0.5) / kHeight * kMapHeight);
      const double scaled = double(map[size_t(my) * kMapWidth + mx]) * kScale;
      const double expected = test::referenceBlurSize(scaled);
      if (scaled < TextureLightPass::kMinBlurSize) ++clamped;
      // Half float keeps 11 significant bits.
      const double error = std::abs(double(texel[3]) - expected) / expected;
      maxAlphaError = std::max(maxAlphaError, error);
      if (!(error <= 1.0 / 1024.0)) ++mismatches;
      for (int c = 0; c < 3; ++c)
        maxError = std::max(maxError, std::abs(double(texel[c]) - reference[i].irradiance[c]));
    }
  }
  EXPECT_EQ(mismatches, 0u) << "max relative alpha error " << maxAlphaError;
  EXPECT_GT(clamped, covered / 10) << "the clamp should be exercised";
  EXPECT_LE(maxError, 1e-3) << "the irradiance must not change with a blur-size map";
}

// Zero normals, a light and the camera on the surface, a blur-size map holding NaN, infinity and negatives,
// every feature on (shadows with PCF), then a model matrix with a zero scale (normal matrix infinite): every
// texel finite, covered alpha within [kMinBlurSize, kMaxValue].
TEST_F(FeaturesGl, DegenerateInputsGiveFiniteValues) {
  RenderMesh mesh = headMesh();
  for (size_t i = 0; i < mesh.normals.size(); i += 5) mesh.normals[i] = glm::vec3(0.0f);
  auto gpuMesh = GpuMesh::upload(device(), mesh, "head");
  ASSERT_TRUE(gpuMesh.ok()) << gpuMesh.error().describe();
  auto shadowPass = ShadowPass::create(device(), *shaders);
  ASSERT_TRUE(shadowPass.ok()) << shadowPass.error().describe();
  auto shadowMap = ShadowPass::createShadowMap(device(), 128, "test.shadow");
  ASSERT_TRUE(shadowMap.ok()) << shadowMap.error().describe();
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  rhi::OwnedTexture blurSizeMap = createMap(4, 2, {nan, inf, -inf, -1.0f, 0.0f, 1e30f, 0.5f, nan});

  for (const glm::mat4& model : {sceneModel(), glm::scale(sceneModel(), glm::vec3(1.0f, 1.0f, 0.0f))}) {
    std::vector<Light> lights = sceneLights();
    lights[0].castsShadows = true;
    // On the surface, and bright enough that the texels around it overflow half floats unless clamped.
    lights[1].position = glm::vec3(model * glm::vec4(mesh.positions[3], 1.0f));
    lights[1].intensity = 1000.0f;
    auto sphere = boundingSphere(mesh.positions, model);
    ASSERT_TRUE(sphere.ok()) << sphere.error().describe();
    auto projection = fitShadowProjection(lights[0], sphere->center, sphere->radius);
    ASSERT_TRUE(projection.ok()) << projection.error().describe();

    TextureLightPass::Inputs inputs;
    inputs.modelToWorld = model;
    inputs.lights = lights;
    inputs.cameraPosition = glm::vec3(model * glm::vec4(mesh.positions[10], 1.0f));  // on the surface
    inputs.scatterStrength = 1.0f;
    inputs.shadow.map = shadowMap->get();
    inputs.shadow.projection = projection.value();
    inputs.shadow.size = 128;
    inputs.shadow.pcfTaps = 8;
    inputs.blurSizeMap = blurSizeMap.get();
    inputs.blurSizeScale = 3.0f;
    const TextureLightPass::Features features = TextureLightPass::featuresOf(inputs);
    ASSERT_TRUE(features.shadows && features.forwardScatter && features.blurSizeMap);
    const TexturePixels pixels = run(inputs, gpuMesh.value(), &shadowPass.value());
    ASSERT_EQ(pixels.values.size(), size_t(kWidth) * kHeight * 4);
    size_t nonFinite = 0, badAlpha = 0, covered = 0;
    for (size_t i = 0; i < pixels.values.size(); i += 4) {
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(pixels.values[i + c])) ++nonFinite;
      if (pixels.values[i + 3] == 0.0f) continue;
      ++covered;
      if (!(pixels.values[i + 3] >= TextureLightPass::kMinBlurSize &&
            pixels.values[i + 3] <= TextureLightPass::kMaxValue))
        ++badAlpha;
    }
    EXPECT_EQ(nonFinite, 0u);
    EXPECT_EQ(badAlpha, 0u);
    EXPECT_GT(covered, size_t(kWidth) * kHeight / 2);
  }
}

TEST_F(FeaturesGl, EachFeatureCombinationIsCompiledOnceOnRequest) {
  const size_t base = shaders->variantCount();  // the featureless vertex and fragment shaders
  EXPECT_TRUE(lightPass->isPrepared({}));
  for (uint32_t bits = 1; bits < 8; ++bits) {
    const TextureLightPass::Features features{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0};
    EXPECT_EQ(features.index(), bits);
    EXPECT_FALSE(lightPass->isPrepared(features));
    auto prepared = lightPass->prepare(device(), *shaders, features);
    ASSERT_TRUE(prepared.ok()) << prepared.error().describe();
    EXPECT_TRUE(lightPass->isPrepared(features));
    EXPECT_EQ(shaders->variantCount(), base + bits) << "one new fragment variant, the vertex shader shared";
    ASSERT_TRUE(lightPass->prepare(device(), *shaders, features).ok());
    EXPECT_EQ(shaders->variantCount(), base + bits) << "kept, not compiled again";
  }
  // The PCF tap count is part of the key with shadows only, rounded up to a supported count.
  const TextureLightPass::Features pcf5{true, false, false, 5}, pcf8{true, false, false, 8};
  EXPECT_EQ(pcf5, pcf8);
  EXPECT_NE(pcf8, (TextureLightPass::Features{true, false, false, 16}));
  EXPECT_EQ((TextureLightPass::Features{false, true, false, 16}),
            (TextureLightPass::Features{false, true, false, 1}));
  EXPECT_FALSE(lightPass->isPrepared(pcf8));
  ASSERT_TRUE(lightPass->prepare(device(), *shaders, pcf5).ok());
  EXPECT_TRUE(lightPass->isPrepared(pcf8));
  EXPECT_EQ(shaders->variantCount(), base + 8);
  for (const TextureLightPass::Features& all :
       {TextureLightPass::Features{true, true, true, 1}, TextureLightPass::Features{true, true, true, 32}})
    EXPECT_LT(all.index(), TextureLightPass::kVariantCount);

  // What turns a feature on: a shadow map and a shadow-casting light, a positive scatter strength, a map.
  const std::vector<Light> plain = sceneLights();
  std::vector<Light> casting = plain;
  casting[2].castsShadows = true;
  TextureLightPass::Inputs inputs;
  inputs.lights = casting;
  EXPECT_FALSE(TextureLightPass::featuresOf(inputs).shadows);
  inputs.shadow.map = lightTarget.get();  // any non-null handle
  EXPECT_TRUE(TextureLightPass::featuresOf(inputs).shadows);
  for (const auto& [asked, compiled] : {std::pair{0u, 1u}, std::pair{1u, 1u}, std::pair{3u, 4u},
                                        std::pair{5u, 8u}, std::pair{16u, 16u}, std::pair{100u, 32u}}) {
    inputs.shadow.pcfTaps = asked;
    EXPECT_EQ(TextureLightPass::featuresOf(inputs).pcfTaps, compiled) << asked << " taps asked";
  }
  inputs.lights = plain;
  EXPECT_FALSE(TextureLightPass::featuresOf(inputs).shadows);
  inputs.scatterStrength = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(TextureLightPass::featuresOf(inputs).forwardScatter);
  inputs.scatterStrength = 0.0f;
  EXPECT_FALSE(TextureLightPass::featuresOf(inputs).forwardScatter);
  EXPECT_FALSE(TextureLightPass::featuresOf(inputs).blurSizeMap);
}

TEST_F(FeaturesGl, AnUnpreparedVariantFailsTheList) {
  auto gpuMesh = GpuMesh::upload(device(), headMesh(), "head");
  ASSERT_TRUE(gpuMesh.ok()) << gpuMesh.error().describe();
  const std::vector<Light> lights = sceneLights();
  TextureLightPass::Inputs inputs{&gpuMesh.value(), sceneModel(), lights, lightTarget.get(), kWidth, kHeight};
  inputs.scatterStrength = 0.5f;
  auto list = device().createCommandList();
  ASSERT_TRUE(list.ok());
  lightPass->record(*list.value(), inputs);
  EXPECT_FALSE(list.value()->status().ok());
  EXPECT_FALSE(device().submit(*list.value()).ok());
}

}  // namespace
}  // namespace dermis
