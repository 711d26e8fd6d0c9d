#include "texture_light_compute_support.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "dermis/subdiv.h"
#include "model/shadow_fit.h"
#include "poison.h"
#include "texture_light_reference.h"

namespace dermis::test {
namespace {

constexpr float kPoison = -7.0f;  // exact in half float; no irradiance or blur size is negative
constexpr uint32_t kWidth = ComputeLightHarness::kWidth, kHeight = ComputeLightHarness::kHeight;
constexpr uint32_t kShadowSize = 512;
constexpr float kAbsolute = 2e-3f, kRelative = 1e-2f;
constexpr double kMaxCoverageDisagreement = 0.002;

bool agrees(float compute, float raster) {
  return std::abs(compute - raster) <= kAbsolute + kRelative * std::abs(raster);
}

std::vector<Light> sceneLights(bool keyCastsShadows) {
  // From above and behind, so the brow and the ears cast shadows the default head's convex cage can show.
  Light key;
  key.direction = {0.2f, 1.0f, -0.5f};
  key.color = {1.0f, 0.9f, 0.8f};
  key.intensity = 0.8f;
  key.castsShadows = keyCastsShadows;
  Light point;
  point.type = LightType::Point;
  point.position = {-0.25f, 0.05f, 0.3f};
  point.color = {0.3f, 0.5f, 1.0f};
  point.intensity = 0.04f;
  Light back;  // behind the head, so forward scatter shows at the silhouette seen from the front
  back.direction = {0.1f, 0.2f, -1.0f};
  back.color = {1.0f, 0.6f, 0.5f};
  back.intensity = 0.6f;
  return {key, point, back};
}

glm::mat4 sceneModel() {
  return glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.02f, -0.01f, 0.05f)), 0.4f,
                     glm::normalize(glm::vec3(0.2f, 1.0f, 0.1f)));
}

RenderMesh refinedHead(uint32_t level) {
  const ControlMesh cage = makeDefaultHeadCage();
  SubdivOptions options;
  options.level = level;
  auto topology = refine(cage, options);
  EXPECT_TRUE(topology.ok()) << topology.error().describe();
  if (!topology.ok()) return {};
  auto mesh = evaluate(topology.value(), cage.positions, cage.uvs);
  EXPECT_TRUE(mesh.ok()) << mesh.error().describe();
  return mesh.ok() ? mesh.value() : RenderMesh{};
}

}  // namespace

void ComputeLightHarness::setUp(rhi::Device& device) {
  device_ = &device;
  shaders_ = std::make_unique<ShaderCache>(*device_);
  auto raster = TextureLightPass::create(*device_, *shaders_);
  ASSERT_TRUE(raster.ok()) << raster.error().describe();
  rasterPass_.emplace(std::move(raster.value()));
  auto compute = TextureLightComputePass::create(*device_, *shaders_);
  ASSERT_TRUE(compute.ok()) << compute.error().describe();
  computePass_.emplace(std::move(compute.value()));
  auto shadow = ShadowPass::create(*device_, *shaders_);
  ASSERT_TRUE(shadow.ok()) << shadow.error().describe();
  shadowPass_.emplace(std::move(shadow.value()));

  mesh_ = refinedHead(1);
  auto uploaded = GpuMesh::upload(*device_, mesh_, "head");
  ASSERT_TRUE(uploaded.ok()) << uploaded.error().describe();
  gpuMesh_ = std::move(uploaded.value());
  auto built = buildTexelSurfaceMap(mesh_.uvs, mesh_.indices, kWidth, kHeight, kBand);
  ASSERT_TRUE(built.ok()) << built.error().describe();
  map_ = std::move(built.value());
  // Every tile listed, so the pass writes every texel the raster pass does.
  auto gpuMapped =
      GpuTexelSurfaceMap::upload(*device_, map_, mesh_.indices, "head", GpuTexelSurfaceMap::Tiles::Every);
  ASSERT_TRUE(gpuMapped.ok()) << gpuMapped.error().describe();
  gpuMap_ = std::move(gpuMapped.value());

  using Usage = rhi::TextureUsage;
  rasterTarget_ = lightTexture(Usage::RenderTarget | Usage::Sampled | Usage::CopySrc, "test.light_raster");
  // RenderTarget only so the test can poison it.
  computeTarget_ = lightTexture(Usage::Storage | Usage::RenderTarget | Usage::Sampled | Usage::CopySrc,
                                "test.light_compute");
  auto shadowMapTexture = ShadowPass::createShadowMap(*device_, kShadowSize, "test.shadow");
  ASSERT_TRUE(shadowMapTexture.ok()) << shadowMapTexture.error().describe();
  shadowMap_ = std::move(shadowMapTexture.value());
  blurSizes_ = blurSizeMap();
}

