// Whole frames (and the texture-space lighting pass on its own) on extreme inputs: invalid lights,
// zero-length and NaN normals, degenerate UV triangles, specular exponents 0 and 1e4, characters at 1e-3 and
// 1e3 world units with shadows, and a one-texel light texture. Every texel of every stage must stay finite;
// each case states what else holds and why.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/default_scene.h"
#include "gpu/gpu_mesh.h"
#include "gpu/shader_cache.h"
#include "passes/texture_light_pass.h"
#include "stability_checks.h"
#include "stability_fixture.h"
#include "stability_frame.h"

namespace dermis::stability {
namespace {

using Frames = OnDevice;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

FrameCase planeFrame(uint32_t lightSize = 64) {
  FrameCase frame;
  frame.character.name = "plane";
  frame.character.cage = planeCage(0.1f);
  frame.character.subdivision.level = 0;
  frame.character.lightTextureWidth = frame.character.lightTextureHeight = lightSize;
  frame.camera = lookAtCamera({0.0f, 0.0f, 0.4f}, {0.0f, 0.0f, 0.0f});
  frame.lights = {directionalAt(30.0, 1.0f, true)};
  frame.settings.shadowMapSize = 256;
  frame.imageSize = 64;
  return frame;
}

void expectEveryStageFinite(const FrameOutputs& out) {
  EXPECT_TRUE(allFinite(out.light, "light texture"));
  if (!out.dilated.values.empty()) {
    EXPECT_TRUE(allFinite(out.dilated, "dilated light"));
  }
  if (!out.blurred.values.empty()) {
    EXPECT_TRUE(allFinite(out.blurred, "blurred light"));
  }
  EXPECT_TRUE(allFinite(out.color, "final image"));
}

TEST_P(Frames, InvalidLightsAreRejectedAndTheNextFrameRenders) {
  std::vector<Light> bad(5, directionalAt(0.0));
  bad[0].direction = glm::vec3(0.0f);
  bad[1].intensity = kNaN;
  bad[2].color = glm::vec3(1.0f, kInf, 1.0f);
  bad[3].intensity = -1.0f;
  bad[4].type = LightType::Point;
  bad[4].position = glm::vec3(kNaN);
  for (size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE("bad light " + std::to_string(i));
    FrameCase frame = planeFrame();
    frame.lights = {directionalAt(0.0), bad[i]};
    auto out = renderFrame(device(), frame);
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(out.error().id, uint32_t(MessageId::RendererLights)) << out.error().describe();
    EXPECT_NE(out.error().message.find("light 1"), std::string::npos) << out.error().describe();
  }
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), planeFrame()));
  expectEveryStageFinite(out);
}

// The texture-space lighting pass alone on a square whose render mesh carries zero-length normals: the shader
// falls back to +Z, the square's true normal, so every covered texel is exactly I cos(30 degrees). NaN
// normals never reach a pass: uploading the mesh fails.
TEST_P(Frames, ZeroLengthNormalsFallBackToPlusZAndNaNNormalsAreRejectedOnUpload) {
  ShaderCache shaders(device());
  STABILITY_ASSERT_OK_AND_ASSIGN(RenderMesh mesh, triangulate(planeCage(0.1f)));
  for (glm::vec3& n : mesh.normals) n = glm::vec3(0.0f);
  STABILITY_ASSERT_OK_AND_ASSIGN(GpuMesh gpuMesh, GpuMesh::upload(device(), mesh, "zero_normals"));
  STABILITY_ASSERT_OK_AND_ASSIGN(TextureLightPass pass, TextureLightPass::create(device(), shaders));
  constexpr uint32_t kSize = 64;
  STABILITY_ASSERT_OK_AND_ASSIGN(
      rhi::OwnedTexture light,
      rhi::own(device(), device().createTexture({kSize, kSize, 1, TextureLightPass::kLightFormat,
                                                 rhi::TextureUsage::RenderTarget |
                                                     rhi::TextureUsage::Sampled | rhi::TextureUsage::CopySrc,
                                                 "light"})));
  const std::vector<Light> lights = {directionalAt(30.0)};
  STABILITY_ASSERT_OK_AND_ASSIGN(auto list, device().createCommandList());
  pass.record(*list, {&gpuMesh, glm::mat4(1.0f), lights, light.get(), kSize, kSize});
  STABILITY_ASSERT_OK(device().submit(*list));
  STABILITY_ASSERT_OK_AND_ASSIGN(
      TexturePixels pixels, readTexture(device(), light.get(), kSize, kSize, TextureLightPass::kLightFormat));
  EXPECT_TRUE(allFinite(pixels, "light texture"));
  const CoveredStats stats = coveredStats(pixels);
  ASSERT_GT(stats.texels, 0u);
  const double expected = std::cos(glm::radians(30.0));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(stats.min[c], expected, expected * kHalfUlp);
    EXPECT_NEAR(stats.max[c], expected, expected * kHalfUlp);
  }

  mesh.normals[1] = glm::vec3(kNaN);
  auto rejected = GpuMesh::upload(device(), mesh, "nan_normals");
  ASSERT_FALSE(rejected.ok());
  EXPECT_EQ(rejected.error().id, uint32_t(MessageId::MeshNonFinite)) << rejected.error().describe();
}

