#include "light_texture_support.h"
#include "checked_gl_device.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/packing.hpp>

#include "dermis/default_scene.h"
#include "gpu/gpu_mesh.h"
#include "passes/dilation_pass.h"
#include "passes/texture_light_pass.h"
#include "poison.h"

namespace dermis::test {
namespace {

constexpr rhi::TextureUsage kUsage = rhi::TextureUsage::Sampled | rhi::TextureUsage::Storage |
                                     rhi::TextureUsage::RenderTarget | rhi::TextureUsage::CopySrc |
                                     rhi::TextureUsage::CopyDst;

std::vector<Light> headLights() {
  Light key;
  key.direction = {0.55f, 0.55f, 0.75f};
  key.color = {1.0f, 0.95f, 0.88f};
  key.intensity = 1.2f;
  // Close to the face, so irradiance varies within every triangle of the faceted cage.
  Light point;
  point.type = LightType::Point;
  point.position = {-0.2f, 0.05f, 0.25f};
  point.color = {0.4f, 0.6f, 1.0f};
  point.intensity = 0.05f;
  Light rim;
  rim.direction = {0.0f, 0.45f, -1.0f};
  rim.intensity = 0.45f;
  return {key, point, rim};
}

}  // namespace

std::vector<float> varyingStretch(uint32_t width, uint32_t height) {
  std::vector<float> rgba(size_t(width) * height * 4);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const double u = (x + 0.5) / width, v = (y + 0.5) / height;
      float* s = &rgba[(size_t(y) * width + x) * 4];
      s[0] = float(0.375 + 0.225 * std::sin(6.0 * u + 2.0 * v));
      s[1] = float(0.35 + 0.15 * std::cos(5.0 * v - 3.0 * u));
      s[2] = 0.0f;
      s[3] = 1.0f;
    }
  }
  return rgba;
}

void LightTextureGl::SetUp() {
  auto created = test::createCheckedGlDevice();
  ASSERT_TRUE(created.ok()) << created.error().describe();
  gl = std::move(created.value());
  shaders = std::make_unique<ShaderCache>(*gl.device);
}

rhi::OwnedTexture LightTextureGl::createTexture(uint32_t width, uint32_t height, std::span<const float> rgba,
                                                const std::string& name) {
  auto created =
      rhi::own(device(), device().createTexture({width, height, 1, rhi::Format::RGBA16F, kUsage, name}));
  EXPECT_TRUE(created.ok()) << created.error().describe();
  if (!created.ok()) return {};
  rhi::OwnedTexture texture = std::move(created.value());
  if (rgba.empty()) {
    poisonTexture(device(), texture.get(), kPoison);
    return texture;
  }
  EXPECT_EQ(rgba.size(), size_t(width) * height * 4);
  std::vector<uint16_t> halves(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) halves[i] = glm::packHalf1x16(rgba[i]);
  auto written = device().writeTexture(texture.get(), 0, std::as_bytes(std::span(halves)));
  EXPECT_TRUE(written.ok()) << written.error().describe();
  return texture;
}

TexturePixels LightTextureGl::read(rhi::TextureHandle texture, uint32_t width, uint32_t height) {
  auto pixels = readTexture(device(), texture, width, height, rhi::Format::RGBA16F);
  EXPECT_TRUE(pixels.ok()) << pixels.error().describe();
  return pixels.ok() ? std::move(pixels.value()) : TexturePixels{};
}

rhi::OwnedTexture LightTextureGl::dilate(rhi::TextureHandle source, uint32_t width, uint32_t height,
                                         uint32_t bandTexels) {
  auto pass = DilationPass::create(device(), *shaders);
  EXPECT_TRUE(pass.ok()) << pass.error().describe();
  auto seeds = DilationPass::createSeedBuffers(device(), width, height, "test");
  EXPECT_TRUE(seeds.ok()) << seeds.error().describe();
  rhi::OwnedTexture target = createTexture(width, height, {}, "dilated");
  if (!pass.ok() || !seeds.ok()) return target;
  auto list = device().createCommandList();
  EXPECT_TRUE(list.ok());
  pass->record(*list.value(),
               {source, target.get(), seeds->ping.get(), seeds->pong.get(), width, height, bandTexels});
  auto submitted = device().submit(*list.value());
  EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
  return target;
}

rhi::OwnedTexture LightTextureGl::constantStretch(uint32_t width, uint32_t height, float mmPerTexel) {
  std::vector<float> rgba(size_t(width) * height * 4);
  for (size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = rgba[i + 1] = mmPerTexel;
    rgba[i + 2] = 0.0f;
    rgba[i + 3] = 1.0f;
  }
  return createTexture(width, height, rgba, "stretch");
}

rhi::OwnedTexture LightTextureGl::blur(const BlurPass::Options& options, rhi::TextureHandle source,
                                       uint32_t width, uint32_t height, float maxRadiusTexels,
                                       const glm::vec3& channelScale, rhi::TextureHandle stretch) {
  rhi::OwnedTexture unitStretch;
  if (stretch.isNull()) {
    unitStretch = constantStretch(width, height, 1.0f);
    stretch = unitStretch.get();
  }
  rhi::OwnedTexture target = createTexture(width, height, {}, "blurred");
  auto pass = BlurPass::create(device(), *shaders, options);
  EXPECT_TRUE(pass.ok()) << pass.error().describe();
  if (!pass.ok()) return target;
  auto list = device().createCommandList();
  EXPECT_TRUE(list.ok());
  BlurPass::Inputs inputs;
  inputs.source = source;
  inputs.target = target.get();
  inputs.width = width;
  inputs.height = height;
  inputs.stretch = stretch;
  inputs.radiusMm = maxRadiusTexels * channelScale;
  pass->record(*list.value(), inputs);
  auto submitted = device().submit(*list.value());
  EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
  return target;
}

TexturePixels LightTextureGl::headLightWithBlurSizes(uint32_t width, uint32_t height) {
  auto mesh = triangulate(makeDefaultHeadCage());
  EXPECT_TRUE(mesh.ok()) << mesh.error().describe();
  if (!mesh.ok()) return {};
  auto gpuMesh = GpuMesh::upload(device(), mesh.value(), "head");
  auto pass = TextureLightPass::create(device(), *shaders);
  EXPECT_TRUE(gpuMesh.ok() && pass.ok());
  if (!gpuMesh.ok() || !pass.ok()) return {};
  rhi::OwnedTexture light = createTexture(width, height, {}, "light");
  const std::vector<Light> lights = headLights();
  auto list = device().createCommandList();
  EXPECT_TRUE(list.ok());
  pass->record(*list.value(), {&gpuMesh.value(), glm::mat4(1.0f), lights, light.get(), width, height});
  auto submitted = device().submit(*list.value());
  EXPECT_TRUE(submitted.ok()) << submitted.error().describe();
  TexturePixels pixels = read(light.get(), width, height);
  for (uint32_t y = 0; y < pixels.height; ++y) {
    for (uint32_t x = 0; x < pixels.width; ++x) {
      float* texel = &pixels.values[(size_t(y) * width + x) * 4];
      if (!(texel[3] > 0.0f)) continue;
      const double u = (x + 0.5) / width, v = (y + 0.5) / height;
      const double pattern = 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi * (3.0 * u + 2.0 * v));
      texel[3] = glm::unpackHalf1x16(glm::packHalf1x16(float(0.3 + 0.7 * pattern)));
    }
  }
  return pixels;
}

}  // namespace dermis::test