rhi::OwnedTexture ComputeLightHarness::lightTexture(rhi::TextureUsage usage, const char* name) {
  auto created = rhi::own(
      *device_, device_->createTexture({kWidth, kHeight, 1, TextureLightPass::kLightFormat, usage, name}));
  EXPECT_TRUE(created.ok()) << created.error().describe();
  return created.ok() ? std::move(created.value()) : rhi::OwnedTexture{};
}

// A smooth R32F map in [0.2, 1.4], sampled linearly: a real blur-size map's look.
rhi::OwnedTexture ComputeLightHarness::blurSizeMap() {
  constexpr uint32_t kSide = 64;
  std::vector<float> values(kSide * kSide);
  for (uint32_t y = 0; y < kSide; ++y)
    for (uint32_t x = 0; x < kSide; ++x)
      values[y * kSide + x] = 0.8f + 0.6f * std::sin(0.2f * float(x)) * std::cos(0.15f * float(y));
  auto created = rhi::own(
      *device_,
      device_->createTexture({kSide, kSide, 1, rhi::Format::R32F,
                              rhi::TextureUsage::Sampled | rhi::TextureUsage::CopyDst, "test.blur_size"}));
  EXPECT_TRUE(created.ok()) << created.error().describe();
  if (!created.ok()) return {};
  EXPECT_TRUE(device_->writeTexture(created->get(), 0, std::as_bytes(std::span(values))).ok());
  return std::move(created.value());
}

TextureLightPass::Inputs ComputeLightHarness::inputsFor(const ComputeLightScene& scene) {
  lights_ = sceneLights(scene.shadows);
  TextureLightPass::Inputs inputs;
  inputs.mesh = &gpuMesh_;
  inputs.modelToWorld = sceneModel();
  inputs.lights = lights_;
  inputs.width = kWidth;
  inputs.height = kHeight;
  inputs.cameraPosition = {0.5f, 0.05f, -0.4f};
  inputs.scatterStrength = scene.scatter;
  if (scene.shadows) {
    auto sphere = boundingSphere(mesh_.positions, inputs.modelToWorld);
    EXPECT_TRUE(sphere.ok());
    auto projection = fitShadowProjection(lights_[0], sphere->center, sphere->radius);
    EXPECT_TRUE(projection.ok());
    inputs.shadow.map = shadowMap_.get();
    inputs.shadow.projection = projection.value();
    inputs.shadow.size = kShadowSize;
    inputs.shadow.pcfTaps = scene.pcfTaps;
    inputs.shadow.normalOffsetTexels = scene.pcfTaps > 1 ? 2.5f : 2.0f;
  }
  if (scene.blurSizeMap) {
    inputs.blurSizeMap = blurSizes_.get();
    inputs.blurSizeScale = 1.5f;
  }
  return inputs;
}

// Records the shadow pass when the scene has one, then the raster or the compute pass into its poisoned
// target, and reads it back.
TexturePixels ComputeLightHarness::run(TextureLightPass::Inputs inputs, bool compute,
                                       const GpuTexelSurfaceMap* map) {
  inputs.target = compute ? computeTarget_.get() : rasterTarget_.get();
  poisonTexture(*device_, inputs.target, kPoison);
  const TextureLightPass::Features features = TextureLightPass::featuresOf(inputs);
  EXPECT_TRUE(compute ? computePass_->prepare(*device_, *shaders_, features).ok()
                      : rasterPass_->prepare(*device_, *shaders_, features).ok());
  auto list = device_->createCommandList();
  EXPECT_TRUE(list.ok());
  if (!list.ok()) return {};
  if (features.shadows)
    shadowPass_->record(*list.value(),
                        {&gpuMesh_, inputs.modelToWorld, inputs.shadow.projection.viewProjection(),
                         inputs.shadow.map, inputs.shadow.size});
  if (compute)
    computePass_->record(*list.value(), {inputs, (map ? *map : gpuMap_).buffers()});
  else
    rasterPass_->record(*list.value(), inputs);
  auto submitted = device_->submit(*list.value());
  EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
  auto pixels = readTexture(*device_, inputs.target, kWidth, kHeight, TextureLightPass::kLightFormat);
  EXPECT_TRUE(pixels.ok()) << pixels.error().describe();
  return pixels.ok() ? std::move(pixels.value()) : TexturePixels{};
}