// UV triangles of zero area cover no texel: the light texture stays empty (alpha 0), dilation has no seed to
// spread, and the final pass samples zeros: a black but finite character. A 1e6:1 stretched sliver covers at
// most a row of texels; whatever it covers holds the exact irradiance.
TEST_P(Frames, DegenerateUvTrianglesRenderFinite) {
  FrameCase collapsed = planeFrame();
  for (glm::vec2& uv : collapsed.character.cage.uvs) uv = glm::vec2(0.5f);
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs empty, renderFrame(device(), collapsed));
  expectEveryStageFinite(empty);
  EXPECT_EQ(coveredStats(empty.light).texels, 0u);
  for (float v : empty.blurred.values) ASSERT_EQ(v, 0.0f);

  FrameCase sliver = planeFrame();
  sliver.character.cage.uvs = {{0.1f, 0.5f}, {0.9f, 0.5f}, {0.9f, 0.5f + 8e-7f}, {0.1f, 0.5f + 8e-7f}};
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs thin, renderFrame(device(), sliver));
  expectEveryStageFinite(thin);
  const CoveredStats stats = coveredStats(thin.light);
  EXPECT_LE(stats.texels, 64u);
  if (stats.texels > 0) {
    const double expected = std::cos(glm::radians(30.0));
    EXPECT_NEAR(stats.max.x, expected, expected * kHalfUlp);
    EXPECT_NEAR(stats.min.x, expected, expected * kHalfUlp);
  }
}

// A flat disc of 64 triangles around one 64-valent vertex, Loop-refined twice, through the whole pipeline: a
// planar cage has a planar limit surface with every normal +Z, so every covered texel and every pixel of the
// disc is I cos(30 degrees) exactly (half-float conversions as in lighting_stability_test.cpp). A cage
// with an edge shared by three faces fails addCharacter with SubdivTopology, naming the edge.
TEST_P(Frames, SixtyFourValentDiscRendersExactlyAndANonManifoldCageIsRejected) {
  FrameCase frame = planeFrame();
  ControlMesh& disc = frame.character.cage;
  disc = ControlMesh{};
  disc.positions.push_back({0, 0, 0});
  disc.uvs.push_back({0.5f, 0.5f});
  constexpr uint32_t kValence = 64;
  for (uint32_t i = 0; i < kValence; ++i) {
    const float a = 2.0f * glm::pi<float>() * float(i) / kValence;
    disc.positions.push_back({0.1f * std::cos(a), 0.1f * std::sin(a), 0.0f});
    disc.uvs.push_back({0.5f + 0.4f * std::cos(a), 0.5f + 0.4f * std::sin(a)});
    disc.faceVertexCounts.push_back(3);
    disc.faceVertexIndices.insert(disc.faceVertexIndices.end(), {0, 1 + i, 1 + (i + 1) % kValence});
  }
  disc.faceUvIndices = disc.faceVertexIndices;
  frame.character.subdivision.level = 2;
  frame.settings.specular = false;
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), frame));
  expectEveryStageFinite(out);
  const double expected = std::cos(glm::radians(30.0));
  const CoveredStats light = coveredStats(out.light), blurred = coveredStats(out.blurred);
  ASSERT_GT(light.texels, 0u);
  EXPECT_NEAR(light.min.x, expected, expected / 2048.0);
  EXPECT_NEAR(light.max.x, expected, expected / 2048.0);
  EXPECT_NEAR(blurred.min.x, expected, 3.0 * expected / 2048.0);
  EXPECT_NEAR(blurred.max.x, expected, 3.0 * expected / 2048.0);

  ControlMesh& fin = frame.character.cage;
  fin = ControlMesh{};
  fin.positions = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, -0.1f, 0}, {0, 0, 0.1f}};
  fin.faceVertexCounts = {3, 3, 3};
  fin.faceVertexIndices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  auto rejected = renderFrame(device(), frame);
  ASSERT_FALSE(rejected.ok());
  EXPECT_EQ(rejected.error().id, uint32_t(MessageId::SubdivTopology)) << rejected.error().describe();
  EXPECT_NE(rejected.error().message.find("non-manifold edge (0, 1)"), std::string::npos)
      << rejected.error().describe();
}

