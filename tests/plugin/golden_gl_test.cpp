// Golden images of whole frames on OpenGL (llvmpipe): the key light's shadow map, texture-space lighting,
// dilation, the Poisson-disc blur and the final pass tone-mapped into sRGB, against PNGs committed in
// tests/golden.
//   lee_perry_smith.png  the Lee Perry-Smith scan (shared assets; skipped without them), imported from its
//   glb with
//                        a sidecar material naming its colour, specular and normal maps
//   default_head.png     the embedded default head, refined twice, with its procedural material (needs no
//   asset)
// Regenerate after an intended change, and look at the result before committing it:
//   env DERMIS_UPDATE_GOLDEN=1 <build>/tests/plugin/dermis_golden_gl_tests
// On a mismatch <name>.actual.png and <name>.diff.png (absolute difference, times 16) are written to
// DERMIS_TEST_OUTPUT_DIR and their paths printed.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include "checked_gl_device.h"
#include "dermis/default_scene.h"
#include "dermis/image.h"
#include "dermis/import/gltf.h"
#include "dermis/import/material_convert.h"
#include "dermis/integrations/egl_context.h"
#include "dermis/readback.h"
#include "dermis/subdiv.h"
#include "dermis/tangents.h"
#include "gpu/gpu_material.h"
#include "model/shadow_fit.h"
#include "passes/blur_pass.h"
#include "passes/dilation_pass.h"
#include "passes/final_pass.h"
#include "passes/shadow_pass.h"
#include "passes/texture_light_pass.h"
#include "test_assets.h"

namespace dermis {
namespace {

constexpr uint32_t kImageSize = 256;
constexpr uint32_t kShadowMapSize = 512;
// A pixel differs when a channel is more than 3/255 off; up to 0.1% may differ (silhouette and shadow edges,
// where another rasterizer's tie-breaking or filtering moves a pixel over).
constexpr float kChannelTolerance = 3.0f / 255.0f;
constexpr double kMaxDifferingFraction = 0.001;

struct Frame {
  RenderMesh mesh;  // with tangents
  Material material;
  glm::mat4 modelToWorld{1.0f};
  std::vector<Light> lights = makeDefaultLights();
  glm::vec3 eye{0.0f}, target{0.0f};
  float verticalFovDegrees = 30.0f;
  uint32_t lightTextureSize = 512;  // about two texels per pixel of the face at kImageSize
  float millimetresPerUnit = 1.0f;  // scales the blur to skin's diffusion lengths
  float exposure = 1.0f;
};

// Texels per millimetre of surface, averaged over the mesh: the square root of UV area (in texels) over
// surface area (in mm^2).
double texelsPerMillimetre(const Frame& frame) {
  double uvArea = 0.0, surfaceArea = 0.0;
  const RenderMesh& m = frame.mesh;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const glm::dvec2 du = glm::dvec2(m.uvs[b] - m.uvs[a]), dv = glm::dvec2(m.uvs[c] - m.uvs[a]);
    uvArea += 0.5 * std::abs(du.x * dv.y - du.y * dv.x);
    const glm::dvec3 pa = glm::dvec3(frame.modelToWorld * glm::vec4(m.positions[a], 1.0f));
    const glm::dvec3 pb = glm::dvec3(frame.modelToWorld * glm::vec4(m.positions[b], 1.0f));
    const glm::dvec3 pc = glm::dvec3(frame.modelToWorld * glm::vec4(m.positions[c], 1.0f));
    surfaceArea += 0.5 * glm::length(glm::cross(pb - pa, pc - pa));
  }
  const double texels = uvArea * double(frame.lightTextureSize) * frame.lightTextureSize;
  return std::sqrt(texels / (surfaceArea * frame.millimetresPerUnit * frame.millimetresPerUnit));
}

Result<rhi::OwnedTexture> texture(rhi::Device& device, uint32_t w, uint32_t h, rhi::Format format,
                                  rhi::TextureUsage usage, const char* name) {
  return rhi::own(device, device.createTexture({w, h, 1, format, usage, name}));
}

// The frame, top row first (as image files store it).
Result<image::Image> render(rhi::Device& device, const Frame& frame) {
  ShaderCache shaders(device);
  DERMIS_ASSIGN_OR_RETURN(GpuMesh mesh, GpuMesh::upload(device, frame.mesh, "golden"));
  DERMIS_ASSIGN_OR_RETURN(GpuMaterial material, GpuMaterial::upload(device, frame.material));
  const uint32_t size = frame.lightTextureSize;
  using Usage = rhi::TextureUsage;

  DERMIS_ASSIGN_OR_RETURN(ShadowPass shadow, ShadowPass::create(device, shaders));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture shadowMap,
                          ShadowPass::createShadowMap(device, kShadowMapSize, "shadow"));
  DERMIS_ASSIGN_OR_RETURN(BoundingSphere sphere, boundingSphere(frame.mesh.positions, frame.modelToWorld));
  const Light& key = frame.lights.front();  // makeDefaultLights' key casts shadows
  DERMIS_ASSIGN_OR_RETURN(ShadowProjection projection,
                          fitShadowProjection(key, sphere.center, sphere.radius));