const ComputeLightScene kComputeLightScenes[5] = {
    {"plain"},
    {"shadows", true},
    {"shadows+pcf8+scatter", true, 8, 0.6f},
    {"scatter+blur_size_map", false, 1, 0.6f, true},
    {"shadows+pcf16+scatter+blur_size_map", true, 16, 0.6f, true}};

void ComputeLightHarness::expectComputeMatchesRaster() {
  TexturePixels plain;
  for (const ComputeLightScene& scene : kComputeLightScenes) {
    SCOPED_TRACE(scene.name);
    const TextureLightPass::Inputs inputs = inputsFor(scene);
    const TexturePixels raster = run(inputs, false), compute = run(inputs, true);
    ASSERT_EQ(raster.values.size(), size_t(kWidth) * kHeight * 4);
    ASSERT_EQ(compute.values.size(), raster.values.size());
    if (plain.values.empty()) plain = raster;
    size_t both = 0, onlyOne = 0, disagreeing = 0, badEmpty = 0, unwritten = 0, featureShows = 0;
    float worst = 0.0f;
    for (uint32_t y = 0; y < kHeight; ++y) {
      for (uint32_t x = 0; x < kWidth; ++x) {
        const size_t i = (size_t(y) * kWidth + x) * 4;
        const float *r = &raster.values[i], *c = &compute.values[i];
        const TexelSurfaceMap::Kind kind = map_.decode(x, y).kind;
        for (int k = 0; k < 4; ++k) unwritten += !std::isfinite(c[k]) || c[k] == kPoison;
        if (kind == TexelSurfaceMap::Kind::Empty)
          for (int k = 0; k < 4; ++k) badEmpty += c[k] != 0.0f;
        const bool rasterCovered = r[3] > 0.0f, mapCovered = kind == TexelSurfaceMap::Kind::Covered;
        if (rasterCovered != mapCovered) ++onlyOne;
        if (!rasterCovered || !mapCovered) continue;
        ++both;
        bool differs = false, differsFromPlain = false;
        for (int k = 0; k < 4; ++k) differsFromPlain |= std::abs(r[k] - plain.values[i + k]) > 0.01f;
        featureShows += differsFromPlain;
        for (int k = 0; k < 4; ++k) {
          differs |= !agrees(c[k], r[k]);
          worst = std::max(worst, std::abs(c[k] - r[k]));
        }
        disagreeing += differs;
      }
    }
    std::printf("  %s: %zu texels both cover, %zu only one, %zu disagreeing, largest difference %g\n",
                scene.name, both, onlyOne, disagreeing, double(worst));
    EXPECT_EQ(unwritten, 0u);
    EXPECT_EQ(badEmpty, 0u);
    EXPECT_EQ(disagreeing, 0u) << "largest channel difference " << worst;
    EXPECT_GT(both, size_t(kWidth) * kHeight / 3);
    EXPECT_LE(double(onlyOne), kMaxCoverageDisagreement * double(both));
    if (&scene != &kComputeLightScenes[0]) {
      EXPECT_GT(featureShows, both / 100) << "the scene's features should show";
    }
  }
}