// Every vertex at one point (a character scaled to nothing): without shadows every stage is finite (no
// triangle has area, nothing is covered); with shadows the bounding sphere has radius 0, no shadow map can be
// fitted to it, and the frame fails with RendererShadow rather than render a degenerate projection.
TEST_P(Frames, CollapsedCharacterRendersFiniteWithoutShadowsAndIsAClearErrorWithThem) {
  FrameCase frame = planeFrame();
  for (glm::vec3& p : frame.character.cage.positions) p = glm::vec3(0.0f);
  frame.settings.shadows = false;
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), frame));
  expectEveryStageFinite(out);
  frame.settings.shadows = true;
  auto shadowed = renderFrame(device(), frame);
  ASSERT_FALSE(shadowed.ok());
  EXPECT_EQ(shadowed.error().id, uint32_t(MessageId::RendererShadow)) << shadowed.error().describe();
}

// The final pass clamps the exponent to >= 1 (final.frag: max(1, exponent x map)), so 0 renders exactly as
// 1 and pow(0, 0) never occurs. At 1e4 the normalised lobe peaks at (1e4 + 8) / 8 = 1251 times the light:
// still finite, and bounded by diffuse + intensity x (n + 8) / 8 x I (N.H, N.L <= 1).
TEST_P(Frames, SpecularExponentZeroRendersAsOneAndTenThousandStaysFiniteAndBounded) {
  auto render = [&](float exponent) {
    FrameCase frame = planeFrame();
    frame.lights = {directionalAt(20.0, 1.0f, true)};
    frame.camera =
        lookAtCamera({-0.14f, 0.0f, 0.38f}, {0.0f, 0.0f, 0.0f});  // the mirror direction of the light
    frame.character.material.specularExponent = exponent;
    return renderFrame(device(), frame);
  };
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs zero, render(0.0f));
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs one, render(1.0f));
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs sharp, render(1e4f));
  expectEveryStageFinite(zero);
  expectEveryStageFinite(sharp);
  EXPECT_EQ(zero.color.values, one.color.values) << "exponent 0 must render exactly as exponent 1";
  const double bound = (1.0 + kDefaultSpecularIntensity * (1e4 + 8.0) / 8.0) * (1.0 + 1.0 / 1024.0);
  float brightest = 0.0f;
  for (float v : sharp.color.values) brightest = std::max(brightest, v);
  EXPECT_LE(brightest, bound);
  EXPECT_GT(brightest, 1.0f) << "the camera sits in the mirror direction: the highlight must show";
}

// Characters of 1e-3 and 1e3 world units: the shadow map is fitted to the bounding sphere, its orthographic
// depth range spans the sphere whatever its size, and the normal offset is measured in shadow-map texels, so
// shadow-map depth precision is the same at every scale and the light texture (directional lights: nothing
// depends on distance) must match the unit-scale one. Bound: at most 0.5% of covered texels may differ by
// more than 1% of the brightest texel (texels on a shadow edge, where a depth comparison rounding the other
// way flips a texel).
Result<FrameOutputs> renderHeadAtScale(rhi::Device& device, float scale,
                                       RenderSettings::TextureLightImplementation lighting) {
  FrameCase frame;
  frame.character.name = "head";
  frame.character.cage = makeDefaultHeadCage();
  frame.character.subdivision.level = 1;
  frame.character.modelToWorld = glm::scale(glm::mat4(1.0f), glm::vec3(scale));
  frame.character.lightTextureWidth = frame.character.lightTextureHeight = 128;
  frame.camera = lookAtCamera(scale * glm::vec3(0.0f, 0.05f, 0.6f), scale * glm::vec3(0.0f, 0.05f, 0.0f));
  Light key = directionalAt(60.0, 1.0f, true);  // from the side: the nose shadows the cheek
  key.direction.y = 0.3f;
  Light fill = directionalAt(-40.0, 0.3f);
  frame.lights = {key, fill};
  frame.settings.shadowMapSize = 512;
  frame.settings.textureLightImplementation = lighting;
  frame.imageSize = 64;
  return renderFrame(device, frame);
}