  DERMIS_ASSIGN_OR_RETURN(TextureLightPass textureLight, TextureLightPass::create(device, shaders));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture light, texture(device, size, size, TextureLightPass::kLightFormat,
                                                           Usage::RenderTarget | Usage::Sampled, "light"));
  TextureLightPass::Inputs lighting;
  lighting.mesh = &mesh;
  lighting.modelToWorld = frame.modelToWorld;
  lighting.lights = frame.lights;
  lighting.target = light.get();
  lighting.width = lighting.height = size;
  lighting.cameraPosition = frame.eye;
  lighting.shadow.map = shadowMap.get();
  lighting.shadow.projection = projection;
  lighting.shadow.size = kShadowMapSize;
  lighting.blurSizeMap = material.blurSize.get();  // the map times its scale already
  DERMIS_TRY(textureLight.prepare(device, shaders, TextureLightPass::featuresOf(lighting)));

  const float radius = float(2.5 * texelsPerMillimetre(frame));  // red's Poisson disc, in texels
  DERMIS_ASSIGN_OR_RETURN(DilationPass dilation, DilationPass::create(device, shaders));
  DERMIS_ASSIGN_OR_RETURN(DilationPass::SeedBuffers seeds,
                          DilationPass::createSeedBuffers(device, size, size, "seeds"));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture dilated,
                          texture(device, size, size, TextureLightPass::kLightFormat,
                                  Usage::Storage | Usage::Sampled, "dilated"));
  DERMIS_ASSIGN_OR_RETURN(BlurPass blur,
                          BlurPass::create(device, shaders, {BlurPass::Variant::Compute, 32, true}));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture blurred,
                          texture(device, size, size, TextureLightPass::kLightFormat,
                                  Usage::Storage | Usage::Sampled, "blurred"));

  // The disc radius is set in texels here (from the mesh's mean texel density), so the stretch map is 1 mm
  // per texel everywhere: the image stays the one the golden holds, independent of the stretch pass.
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture stretch, texture(device, size, size, rhi::Format::RGBA16F,
                                                             Usage::Sampled | Usage::CopyDst, "stretch"));
  {
    const uint16_t one = glm::packHalf1x16(1.0f), zero = glm::packHalf1x16(0.0f);
    std::vector<uint16_t> texels(size_t(size) * size * 4, one);
    for (size_t i = 2; i < texels.size(); i += 4) texels[i] = zero;
    DERMIS_TRY(device.writeTexture(stretch.get(), 0, std::as_bytes(std::span(texels))));
  }
  DERMIS_ASSIGN_OR_RETURN(
      FinalPass final,
      FinalPass::create(device, shaders, FinalPass::configFor(material, FinalPass::Output::ToneMappedSrgb)));
  DERMIS_ASSIGN_OR_RETURN(rhi::OwnedTexture color,
                          texture(device, kImageSize, kImageSize, rhi::Format::RGBA8_SRGB,
                                  Usage::RenderTarget | Usage::CopySrc, "color"));
  DERMIS_ASSIGN_OR_RETURN(
      rhi::OwnedTexture depth,
      texture(device, kImageSize, kImageSize, FinalPass::kDepthFormat, Usage::DepthTarget, "depth"));

  DERMIS_ASSIGN_OR_RETURN(std::unique_ptr<rhi::CommandList> list, device.createCommandList());
  shadow.record(*list,
                {&mesh, frame.modelToWorld, projection.viewProjection(), shadowMap.get(), kShadowMapSize});
  textureLight.record(*list, lighting);
  dilation.record(*list, {light.get(), dilated.get(), seeds.ping.get(), seeds.pong.get(), size, size,
                          uint32_t(std::ceil(radius)) + 2});
  BlurPass::Inputs blurring;
  blurring.source = dilated.get();
  blurring.target = blurred.get();
  blurring.width = blurring.height = size;
  blurring.stretch = stretch.get();
  blurring.radiusMm =
      radius * glm::vec3(1.0f, 0.37f, 0.19f);  // the per-channel scale the goldens were made with
  blur.record(*list, blurring);
  FinalPass::Inputs shading;
  shading.mesh = &mesh;
  shading.material = &material;
  shading.modelToWorld = frame.modelToWorld;
  shading.viewProjection = glm::perspectiveRH_ZO(glm::radians(frame.verticalFovDegrees), 1.0f, 0.1f, 100.0f) *
                           glm::lookAt(frame.eye, frame.target, glm::vec3(0.0f, 1.0f, 0.0f));
  shading.cameraPosition = frame.eye;
  shading.lights = frame.lights;
  shading.blurredLight = blurred.get();
  shading.colorTarget = color.get();
  shading.depthTarget = depth.get();
  shading.width = shading.height = kImageSize;
  shading.clearColorValue = {0.02f, 0.02f, 0.025f, 1.0f};
  shading.exposure = frame.exposure;
  final.record(*list, shading);
  DERMIS_TRY(device.submit(*list));

  DERMIS_ASSIGN_OR_RETURN(TexturePixels pixels,
                          readTexture(device, color.get(), kImageSize, kImageSize, rhi::Format::RGBA8_SRGB));
  image::Image out{kImageSize, kImageSize, 4, true, std::move(pixels.values)};
  // GL's row 0 is the bottom of the picture (see final_pass.h); image files start at the top.
  if (!device.info().originTopLeft) image::flipVertically(out);
  return out;
}