// Gutter texels light the posed surface extrapolated to their own centres in their nearest chart texel's
// triangle: the CPU lights that point (double precision, the map's decoded barycentrics) for comparison.
void ComputeLightHarness::expectGutterLightsTheExtrapolatedSurface() {
  const ComputeLightScene scene{"scatter", false, 1, 0.6f};
  const TextureLightPass::Inputs inputs = inputsFor(scene);
  const TexturePixels compute = run(inputs, true);
  ASSERT_EQ(compute.values.size(), size_t(kWidth) * kHeight * 4);
  const glm::dmat4 model(inputs.modelToWorld);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(model)));
  ReferenceFeatures features;
  features.cameraPosition = glm::dvec3(inputs.cameraPosition);
  features.scatterStrength = inputs.scatterStrength;
  features.scatterF0 = inputs.scatterF0;
  size_t gutter = 0, disagreeing = 0, nonZeroRing = 0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const TexelSurfaceMap::Surface surface = map_.decode(x, y);
      if (surface.kind != TexelSurfaceMap::Kind::Gutter) continue;
      ++gutter;
      glm::dvec3 position(0.0), normal(0.0);
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = mesh_.indices[size_t(surface.triangle) * 3 + k];
        position += double(surface.barycentrics[k]) * glm::dvec3(mesh_.positions[v]);
        normal += double(surface.barycentrics[k]) * glm::dvec3(mesh_.normals[v]);
      }
      const glm::dvec3 world = glm::dvec3(model * glm::dvec4(position, 1.0));
      normal = normalMatrix * normal;
      normal = glm::length(normal) > 1e-12 ? glm::normalize(normal) : glm::dvec3(0.0, 0.0, 1.0);
      const glm::dvec3 expected = referenceIrradiance(lights_, world, normal, features);
      const float* c = &compute.values[(size_t(y) * kWidth + x) * 4];
      bool differs = c[3] != 1.0f;
      for (int k = 0; k < 3; ++k) differs |= !agrees(c[k], float(expected[k]));
      disagreeing += differs;
      nonZeroRing += c[0] + c[1] + c[2] > 0.0f;
    }
  }
  std::printf("  %zu gutter texels, %zu disagreeing, %zu lit\n", gutter, disagreeing, nonZeroRing);
  EXPECT_GT(gutter, 1000u);
  EXPECT_EQ(disagreeing, 0u);
  EXPECT_GT(nonZeroRing, gutter / 2) << "the gutter should carry light, not the clear's black";
}

void ComputeLightHarness::expectEmptyTilesAreUntouched() {
  auto listed = GpuTexelSurfaceMap::upload(*device_, map_, mesh_.indices, "head.listed");
  ASSERT_TRUE(listed.ok()) << listed.error().describe();
  const TextureLightPass::Inputs inputs = inputsFor(kComputeLightScenes[2]);
  const TexturePixels every = run(inputs, true), skipping = run(inputs, true, &listed.value());
  ASSERT_EQ(every.values.size(), size_t(kWidth) * kHeight * 4);
  ASSERT_EQ(skipping.values.size(), every.values.size());
  std::vector<bool> isListed(size_t(map_.tilesX()) * map_.tilesY(), false);
  for (uint32_t tile : map_.tiles) isListed[(tile >> 16) * map_.tilesX() + (tile & 0xFFFF)] = true;
  size_t untouched = 0, poisonLost = 0, differing = 0, listedCovered = 0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const size_t i = (size_t(y) * kWidth + x) * 4;
      const bool inList = isListed[(y / TexelSurfaceMap::kTile) * map_.tilesX() + x / TexelSurfaceMap::kTile];
      if (!inList) {
        EXPECT_EQ(map_.decode(x, y).kind, TexelSurfaceMap::Kind::Empty) << x << ", " << y;
      }
      for (int k = 0; k < 4; ++k) {
        if (!inList) poisonLost += skipping.values[i + k] != kPoison;
        if (inList) differing += skipping.values[i + k] != every.values[i + k];
      }
      untouched += !inList;
      listedCovered += inList && map_.decode(x, y).kind == TexelSurfaceMap::Kind::Covered;
    }
  }
  std::printf("  %zu of %u tiles listed; %zu texels in unlisted tiles\n", map_.tiles.size(),
              map_.tilesX() * map_.tilesY(), untouched);
  EXPECT_GT(untouched, 0u) << "the layout should leave some tiles empty";
  EXPECT_EQ(poisonLost, 0u) << "texels of unlisted tiles were written";
  EXPECT_EQ(differing, 0u) << "listed tiles differ from lighting every tile";
  EXPECT_GT(listedCovered, size_t(kWidth) * kHeight / 3);
}

void ComputeLightHarness::expectAnUnpreparedVariantFailsTheList() {
  TextureLightPass::Inputs inputs = inputsFor({"scatter", false, 1, 0.5f});
  inputs.target = computeTarget_.get();
  EXPECT_FALSE(computePass_->isPrepared(TextureLightPass::featuresOf(inputs)));
  EXPECT_TRUE(computePass_->isPrepared({}));
  auto list = device_->createCommandList();
  ASSERT_TRUE(list.ok());
  computePass_->record(*list.value(), {inputs, gpuMap_.buffers()});
  EXPECT_FALSE(list.value()->status().ok());
  EXPECT_FALSE(device_->submit(*list.value()).ok());
  EXPECT_EQ(TextureLightComputePass::variantName({true, true, true, 8}),
            "dermis.texture_light_compute+shadows+scatter+blur_size_map+pcf8");
}

}  // namespace dermis::test