// The light-texture values (4 a texel) that differ from `unit` by more than 1% of its brightest, counting
// only texels `mask` covers.
size_t valuesOffByOnePercent(const FrameOutputs& unit, const FrameOutputs& scaled, const FrameOutputs& mask) {
  const CoveredStats reference = coveredStats(unit.light);
  const double brightest = std::max({reference.max.x, reference.max.y, reference.max.z});
  size_t differing = 0;
  for (size_t i = 0; i < unit.light.values.size(); ++i)
    differing += mask.light.values[i / 4 * 4 + 3] > 0.0f &&
                 std::abs(unit.light.values[i] - scaled.light.values[i]) > 0.01 * brightest;
  return differing;
}

// Renders the head at scales 1e-3 and 1e3 with `lighting` and holds each to `unit` (the same at scale 1)
// over the texels `charts` covers: at most 0.5% of their values off by more than 1% of the brightest.
void expectScalesShadeLikeUnit(rhi::Device& device, RenderSettings::TextureLightImplementation lighting,
                               const FrameOutputs& unit, const FrameOutputs& charts) {
  expectEveryStageFinite(unit);
  const CoveredStats covered = coveredStats(charts.light);
  for (float scale : {1e-3f, 1e3f}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs scaled, renderHeadAtScale(device, scale, lighting));
    expectEveryStageFinite(scaled);
    const size_t differing = valuesOffByOnePercent(unit, scaled, charts);
    EXPECT_LE(double(differing), 0.005 * 4 * double(covered.texels))
        << differing << " light-texture values differ by more than 1% of the brightest";
  }
}

// The raster chain, whose light texture holds the covered texels alone.
TEST_P(Frames, CharactersAtScale1eMinus3And1e3ShadeLikeAtScale1) {
  constexpr auto raster = RenderSettings::TextureLightImplementation::Raster;
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs unit, renderHeadAtScale(device(), 1.0f, raster));
  expectScalesShadeLikeUnit(device(), raster, unit, unit);
}

// The compute chain (the default) under the same bound, on the texels the UV charts cover (the raster
// chain's coverage): it also lights its gutter, as wide as the blur's band, which is in millimetres and so
// spans other texels at each scale.
TEST_P(Frames, ComputeChainAtScale1eMinus3And1e3ShadesLikeAtScale1OnChartTexels) {
  constexpr auto compute = RenderSettings::TextureLightImplementation::Compute;
  STABILITY_ASSERT_OK_AND_ASSIGN(
      FrameOutputs charts,
      renderHeadAtScale(device(), 1.0f, RenderSettings::TextureLightImplementation::Raster));
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs unit, renderHeadAtScale(device(), 1.0f, compute));
  expectScalesShadeLikeUnit(device(), compute, unit, charts);
}

// A one-texel light texture: its single texel (centre uv (0.5, 0.5)) lies on the square, so the whole
// pipeline carries one irradiance value and the final image shows it on every pixel of the square (specular
// off).
TEST_P(Frames, OneTexelLightTextureCarriesItsSingleValueThroughEveryStage) {
  FrameCase frame = planeFrame(1);
  frame.settings.specular = false;
  STABILITY_ASSERT_OK_AND_ASSIGN(FrameOutputs out, renderFrame(device(), frame));
  expectEveryStageFinite(out);
  const double expected = std::cos(glm::radians(30.0));
  ASSERT_EQ(out.light.values.size(), 4u);
  EXPECT_NEAR(out.light.values[0], expected, expected * kHalfUlp);
  EXPECT_NEAR(out.blurred.values[0], expected, 3 * expected * kHalfUlp);
  size_t square = 0;
  for (size_t p = 0; p < out.color.values.size(); p += 4) {
    if (out.color.values[p] == 0.0f) continue;  // background
    ++square;
    EXPECT_NEAR(out.color.values[p], expected, 4 * expected * kHalfUlp) << "pixel " << p / 4;
  }
  EXPECT_GT(square, 0u);
}

}  // namespace

STABILITY_ON_EVERY_BACKEND(Frames);

}  // namespace dermis::stability