std::filesystem::path goldenPath(const std::string& name) {
  return std::filesystem::path(DERMIS_GOLDEN_DIR) / (name + ".png");
}

void expectMatchesGolden(const image::Image& actual, const std::string& name) {
  if (const char* update = std::getenv("DERMIS_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    auto written = image::writeImage(goldenPath(name), actual);
    ASSERT_TRUE(written.ok()) << written.error().describe();
    GTEST_SKIP() << "golden image updated: " << goldenPath(name).string();
  }
  auto golden = image::readImage(goldenPath(name));
  ASSERT_TRUE(golden.ok()) << golden.error().describe() << " (generate it with DERMIS_UPDATE_GOLDEN=1)";
  ASSERT_EQ(golden->width, actual.width);
  ASSERT_EQ(golden->height, actual.height);
  ASSERT_GE(golden->channels, 3u);

  image::Image diff{actual.width, actual.height, 3, true,
                    std::vector<float>(size_t(actual.width) * actual.height * 3)};
  size_t differing = 0;
  float maxDifference = 0.0f;
  for (uint32_t y = 0; y < actual.height; ++y)
    for (uint32_t x = 0; x < actual.width; ++x) {
      bool differs = false;
      for (uint32_t c = 0; c < 3; ++c) {
        const float d = std::abs(actual.at(x, y, c) - golden->at(x, y, c));
        maxDifference = std::max(maxDifference, d);
        differs = differs || d > kChannelTolerance;
        diff.at(x, y, c) = std::min(1.0f, 16.0f * d);
      }
      differing += differs;
    }
  const double fraction = double(differing) / (double(actual.width) * actual.height);
  if (fraction <= kMaxDifferingFraction) return;
  const std::filesystem::path actualPath = test::outputDir() / (name + ".actual.png");
  const std::filesystem::path diffPath = test::outputDir() / (name + ".diff.png");
  EXPECT_TRUE(image::writeImage(actualPath, actual).ok());
  EXPECT_TRUE(image::writeImage(diffPath, diff).ok());
  ADD_FAILURE() << name << ": " << differing << " pixels (" << 100.0 * fraction << "%) differ by more than "
                << kChannelTolerance * 255.0f << "/255 (max " << maxDifference * 255.0f
                << "/255)\n  actual: " << actualPath.string() << "\n  diff:   " << diffPath.string()
                << "\n  golden: " << goldenPath(name).string();
}

struct Golden : ::testing::Test {
  void SetUp() override {
    auto created = test::createCheckedGlDevice();
    ASSERT_TRUE(created.ok()) << created.error().describe();
    gl = std::move(created.value());
  }
  egl::HeadlessGl gl;
};

TEST_F(Golden, DefaultHeadWithProceduralMaterial) {
  const ControlMesh cage = makeDefaultHeadCage();
  auto topology = refine(cage, {});
  ASSERT_TRUE(topology.ok()) << topology.error().describe();
  auto mesh = evaluate(*topology, cage.positions, cage.uvs);
  ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
  Frame frame;
  frame.mesh = std::move(mesh.value());
  frame.material = makeDefaultHeadMaterial(512);
  frame.eye = {0.16f, 0.05f, 0.5f};
  frame.target = {0.0f, -0.01f, 0.0f};
  frame.verticalFovDegrees = 34.0f;
  frame.millimetresPerUnit = 1000.0f;  // the cage is in metres
  auto image = render(*gl.device, frame);
  ASSERT_TRUE(image.ok()) << image.error().describe();
  expectMatchesGolden(*image, "default_head");
}

TEST_F(Golden, LeePerrySmithHead) {
  const std::string dir = "lee-perry-smith-head/";
  DERMIS_REQUIRE_ASSET(dir + "LeePerrySmith.glb");
  DERMIS_REQUIRE_ASSET(dir + "Map-COL.jpg");
  DERMIS_REQUIRE_ASSET(dir + "Map-SPEC.jpg");
  DERMIS_REQUIRE_ASSET(dir + "Infinite-Level_02_Tangent_SmoothUV.jpg");

  // The glb's own material is an export leftover (see the asset's README); the sidecar binds the maps.
  const std::filesystem::path sidecar = test::outputDir() / "LeePerrySmith.dermis.json";
  {
    std::ofstream json(sidecar);
    json << "{\"baseColorMap\": \"" << test::assetPath(dir + "Map-COL.jpg").string() << "\",\n"
         << " \"specularMap\": \"" << test::assetPath(dir + "Map-SPEC.jpg").string() << "\",\n"
         << " \"normalMap\": \"" << test::assetPath(dir + "Infinite-Level_02_Tangent_SmoothUV.jpg").string()
         << "\",\n"
         << " \"specularIntensity\": 0.15, \"specularExponent\": 35}\n";
  }
  import::ImportOptions options;
  options.flipUvOrigin = true;  // its UVs are stored bottom-left; flipped, the maps apply as stored, green -v
  options.materialSidecar = sidecar;
  auto imported = import::importGltf(test::assetPath(dir + "LeePerrySmith.glb"), options);
  ASSERT_TRUE(imported.ok()) << imported.error().describe();
  auto material = import::toCoreMaterial(imported->material);
  ASSERT_TRUE(material.ok()) << material.error().describe();
  auto mesh = triangulate(imported->cage);
  ASSERT_TRUE(mesh.ok()) << mesh.error().describe();
  ASSERT_TRUE(computeTangents(*mesh).ok());

  Frame frame;
  frame.mesh = std::move(mesh.value());
  frame.material = std::move(material.value());
  frame.modelToWorld = imported->meshToWorld;
  frame.eye = {4.0f, 2.2f, 11.5f};
  frame.target = {0.0f, 1.2f, 0.0f};
  frame.verticalFovDegrees = 30.0f;
  frame.millimetresPerUnit = 45.0f;  // the README's estimate from head length and breadth
  frame.exposure = 0.45f;
  auto image = render(*gl.device, frame);
  ASSERT_TRUE(image.ok()) << image.error().describe();
  expectMatchesGolden(*image, "lee_perry_smith");
}

}  // namespace
}  // namespace dermis
